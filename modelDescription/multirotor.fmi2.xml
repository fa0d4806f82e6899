<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="multirotor" guid="{6b1f3c3e-2a55-4d0e-9a7e-0c5a8f1e7a01}" description="Nonlinear 5-DOF multirotor (Miller &amp; Rogers 2015): induced drag with wind, first-order attitude and thrust lags, command saturation, RK4" generationTool="uavtrack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="multirotor" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="multirotor" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log events and informational messages"/>
    <Category name="logStatusWarning" description="Log messages with status Warning"/>
    <Category name="logStatusDiscard" description="Log messages with status Discard"/>
    <Category name="logStatusError" description="Log messages with status Error"/>
    <Category name="logStatusFatal" description="Log messages with status Fatal"/>
    <Category name="logAll" description="Log everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index="1" -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="2" -->
    <ScalarVariable name="mass_kg" valueReference="1" description="Vehicle mass (cancels in the dynamics)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.01" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index="3" -->
    <ScalarVariable name="g_m_s2" valueReference="2" description="Gravitational acceleration" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index="4" -->
    <ScalarVariable name="c_dx_s_m" valueReference="3" description="Induced-drag coefficient along the body x axis" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="c_dy_s_m" valueReference="4" description="Induced-drag coefficient along the body y axis" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="tau_roll_s" valueReference="5" description="Roll lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.15"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="tau_pitch_s" valueReference="6" description="Pitch lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.15"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="tau_thrust_s" valueReference="7" description="Thrust lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.08"/>
    </ScalarVariable>
    <!-- index="9" -->
    <ScalarVariable name="tilt_max_rad" valueReference="8" description="Saturation of the roll and pitch commands" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.001" max="1.5" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index="10" -->
    <ScalarVariable name="thrust_min" valueReference="9" description="Lower saturation of the normalized thrust command (1 = hover)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <!-- index="11" -->
    <ScalarVariable name="thrust_max" valueReference="10" description="Upper saturation of the normalized thrust command (1 = hover)" causality="parameter" variability="fixed">
      <Real unit="1" min="1.0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <!-- index="12" -->
    <ScalarVariable name="max_step_s" valueReference="11" description="Longest internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index="13" -->
    <ScalarVariable name="roll_cmd_rad" valueReference="20" description="Commanded roll (saturated at tilt_max_rad)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index="14" -->
    <ScalarVariable name="pitch_cmd_rad" valueReference="21" description="Commanded pitch (saturated at tilt_max_rad)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index="15" -->
    <ScalarVariable name="thrust_cmd" valueReference="22" description="Commanded normalized thrust T/(m g), saturated to [thrust_min, thrust_max]" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="16" -->
    <ScalarVariable name="wind_x_m_s" valueReference="23" description="Wind velocity east (inertial frame, z up)" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="17" -->
    <ScalarVariable name="wind_y_m_s" valueReference="24" description="Wind velocity north" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="18" -->
    <ScalarVariable name="wind_z_m_s" valueReference="25" description="Wind velocity up" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="19" -->
    <ScalarVariable name="x_m" valueReference="30" description="Position east" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index="20" -->
    <ScalarVariable name="y_m" valueReference="31" description="Position north" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index="21" -->
    <ScalarVariable name="z_m" valueReference="32" description="Altitude (z up)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <!-- index="22" -->
    <ScalarVariable name="vx_m_s" valueReference="33" description="Velocity east" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="23" -->
    <ScalarVariable name="vy_m_s" valueReference="34" description="Velocity north" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="24" -->
    <ScalarVariable name="vz_m_s" valueReference="35" description="Velocity up" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="25" -->
    <ScalarVariable name="roll_rad" valueReference="36" description="Roll (about the body x axis, after pitch)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index="26" -->
    <ScalarVariable name="pitch_rad" valueReference="37" description="Pitch (about the inertial y axis)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index="27" -->
    <ScalarVariable name="thrust" valueReference="38" description="Normalized thrust T/(m g)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index="28" -->
    <ScalarVariable name="cam_x_m" valueReference="39" description="Ground point of a body-fixed nadir camera&apos;s boresight, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="29" -->
    <ScalarVariable name="cam_y_m" valueReference="40" description="Ground point of a body-fixed nadir camera&apos;s boresight, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="30" -->
    <ScalarVariable name="gimbal_roll_rad" valueReference="41" description="Gimbal roll that keeps a gimbaled camera nadir (= -roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="31" -->
    <ScalarVariable name="gimbal_pitch_rad" valueReference="42" description="Gimbal pitch that keeps a gimbaled camera nadir (= -pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="32" -->
    <ScalarVariable name="der(x_m)" valueReference="50" description="d x_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <!-- index="33" -->
    <ScalarVariable name="der(y_m)" valueReference="51" description="d y_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="20"/>
    </ScalarVariable>
    <!-- index="34" -->
    <ScalarVariable name="der(z_m)" valueReference="52" description="d z_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="21"/>
    </ScalarVariable>
    <!-- index="35" -->
    <ScalarVariable name="der(vx_m_s)" valueReference="53" description="d vx / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="22"/>
    </ScalarVariable>
    <!-- index="36" -->
    <ScalarVariable name="der(vy_m_s)" valueReference="54" description="d vy / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="23"/>
    </ScalarVariable>
    <!-- index="37" -->
    <ScalarVariable name="der(vz_m_s)" valueReference="55" description="d vz / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="24"/>
    </ScalarVariable>
    <!-- index="38" -->
    <ScalarVariable name="der(roll_rad)" valueReference="56" description="d roll / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="25"/>
    </ScalarVariable>
    <!-- index="39" -->
    <ScalarVariable name="der(pitch_rad)" valueReference="57" description="d pitch / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="26"/>
    </ScalarVariable>
    <!-- index="40" -->
    <ScalarVariable name="der(thrust)" valueReference="58" description="d thrust / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="27"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
    </Outputs>
    <Derivatives>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
