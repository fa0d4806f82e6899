<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="tracker" instantiationToken="{0f5b8a52-7c1d-4f61-8d3b-3e9b2f6a9c02}" description="Multi-target tracking controller (Miller &amp; Rogers 2015): particle prediction, minimum-altitude reference, condensed MPC, target rejection" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="tracker" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
    </Unit>
    <Unit name="m2/s5">
      <BaseUnit m="2" s="-5"/>
    </Unit>
    <Unit name="1/rad2">
      <BaseUnit rad="-2"/>
    </Unit>
    <Unit name="s2/rad2">
      <BaseUnit s="2" rad="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="control_period_s" valueReference="1" description="Controller sample period = MPC step = particle step" causality="parameter" variability="fixed" unit="s" min="0.01" max="10.0" start="0.2"/>
    <Float64 name="fov_x_rad" valueReference="2" description="Full field-of-view angle across the image x axis" causality="parameter" variability="fixed" unit="rad" min="0.01" max="3.1" start="1.0471975511965976"/>
    <Float64 name="fov_y_rad" valueReference="3" description="Full field-of-view angle across the image y axis" causality="parameter" variability="fixed" unit="rad" min="0.01" max="3.1" start="1.0471975511965976"/>
    <Float64 name="camera_tilt_pitch_rad" valueReference="4" description="Fixed camera: mounting pitch relative to the body" causality="parameter" variability="fixed" unit="rad" min="-1.5" max="1.5" start="0.0"/>
    <Float64 name="camera_tilt_roll_rad" valueReference="5" description="Fixed camera: mounting roll relative to the body" causality="parameter" variability="fixed" unit="rad" min="-1.5" max="1.5" start="0.0"/>
    <Float64 name="buffer_m" valueReference="6" description="Buffer added around the target box" causality="parameter" variability="fixed" unit="m" min="0.0" max="1000.0" start="4.0"/>
    <Float64 name="z_min_m" valueReference="7" description="Lowest reference altitude" causality="parameter" variability="fixed" unit="m" min="0.1" max="10000.0" start="10.0"/>
    <Float64 name="z_ceiling_m" valueReference="8" description="Ceiling: highest reference altitude" causality="parameter" variability="fixed" unit="m" min="0.2" max="10000.0" start="120.0"/>
    <Float64 name="w_distance" valueReference="9" description="Rejection weight w1 of the distance to the others&apos; centroid" causality="parameter" variability="fixed" unit="1" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="w_altitude" valueReference="10" description="Rejection weight w2 of the required-altitude drop" causality="parameter" variability="fixed" unit="1" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="w_spread" valueReference="11" description="Rejection weight w3 of the prediction spread" causality="parameter" variability="fixed" unit="1" min="0.0" max="100.0" start="0.5"/>
    <Float64 name="readmit_margin_frac" valueReference="12" description="Re-admission margin as a fraction of the ceiling" causality="parameter" variability="fixed" unit="1" min="0.0" max="0.9" start="0.1"/>
    <Float64 name="readmit_hold_s" valueReference="13" description="Re-admission hold time" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000.0" start="2.0"/>
    <Float64 name="q_xy" valueReference="14" description="MPC weight on horizontal position error (1/m2)" causality="parameter" variability="fixed" unit="1/m2" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="q_z" valueReference="15" description="MPC weight on altitude error (1/m2)" causality="parameter" variability="fixed" unit="1/m2" min="0.0" max="1000000.0" start="0.5"/>
    <Float64 name="q_attitude" valueReference="16" description="MPC weight on roll and pitch (1/rad2)" causality="parameter" variability="fixed" unit="1/rad2" min="0.0" max="1000000.0" start="5.0"/>
    <Float64 name="q_footprint" valueReference="17" description="MPC weight on the footprint error, fixed camera (1/m2)" causality="parameter" variability="fixed" unit="1/m2" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="r_rate" valueReference="18" description="MPC weight on the commanded roll/pitch rates (s2/rad2)" causality="parameter" variability="fixed" unit="s2/rad2" min="1e-9" max="1000000.0" start="20.0"/>
    <Float64 name="r_thrust" valueReference="19" description="MPC weight on the thrust command deviation from hover" causality="parameter" variability="fixed" unit="1" min="1e-9" max="1000000.0" start="1.0"/>
    <Float64 name="rate_max_rad_s" valueReference="20" description="Limit of the commanded roll and pitch rates" causality="parameter" variability="fixed" unit="rad/s" min="0.001" max="100.0" start="1.0"/>
    <Float64 name="target_timeout_s" valueReference="21" description="A target not measured for this long is dropped" causality="parameter" variability="fixed" unit="s" min="0.001" max="1000.0" start="1.0"/>
    <Float64 name="wind_observer_gain" valueReference="22" description="Gain of the wind observer per step (0 = off)" causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="window_s" valueReference="23" description="Accumulator window of measured positions" causality="parameter" variability="fixed" unit="s" min="0.05" max="100.0" start="2.0"/>
    <Float64 name="meas_noise_m" valueReference="33" description="Measurement noise sigma per axis the estimator assumes (0: exact, finite differences; above 0: Kalman filter)" causality="parameter" variability="fixed" unit="m" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="jerk_psd_m2_s5" valueReference="34" description="Kalman filter: power spectral density of the targets&apos; white jerk" causality="parameter" variability="fixed" unit="m2/s5" min="1e-9" max="1000000.0" start="0.01"/>
    <Float64 name="climb_rate_max_m_s" valueReference="35" description="Rejection&apos;s majority trigger: fastest growth of the required altitude the set may ask for" causality="parameter" variability="fixed" unit="m/s" min="0.001" max="1000.0" start="4.0"/>
    <Float64 name="majority_hold_s" valueReference="36" description="Rejection&apos;s majority trigger: how long the set must stay unreachable before it acts" causality="parameter" variability="fixed" unit="s" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="fixed_noise_buffer_gain" valueReference="37" description="Fixed camera only: buffer added per metre of meas_noise_m (the footprint margin that noisy estimates cost a fixed camera)" causality="parameter" variability="fixed" unit="1" min="0.0" max="1000.0" start="6.0"/>
    <Float64 name="model_g_m_s2" valueReference="24" description="Planning model: gravitational acceleration" causality="parameter" variability="fixed" unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    <Float64 name="model_c_dx_s_m" valueReference="25" description="Planning model: drag coefficient along body x" causality="parameter" variability="fixed" unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    <Float64 name="model_c_dy_s_m" valueReference="26" description="Planning model: drag coefficient along body y" causality="parameter" variability="fixed" unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    <Float64 name="model_tau_roll_s" valueReference="27" description="Planning model: roll lag time constant" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.154"/>
    <Float64 name="model_tau_pitch_s" valueReference="28" description="Planning model: pitch lag time constant" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.154"/>
    <Float64 name="model_tau_thrust_s" valueReference="29" description="Planning model: thrust lag time constant" causality="parameter" variability="fixed" unit="s" min="0.0001" max="100.0" start="0.04"/>
    <Float64 name="tilt_max_rad" valueReference="30" description="Limit of the commanded roll and pitch" causality="parameter" variability="fixed" unit="rad" min="0.001" max="1.5" start="0.5235987755982988"/>
    <Float64 name="thrust_min" valueReference="31" description="Lower limit of the normalized thrust command" causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="thrust_max" valueReference="32" description="Upper limit of the normalized thrust command" causality="parameter" variability="fixed" unit="1" min="1.0" max="10.0" start="2.0"/>
    <Int32 name="horizon_steps" valueReference="100" description="MPC and prediction horizon in steps" causality="parameter" variability="fixed" min="1" max="200" start="25"/>
    <Int32 name="n_particles" valueReference="101" description="Particles per target" causality="parameter" variability="fixed" min="1" max="100000" start="200"/>
    <Int32 name="altitude_bands" valueReference="102" description="Log-spaced altitude bands of precomputed MPC matrices" causality="parameter" variability="fixed" min="1" max="100" start="10"/>
    <Int32 name="seed" valueReference="103" description="Seed of the particle generator" causality="parameter" variability="fixed" min="0" max="2147483647" start="1"/>
    <Boolean name="rejection" valueReference="120" description="Target rejection on" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="attitude_feedforward" valueReference="121" description="Steady-attitude reference (false: the paper&apos;s zero attitude)" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="majority_trigger" valueReference="123" description="Rejection&apos;s second trigger: drop a target whose predicted motion needs a faster climb than climb_rate_max_m_s while the rest would fit" causality="parameter" variability="fixed" start="true"/>
    <String name="camera" valueReference="130" description="Camera mount: gimbaled (nadir-stabilized) or fixed (body-mounted)" causality="parameter" variability="fixed">
      <Start value="gimbaled"/>
    </String>
    <Float64 name="x_m" valueReference="200" description="Vehicle position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="y_m" valueReference="201" description="Vehicle position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="z_m" valueReference="202" description="Vehicle altitude (z up)" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="20.0"/>
    <Float64 name="vx_m_s" valueReference="203" description="Vehicle velocity east" causality="input" variability="continuous" unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="vy_m_s" valueReference="204" description="Vehicle velocity north" causality="input" variability="continuous" unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="vz_m_s" valueReference="205" description="Vehicle velocity up" causality="input" variability="continuous" unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="roll_rad" valueReference="206" description="Vehicle roll" causality="input" variability="continuous" unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="pitch_rad" valueReference="207" description="Vehicle pitch" causality="input" variability="continuous" unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="thrust" valueReference="208" description="Vehicle normalized thrust T/(m g)" causality="input" variability="continuous" unit="1" min="-10000000.0" max="10000000.0" start="1.0"/>
    <Int32 name="target[0].id" valueReference="300" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[0].measured" valueReference="301" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[0].x_meas_m" valueReference="302" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[0].y_meas_m" valueReference="303" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[0].t_meas_s" valueReference="304" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[1].id" valueReference="305" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[1].measured" valueReference="306" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[1].x_meas_m" valueReference="307" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[1].y_meas_m" valueReference="308" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[1].t_meas_s" valueReference="309" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[2].id" valueReference="310" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[2].measured" valueReference="311" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[2].x_meas_m" valueReference="312" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[2].y_meas_m" valueReference="313" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[2].t_meas_s" valueReference="314" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[3].id" valueReference="315" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[3].measured" valueReference="316" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[3].x_meas_m" valueReference="317" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[3].y_meas_m" valueReference="318" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[3].t_meas_s" valueReference="319" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[4].id" valueReference="320" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[4].measured" valueReference="321" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[4].x_meas_m" valueReference="322" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[4].y_meas_m" valueReference="323" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[4].t_meas_s" valueReference="324" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[5].id" valueReference="325" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[5].measured" valueReference="326" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[5].x_meas_m" valueReference="327" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[5].y_meas_m" valueReference="328" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[5].t_meas_s" valueReference="329" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[6].id" valueReference="330" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[6].measured" valueReference="331" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[6].x_meas_m" valueReference="332" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[6].y_meas_m" valueReference="333" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[6].t_meas_s" valueReference="334" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[7].id" valueReference="335" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[7].measured" valueReference="336" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[7].x_meas_m" valueReference="337" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[7].y_meas_m" valueReference="338" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[7].t_meas_s" valueReference="339" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[8].id" valueReference="340" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[8].measured" valueReference="341" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[8].x_meas_m" valueReference="342" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[8].y_meas_m" valueReference="343" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[8].t_meas_s" valueReference="344" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[9].id" valueReference="345" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[9].measured" valueReference="346" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[9].x_meas_m" valueReference="347" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[9].y_meas_m" valueReference="348" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[9].t_meas_s" valueReference="349" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[10].id" valueReference="350" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[10].measured" valueReference="351" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[10].x_meas_m" valueReference="352" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[10].y_meas_m" valueReference="353" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[10].t_meas_s" valueReference="354" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[11].id" valueReference="355" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[11].measured" valueReference="356" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[11].x_meas_m" valueReference="357" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[11].y_meas_m" valueReference="358" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[11].t_meas_s" valueReference="359" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[12].id" valueReference="360" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[12].measured" valueReference="361" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[12].x_meas_m" valueReference="362" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[12].y_meas_m" valueReference="363" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[12].t_meas_s" valueReference="364" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[13].id" valueReference="365" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[13].measured" valueReference="366" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[13].x_meas_m" valueReference="367" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[13].y_meas_m" valueReference="368" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[13].t_meas_s" valueReference="369" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[14].id" valueReference="370" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[14].measured" valueReference="371" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[14].x_meas_m" valueReference="372" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[14].y_meas_m" valueReference="373" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[14].t_meas_s" valueReference="374" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="target[15].id" valueReference="375" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete" min="-1" max="2147483647" start="-1"/>
    <Boolean name="target[15].measured" valueReference="376" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete" start="false"/>
    <Float64 name="target[15].x_meas_m" valueReference="377" description="Measured position east" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[15].y_meas_m" valueReference="378" description="Measured position north" causality="input" variability="continuous" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="target[15].t_meas_s" valueReference="379" description="Time of the measurement" causality="input" variability="continuous" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="roll_cmd_rad" valueReference="600" description="Commanded roll" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="pitch_cmd_rad" valueReference="601" description="Commanded pitch" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="thrust_cmd" valueReference="602" description="Commanded normalized thrust" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="ref_x_m" valueReference="603" description="Reference position east (first horizon step)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="ref_y_m" valueReference="604" description="Reference position north (first horizon step)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="ref_z_m" valueReference="605" description="Reference altitude (first horizon step)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="z_required_m" valueReference="606" description="Largest unclamped required altitude of the tracked set over the horizon" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="wind_est_x_m_s" valueReference="607" description="Estimated wind east" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="wind_est_y_m_s" valueReference="608" description="Estimated wind north" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Int32 name="mpc_status" valueReference="620" description="0 unconstrained optimum, 1 constrained QP, 2 fallback" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="fallback_count" valueReference="621" description="Number of MPC fallbacks so far" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="active_constraints" valueReference="622" description="Active inequality constraints at the solution" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="band" valueReference="623" description="Altitude band of the MPC matrices" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="tracked_count" valueReference="624" description="Targets in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="rejection_events" valueReference="625" description="Rejections and re-admissions so far" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[0].tracked" valueReference="700" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[0].rejected" valueReference="701" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[0].predicted_in_view" valueReference="702" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[1].tracked" valueReference="703" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[1].rejected" valueReference="704" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[1].predicted_in_view" valueReference="705" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[2].tracked" valueReference="706" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[2].rejected" valueReference="707" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[2].predicted_in_view" valueReference="708" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[3].tracked" valueReference="709" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[3].rejected" valueReference="710" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[3].predicted_in_view" valueReference="711" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[4].tracked" valueReference="712" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[4].rejected" valueReference="713" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[4].predicted_in_view" valueReference="714" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[5].tracked" valueReference="715" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[5].rejected" valueReference="716" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[5].predicted_in_view" valueReference="717" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[6].tracked" valueReference="718" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[6].rejected" valueReference="719" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[6].predicted_in_view" valueReference="720" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[7].tracked" valueReference="721" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[7].rejected" valueReference="722" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[7].predicted_in_view" valueReference="723" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[8].tracked" valueReference="724" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[8].rejected" valueReference="725" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[8].predicted_in_view" valueReference="726" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[9].tracked" valueReference="727" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[9].rejected" valueReference="728" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[9].predicted_in_view" valueReference="729" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[10].tracked" valueReference="730" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[10].rejected" valueReference="731" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[10].predicted_in_view" valueReference="732" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[11].tracked" valueReference="733" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[11].rejected" valueReference="734" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[11].predicted_in_view" valueReference="735" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[12].tracked" valueReference="736" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[12].rejected" valueReference="737" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[12].predicted_in_view" valueReference="738" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[13].tracked" valueReference="739" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[13].rejected" valueReference="740" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[13].predicted_in_view" valueReference="741" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[14].tracked" valueReference="742" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[14].rejected" valueReference="743" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[14].predicted_in_view" valueReference="744" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[15].tracked" valueReference="745" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[15].rejected" valueReference="746" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[15].predicted_in_view" valueReference="747" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="600"/>
    <Output valueReference="601"/>
    <Output valueReference="602"/>
    <Output valueReference="603"/>
    <Output valueReference="604"/>
    <Output valueReference="605"/>
    <Output valueReference="606"/>
    <Output valueReference="607"/>
    <Output valueReference="608"/>
    <Output valueReference="620"/>
    <Output valueReference="621"/>
    <Output valueReference="622"/>
    <Output valueReference="623"/>
    <Output valueReference="624"/>
    <Output valueReference="625"/>
    <Output valueReference="700"/>
    <Output valueReference="701"/>
    <Output valueReference="702"/>
    <Output valueReference="703"/>
    <Output valueReference="704"/>
    <Output valueReference="705"/>
    <Output valueReference="706"/>
    <Output valueReference="707"/>
    <Output valueReference="708"/>
    <Output valueReference="709"/>
    <Output valueReference="710"/>
    <Output valueReference="711"/>
    <Output valueReference="712"/>
    <Output valueReference="713"/>
    <Output valueReference="714"/>
    <Output valueReference="715"/>
    <Output valueReference="716"/>
    <Output valueReference="717"/>
    <Output valueReference="718"/>
    <Output valueReference="719"/>
    <Output valueReference="720"/>
    <Output valueReference="721"/>
    <Output valueReference="722"/>
    <Output valueReference="723"/>
    <Output valueReference="724"/>
    <Output valueReference="725"/>
    <Output valueReference="726"/>
    <Output valueReference="727"/>
    <Output valueReference="728"/>
    <Output valueReference="729"/>
    <Output valueReference="730"/>
    <Output valueReference="731"/>
    <Output valueReference="732"/>
    <Output valueReference="733"/>
    <Output valueReference="734"/>
    <Output valueReference="735"/>
    <Output valueReference="736"/>
    <Output valueReference="737"/>
    <Output valueReference="738"/>
    <Output valueReference="739"/>
    <Output valueReference="740"/>
    <Output valueReference="741"/>
    <Output valueReference="742"/>
    <Output valueReference="743"/>
    <Output valueReference="744"/>
    <Output valueReference="745"/>
    <Output valueReference="746"/>
    <Output valueReference="747"/>
    <InitialUnknown valueReference="600"/>
    <InitialUnknown valueReference="601"/>
    <InitialUnknown valueReference="602"/>
    <InitialUnknown valueReference="603"/>
    <InitialUnknown valueReference="604"/>
    <InitialUnknown valueReference="605"/>
    <InitialUnknown valueReference="606"/>
    <InitialUnknown valueReference="607"/>
    <InitialUnknown valueReference="608"/>
    <InitialUnknown valueReference="620"/>
    <InitialUnknown valueReference="621"/>
    <InitialUnknown valueReference="622"/>
    <InitialUnknown valueReference="623"/>
    <InitialUnknown valueReference="624"/>
    <InitialUnknown valueReference="625"/>
    <InitialUnknown valueReference="700"/>
    <InitialUnknown valueReference="701"/>
    <InitialUnknown valueReference="702"/>
    <InitialUnknown valueReference="703"/>
    <InitialUnknown valueReference="704"/>
    <InitialUnknown valueReference="705"/>
    <InitialUnknown valueReference="706"/>
    <InitialUnknown valueReference="707"/>
    <InitialUnknown valueReference="708"/>
    <InitialUnknown valueReference="709"/>
    <InitialUnknown valueReference="710"/>
    <InitialUnknown valueReference="711"/>
    <InitialUnknown valueReference="712"/>
    <InitialUnknown valueReference="713"/>
    <InitialUnknown valueReference="714"/>
    <InitialUnknown valueReference="715"/>
    <InitialUnknown valueReference="716"/>
    <InitialUnknown valueReference="717"/>
    <InitialUnknown valueReference="718"/>
    <InitialUnknown valueReference="719"/>
    <InitialUnknown valueReference="720"/>
    <InitialUnknown valueReference="721"/>
    <InitialUnknown valueReference="722"/>
    <InitialUnknown valueReference="723"/>
    <InitialUnknown valueReference="724"/>
    <InitialUnknown valueReference="725"/>
    <InitialUnknown valueReference="726"/>
    <InitialUnknown valueReference="727"/>
    <InitialUnknown valueReference="728"/>
    <InitialUnknown valueReference="729"/>
    <InitialUnknown valueReference="730"/>
    <InitialUnknown valueReference="731"/>
    <InitialUnknown valueReference="732"/>
    <InitialUnknown valueReference="733"/>
    <InitialUnknown valueReference="734"/>
    <InitialUnknown valueReference="735"/>
    <InitialUnknown valueReference="736"/>
    <InitialUnknown valueReference="737"/>
    <InitialUnknown valueReference="738"/>
    <InitialUnknown valueReference="739"/>
    <InitialUnknown valueReference="740"/>
    <InitialUnknown valueReference="741"/>
    <InitialUnknown valueReference="742"/>
    <InitialUnknown valueReference="743"/>
    <InitialUnknown valueReference="744"/>
    <InitialUnknown valueReference="745"/>
    <InitialUnknown valueReference="746"/>
    <InitialUnknown valueReference="747"/>
  </ModelStructure>
</fmiModelDescription>
