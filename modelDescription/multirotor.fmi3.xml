<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="multirotor" instantiationToken="{6b1f3c3e-2a55-4d0e-9a7e-0c5a8f1e7a01}" description="Multirotor (Miller &amp; Rogers 2015): a 6-DOF rigid body with its attitude inner loop and rotor lag (default) or the 5-DOF first-order lag model; induced drag with wind, command saturation, RK4" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="multirotor" canGetAndSetFMUState="true" canSerializeFMUState="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="multirotor" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="mass_kg" valueReference="1" description="Vehicle mass (cancels in the dynamics)" causality="parameter" variability="fixed" unit="kg" min="0.01" max="1000.0" start="1.5"/>
    <Float64 name="g_m_s2" valueReference="2" description="Gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    <Float64 name="c_dx_s_m" valueReference="3" description="Induced-drag coefficient along the body x axis" causality="parameter" variability="fixed" unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    <Float64 name="c_dy_s_m" valueReference="4" description="Induced-drag coefficient along the body y axis" causality="parameter" variability="fixed" unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    <Float64 name="tau_roll_s" valueReference="5" description="Roll lag time constant (seconds, not a rate)" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.154"/>
    <Float64 name="tau_pitch_s" valueReference="6" description="Pitch lag time constant (seconds, not a rate)" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.154"/>
    <Float64 name="tau_thrust_s" valueReference="7" description="Thrust lag time constant (seconds, not a rate)" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.04"/>
    <Float64 name="tilt_max_rad" valueReference="8" description="Saturation of the roll and pitch commands" causality="parameter" variability="fixed" unit="rad" min="0.001" max="1.5" start="0.5235987755982988"/>
    <Float64 name="thrust_min" valueReference="9" description="Lower saturation of the normalized thrust command (1 = hover)" causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="thrust_max" valueReference="10" description="Upper saturation of the normalized thrust command (1 = hover)" causality="parameter" variability="fixed" unit="1" min="1.0" max="10.0" start="2.0"/>
    <Float64 name="max_step_s" valueReference="11" description="Longest internal RK4 step" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.01"/>
    <String name="plant" valueReference="12" description="Truth plant: rigid-body (6-DOF with its attitude inner loop, the default) or lag (the controller&apos;s own first-order lag model, for comparisons)" causality="parameter" variability="fixed">
      <Start value="rigid-body"/>
    </String>
    <Float64 name="inertia_xx_kg_m2" valueReference="60" description="Rigid body: moment of inertia about the body x axis" causality="parameter" variability="fixed" unit="kg.m2" min="1e-5" max="100.0" start="0.029"/>
    <Float64 name="inertia_yy_kg_m2" valueReference="61" description="Rigid body: moment of inertia about the body y axis" causality="parameter" variability="fixed" unit="kg.m2" min="1e-5" max="100.0" start="0.029"/>
    <Float64 name="inertia_zz_kg_m2" valueReference="62" description="Rigid body: moment of inertia about the body z axis" causality="parameter" variability="fixed" unit="kg.m2" min="1e-5" max="100.0" start="0.055"/>
    <Float64 name="tau_rotor_s" valueReference="63" description="Rigid body: rotor time constant of thrust and torque" causality="parameter" variability="fixed" unit="s" min="0.0001" max="10.0" start="0.04"/>
    <Float64 name="k_angle_1_s" valueReference="64" description="Rigid body: roll and pitch angle-loop gain" causality="parameter" variability="fixed" unit="1/s" min="0.001" max="1000.0" start="6.5"/>
    <Float64 name="k_yaw_1_s" valueReference="65" description="Rigid body: yaw angle-loop gain (yaw held at zero)" causality="parameter" variability="fixed" unit="1/s" min="0.001" max="1000.0" start="2.8"/>
    <Float64 name="k_rate_1_s" valueReference="66" description="Rigid body: rate-loop gain of all three axes" causality="parameter" variability="fixed" unit="1/s" min="0.001" max="10000.0" start="30.0"/>
    <Float64 name="rate_max_rad_s" valueReference="67" description="Rigid body: limit of the roll and pitch rate commands" causality="parameter" variability="fixed" unit="rad/s" min="0.001" max="100.0" start="3.839724354387525"/>
    <Float64 name="yaw_rate_max_rad_s" valueReference="68" description="Rigid body: limit of the yaw rate command" causality="parameter" variability="fixed" unit="rad/s" min="0.001" max="100.0" start="3.490658503988659"/>
    <Float64 name="torque_max_n_m" valueReference="69" description="Rigid body: limit of the roll and pitch torque commands" causality="parameter" variability="fixed" unit="N.m" min="0.0001" max="1000.0" start="1.0"/>
    <Float64 name="yaw_torque_max_n_m" valueReference="70" description="Rigid body: limit of the yaw torque command" causality="parameter" variability="fixed" unit="N.m" min="0.0001" max="1000.0" start="0.15"/>
    <Float64 name="rb_max_step_s" valueReference="71" description="Rigid body: longest internal RK4 step" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.0025"/>
    <Float64 name="roll_cmd_rad" valueReference="20" description="Commanded roll (saturated at tilt_max_rad)" causality="input" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    <Float64 name="pitch_cmd_rad" valueReference="21" description="Commanded pitch (saturated at tilt_max_rad)" causality="input" variability="continuous" unit="rad" min="-1.5707963267948966" max="1.5707963267948966" start="0.0"/>
    <Float64 name="thrust_cmd" valueReference="22" description="Commanded normalized thrust T/(m g), saturated to [thrust_min, thrust_max]" causality="input" variability="continuous" unit="1" min="0.0" max="10.0" start="1.0"/>
    <Float64 name="wind_x_m_s" valueReference="23" description="Wind velocity east (inertial frame, z up)" causality="input" variability="continuous" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="wind_y_m_s" valueReference="24" description="Wind velocity north" causality="input" variability="continuous" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="wind_z_m_s" valueReference="25" description="Wind velocity up" causality="input" variability="continuous" unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="x_m" valueReference="30" description="Position east" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="y_m" valueReference="31" description="Position north" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="z_m" valueReference="32" description="Altitude (z up)" causality="output" variability="continuous" initial="exact" unit="m" start="20.0"/>
    <Float64 name="vx_m_s" valueReference="33" description="Velocity east" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vy_m_s" valueReference="34" description="Velocity north" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vz_m_s" valueReference="35" description="Velocity up" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="roll_rad" valueReference="36" description="Roll (about the body x axis, after pitch)" causality="output" variability="continuous" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="pitch_rad" valueReference="37" description="Pitch (about the inertial y axis)" causality="output" variability="continuous" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="thrust" valueReference="38" description="Normalized thrust T/(m g)" causality="output" variability="continuous" initial="exact" unit="1" start="1.0"/>
    <Float64 name="yaw_rad" valueReference="43" description="Yaw (rigid body; held near zero by its own loop; 0 with plant = lag)" causality="output" variability="continuous" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="p_rad_s" valueReference="44" description="Body rate about the body x axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="q_rad_s" valueReference="45" description="Body rate about the body y axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="r_rad_s" valueReference="46" description="Body rate about the body z axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="torque_x_n_m" valueReference="47" description="Rotor torque about the body x axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="torque_y_n_m" valueReference="48" description="Rotor torque about the body y axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="torque_z_n_m" valueReference="49" description="Rotor torque about the body z axis (rigid body)" causality="output" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="cam_x_m" valueReference="39" description="Ground point of a body-fixed nadir camera&apos;s boresight, east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="cam_y_m" valueReference="40" description="Ground point of a body-fixed nadir camera&apos;s boresight, north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="gimbal_roll_rad" valueReference="41" description="Gimbal roll that keeps a gimbaled camera nadir (= -roll)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="gimbal_pitch_rad" valueReference="42" description="Gimbal pitch that keeps a gimbaled camera nadir (= -pitch)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="der(x_m)" valueReference="50" description="d x_m / dt" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="30"/>
    <Float64 name="der(y_m)" valueReference="51" description="d y_m / dt" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="31"/>
    <Float64 name="der(z_m)" valueReference="52" description="d z_m / dt" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="32"/>
    <Float64 name="der(vx_m_s)" valueReference="53" description="d vx / dt" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="33"/>
    <Float64 name="der(vy_m_s)" valueReference="54" description="d vy / dt" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="34"/>
    <Float64 name="der(vz_m_s)" valueReference="55" description="d vz / dt" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="35"/>
    <Float64 name="der(roll_rad)" valueReference="56" description="d roll / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="36"/>
    <Float64 name="der(pitch_rad)" valueReference="57" description="d pitch / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="37"/>
    <Float64 name="der(thrust)" valueReference="58" description="d thrust / dt" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="38"/>
    <Float64 name="der(yaw_rad)" valueReference="80" description="d yaw_rad / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="43"/>
    <Float64 name="der(p_rad_s)" valueReference="81" description="d p_rad_s / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="44"/>
    <Float64 name="der(q_rad_s)" valueReference="82" description="d q_rad_s / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="45"/>
    <Float64 name="der(r_rad_s)" valueReference="83" description="d r_rad_s / dt" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="46"/>
    <Float64 name="der(torque_x_n_m)" valueReference="84" description="d torque_x_n_m / dt" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="47"/>
    <Float64 name="der(torque_y_n_m)" valueReference="85" description="d torque_y_n_m / dt" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="48"/>
    <Float64 name="der(torque_z_n_m)" valueReference="86" description="d torque_z_n_m / dt" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="49"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="34"/>
    <Output valueReference="35"/>
    <Output valueReference="36"/>
    <Output valueReference="37"/>
    <Output valueReference="38"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <ContinuousStateDerivative valueReference="50"/>
    <ContinuousStateDerivative valueReference="51"/>
    <ContinuousStateDerivative valueReference="52"/>
    <ContinuousStateDerivative valueReference="53"/>
    <ContinuousStateDerivative valueReference="54"/>
    <ContinuousStateDerivative valueReference="55"/>
    <ContinuousStateDerivative valueReference="56"/>
    <ContinuousStateDerivative valueReference="57"/>
    <ContinuousStateDerivative valueReference="58"/>
    <ContinuousStateDerivative valueReference="80"/>
    <ContinuousStateDerivative valueReference="81"/>
    <ContinuousStateDerivative valueReference="82"/>
    <ContinuousStateDerivative valueReference="83"/>
    <ContinuousStateDerivative valueReference="84"/>
    <ContinuousStateDerivative valueReference="85"/>
    <ContinuousStateDerivative valueReference="86"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
  </ModelStructure>
</fmiModelDescription>
