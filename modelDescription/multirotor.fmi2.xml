<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="multirotor" guid="{6b1f3c3e-2a55-4d0e-9a7e-0c5a8f1e7a01}" description="Multirotor (Miller &amp; Rogers 2015): a 6-DOF rigid body with its attitude inner loop and rotor lag (default) or the 5-DOF first-order lag model; induced drag with wind, command saturation, RK4" generationTool="uavtrack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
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
      <Real unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="c_dy_s_m" valueReference="4" description="Induced-drag coefficient along the body y axis" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="tau_roll_s" valueReference="5" description="Roll lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.154"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="tau_pitch_s" valueReference="6" description="Pitch lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.154"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="tau_thrust_s" valueReference="7" description="Thrust lag time constant (seconds, not a rate)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.04"/>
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
    <ScalarVariable name="plant" valueReference="12" description="Truth plant: rigid-body (6-DOF with its attitude inner loop, the default) or lag (the controller&apos;s own first-order lag model, for comparisons)" causality="parameter" variability="fixed">
      <String start="rigid-body"/>
    </ScalarVariable>
    <!-- index="14" -->
    <ScalarVariable name="inertia_xx_kg_m2" valueReference="60" description="Rigid body: moment of inertia about the body x axis" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-5" max="100.0" start="0.029"/>
    </ScalarVariable>
    <!-- index="15" -->
    <ScalarVariable name="inertia_yy_kg_m2" valueReference="61" description="Rigid body: moment of inertia about the body y axis" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-5" max="100.0" start="0.029"/>
    </ScalarVariable>
    <!-- index="16" -->
    <ScalarVariable name="inertia_zz_kg_m2" valueReference="62" description="Rigid body: moment of inertia about the body z axis" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-5" max="100.0" start="0.055"/>
    </ScalarVariable>
    <!-- index="17" -->
    <ScalarVariable name="tau_rotor_s" valueReference="63" description="Rigid body: rotor time constant of thrust and torque" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="10.0" start="0.04"/>
    </ScalarVariable>
    <!-- index="18" -->
    <ScalarVariable name="k_angle_1_s" valueReference="64" description="Rigid body: roll and pitch angle-loop gain" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.001" max="1000.0" start="6.5"/>
    </ScalarVariable>
    <!-- index="19" -->
    <ScalarVariable name="k_yaw_1_s" valueReference="65" description="Rigid body: yaw angle-loop gain (yaw held at zero)" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.001" max="1000.0" start="2.8"/>
    </ScalarVariable>
    <!-- index="20" -->
    <ScalarVariable name="k_rate_1_s" valueReference="66" description="Rigid body: rate-loop gain of all three axes" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.001" max="10000.0" start="30.0"/>
    </ScalarVariable>
    <!-- index="21" -->
    <ScalarVariable name="rate_max_rad_s" valueReference="67" description="Rigid body: limit of the roll and pitch rate commands" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.001" max="100.0" start="3.839724354387525"/>
    </ScalarVariable>
    <!-- index="22" -->
    <ScalarVariable name="yaw_rate_max_rad_s" valueReference="68" description="Rigid body: limit of the yaw rate command" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.001" max="100.0" start="3.490658503988659"/>
    </ScalarVariable>
    <!-- index="23" -->
    <ScalarVariable name="torque_max_n_m" valueReference="69" description="Rigid body: limit of the roll and pitch torque commands" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="24" -->
    <ScalarVariable name="yaw_torque_max_n_m" valueReference="70" description="Rigid body: limit of the yaw torque command" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0001" max="1000.0" start="0.15"/>
    </ScalarVariable>
    <!-- index="25" -->
    <ScalarVariable name="rb_max_step_s" valueReference="71" description="Rigid body: longest internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.0025"/>
    </ScalarVariable>
    <!-- index="26" -->
    <ScalarVariable name="roll_cmd_rad" valueReference="20" description="Commanded roll (saturated at tilt_max_rad)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index="27" -->
    <ScalarVariable name="pitch_cmd_rad" valueReference="21" description="Commanded pitch (saturated at tilt_max_rad)" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    </ScalarVariable>
    <!-- index="28" -->
    <ScalarVariable name="thrust_cmd" valueReference="22" description="Commanded normalized thrust T/(m g), saturated to [thrust_min, thrust_max]" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="29" -->
    <ScalarVariable name="wind_x_m_s" valueReference="23" description="Wind velocity east (inertial frame, z up)" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="30" -->
    <ScalarVariable name="wind_y_m_s" valueReference="24" description="Wind velocity north" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="31" -->
    <ScalarVariable name="wind_z_m_s" valueReference="25" description="Wind velocity up" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="32" -->
    <ScalarVariable name="x_m" valueReference="30" description="Position east" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index="33" -->
    <ScalarVariable name="y_m" valueReference="31" description="Position north" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index="34" -->
    <ScalarVariable name="z_m" valueReference="32" description="Altitude (z up)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <!-- index="35" -->
    <ScalarVariable name="vx_m_s" valueReference="33" description="Velocity east" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="36" -->
    <ScalarVariable name="vy_m_s" valueReference="34" description="Velocity north" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="37" -->
    <ScalarVariable name="vz_m_s" valueReference="35" description="Velocity up" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="38" -->
    <ScalarVariable name="roll_rad" valueReference="36" description="Roll (about the body x axis, after pitch)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index="39" -->
    <ScalarVariable name="pitch_rad" valueReference="37" description="Pitch (about the inertial y axis)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index="40" -->
    <ScalarVariable name="thrust" valueReference="38" description="Normalized thrust T/(m g)" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index="41" -->
    <ScalarVariable name="yaw_rad" valueReference="43" description="Yaw (rigid body; held near zero by its own loop; 0 with plant = lag)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index="42" -->
    <ScalarVariable name="p_rad_s" valueReference="44" description="Body rate about the body x axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="43" -->
    <ScalarVariable name="q_rad_s" valueReference="45" description="Body rate about the body y axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="44" -->
    <ScalarVariable name="r_rad_s" valueReference="46" description="Body rate about the body z axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index="45" -->
    <ScalarVariable name="torque_x_n_m" valueReference="47" description="Rotor torque about the body x axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index="46" -->
    <ScalarVariable name="torque_y_n_m" valueReference="48" description="Rotor torque about the body y axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index="47" -->
    <ScalarVariable name="torque_z_n_m" valueReference="49" description="Rotor torque about the body z axis (rigid body)" causality="output" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index="48" -->
    <ScalarVariable name="cam_x_m" valueReference="39" description="Ground point of a body-fixed nadir camera&apos;s boresight, east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="49" -->
    <ScalarVariable name="cam_y_m" valueReference="40" description="Ground point of a body-fixed nadir camera&apos;s boresight, north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="50" -->
    <ScalarVariable name="gimbal_roll_rad" valueReference="41" description="Gimbal roll that keeps a gimbaled camera nadir (= -roll)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="51" -->
    <ScalarVariable name="gimbal_pitch_rad" valueReference="42" description="Gimbal pitch that keeps a gimbaled camera nadir (= -pitch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="52" -->
    <ScalarVariable name="der(x_m)" valueReference="50" description="d x_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="32"/>
    </ScalarVariable>
    <!-- index="53" -->
    <ScalarVariable name="der(y_m)" valueReference="51" description="d y_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="33"/>
    </ScalarVariable>
    <!-- index="54" -->
    <ScalarVariable name="der(z_m)" valueReference="52" description="d z_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="34"/>
    </ScalarVariable>
    <!-- index="55" -->
    <ScalarVariable name="der(vx_m_s)" valueReference="53" description="d vx / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="35"/>
    </ScalarVariable>
    <!-- index="56" -->
    <ScalarVariable name="der(vy_m_s)" valueReference="54" description="d vy / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <!-- index="57" -->
    <ScalarVariable name="der(vz_m_s)" valueReference="55" description="d vz / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="37"/>
    </ScalarVariable>
    <!-- index="58" -->
    <ScalarVariable name="der(roll_rad)" valueReference="56" description="d roll / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="38"/>
    </ScalarVariable>
    <!-- index="59" -->
    <ScalarVariable name="der(pitch_rad)" valueReference="57" description="d pitch / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="39"/>
    </ScalarVariable>
    <!-- index="60" -->
    <ScalarVariable name="der(thrust)" valueReference="58" description="d thrust / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="40"/>
    </ScalarVariable>
    <!-- index="61" -->
    <ScalarVariable name="der(yaw_rad)" valueReference="80" description="d yaw_rad / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="41"/>
    </ScalarVariable>
    <!-- index="62" -->
    <ScalarVariable name="der(p_rad_s)" valueReference="81" description="d p_rad_s / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="42"/>
    </ScalarVariable>
    <!-- index="63" -->
    <ScalarVariable name="der(q_rad_s)" valueReference="82" description="d q_rad_s / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="43"/>
    </ScalarVariable>
    <!-- index="64" -->
    <ScalarVariable name="der(r_rad_s)" valueReference="83" description="d r_rad_s / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="44"/>
    </ScalarVariable>
    <!-- index="65" -->
    <ScalarVariable name="der(torque_x_n_m)" valueReference="84" description="d torque_x_n_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="45"/>
    </ScalarVariable>
    <!-- index="66" -->
    <ScalarVariable name="der(torque_y_n_m)" valueReference="85" description="d torque_y_n_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="46"/>
    </ScalarVariable>
    <!-- index="67" -->
    <ScalarVariable name="der(torque_z_n_m)" valueReference="86" description="d torque_z_n_m / dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="47"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
    </Outputs>
    <Derivatives>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
