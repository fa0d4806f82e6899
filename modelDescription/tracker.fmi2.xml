<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tracker" guid="{0f5b8a52-7c1d-4f61-8d3b-3e9b2f6a9c02}" description="Multi-target tracking controller (Miller &amp; Rogers 2015): particle prediction, minimum-altitude reference, condensed MPC, target rejection" generationTool="uavtrack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="tracker" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- index="1" -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="2" -->
    <ScalarVariable name="control_period_s" valueReference="1" description="Controller sample period = MPC step = particle step" causality="parameter" variability="fixed">
      <Real unit="s" min="0.01" max="10.0" start="0.2"/>
    </ScalarVariable>
    <!-- index="3" -->
    <ScalarVariable name="fov_x_rad" valueReference="2" description="Full field-of-view angle across the image x axis" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.01" max="3.1" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index="4" -->
    <ScalarVariable name="fov_y_rad" valueReference="3" description="Full field-of-view angle across the image y axis" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.01" max="3.1" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="camera_tilt_pitch_rad" valueReference="4" description="Fixed camera: mounting pitch relative to the body" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="camera_tilt_roll_rad" valueReference="5" description="Fixed camera: mounting roll relative to the body" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.5" max="1.5" start="0.0"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="buffer_m" valueReference="6" description="Buffer added around the target box" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="z_min_m" valueReference="7" description="Lowest reference altitude" causality="parameter" variability="fixed">
      <Real unit="m" min="0.1" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index="9" -->
    <ScalarVariable name="z_ceiling_m" valueReference="8" description="Ceiling: highest reference altitude" causality="parameter" variability="fixed">
      <Real unit="m" min="0.2" max="10000.0" start="120.0"/>
    </ScalarVariable>
    <!-- index="10" -->
    <ScalarVariable name="w_distance" valueReference="9" description="Rejection weight w1 of the distance to the others&apos; centroid" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="11" -->
    <ScalarVariable name="w_altitude" valueReference="10" description="Rejection weight w2 of the required-altitude drop" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="12" -->
    <ScalarVariable name="w_spread" valueReference="11" description="Rejection weight w3 of the prediction spread" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index="13" -->
    <ScalarVariable name="readmit_margin_frac" valueReference="12" description="Re-admission margin as a fraction of the ceiling" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.9" start="0.1"/>
    </ScalarVariable>
    <!-- index="14" -->
    <ScalarVariable name="readmit_hold_s" valueReference="13" description="Re-admission hold time" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index="15" -->
    <ScalarVariable name="q_xy" valueReference="14" description="MPC weight on horizontal position error (1/m2)" causality="parameter" variability="fixed">
      <Real unit="1/m2" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="16" -->
    <ScalarVariable name="q_z" valueReference="15" description="MPC weight on altitude error (1/m2)" causality="parameter" variability="fixed">
      <Real unit="1/m2" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index="17" -->
    <ScalarVariable name="q_attitude" valueReference="16" description="MPC weight on roll and pitch (1/rad2)" causality="parameter" variability="fixed">
      <Real unit="1/rad2" min="0.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index="18" -->
    <ScalarVariable name="q_footprint" valueReference="17" description="MPC weight on the footprint error, fixed camera (1/m2)" causality="parameter" variability="fixed">
      <Real unit="1/m2" min="0.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="19" -->
    <ScalarVariable name="r_rate" valueReference="18" description="MPC weight on the commanded roll/pitch rates (s2/rad2)" causality="parameter" variability="fixed">
      <Real unit="s2/rad2" min="1e-9" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index="20" -->
    <ScalarVariable name="r_thrust" valueReference="19" description="MPC weight on the thrust command deviation from hover" causality="parameter" variability="fixed">
      <Real unit="1" min="1e-9" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="21" -->
    <ScalarVariable name="rate_max_rad_s" valueReference="20" description="Limit of the commanded roll and pitch rates" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.001" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="22" -->
    <ScalarVariable name="target_timeout_s" valueReference="21" description="A target not measured for this long is dropped" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="23" -->
    <ScalarVariable name="wind_observer_gain" valueReference="22" description="Gain of the wind observer per step (0 = off)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <!-- index="24" -->
    <ScalarVariable name="window_s" valueReference="23" description="Accumulator window of measured positions" causality="parameter" variability="fixed">
      <Real unit="s" min="0.05" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index="25" -->
    <ScalarVariable name="meas_noise_m" valueReference="33" description="Measurement noise sigma per axis the estimator assumes (0: exact, finite differences; above 0: Kalman filter)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="26" -->
    <ScalarVariable name="jerk_psd_m2_s5" valueReference="34" description="Kalman filter: power spectral density of the targets&apos; white jerk" causality="parameter" variability="fixed">
      <Real unit="m2/s5" min="1e-9" max="1000000.0" start="0.01"/>
    </ScalarVariable>
    <!-- index="27" -->
    <ScalarVariable name="climb_rate_max_m_s" valueReference="35" description="Rejection&apos;s majority trigger: fastest growth of the required altitude the set may ask for" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.001" max="1000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index="28" -->
    <ScalarVariable name="majority_hold_s" valueReference="36" description="Rejection&apos;s majority trigger: how long the set must stay unreachable before it acts" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="29" -->
    <ScalarVariable name="fixed_noise_buffer_gain" valueReference="37" description="Fixed camera only: buffer added per metre of meas_noise_m (the footprint margin that noisy estimates cost a fixed camera)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1000.0" start="6.0"/>
    </ScalarVariable>
    <!-- index="30" -->
    <ScalarVariable name="model_g_m_s2" valueReference="24" description="Planning model: gravitational acceleration" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.1" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index="31" -->
    <ScalarVariable name="model_c_dx_s_m" valueReference="25" description="Planning model: drag coefficient along body x" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    </ScalarVariable>
    <!-- index="32" -->
    <ScalarVariable name="model_c_dy_s_m" valueReference="26" description="Planning model: drag coefficient along body y" causality="parameter" variability="fixed">
      <Real unit="s/m" min="0.0" max="10.0" start="0.0298"/>
    </ScalarVariable>
    <!-- index="33" -->
    <ScalarVariable name="model_tau_roll_s" valueReference="27" description="Planning model: roll lag time constant" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.154"/>
    </ScalarVariable>
    <!-- index="34" -->
    <ScalarVariable name="model_tau_pitch_s" valueReference="28" description="Planning model: pitch lag time constant" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.154"/>
    </ScalarVariable>
    <!-- index="35" -->
    <ScalarVariable name="model_tau_thrust_s" valueReference="29" description="Planning model: thrust lag time constant" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="100.0" start="0.04"/>
    </ScalarVariable>
    <!-- index="36" -->
    <ScalarVariable name="tilt_max_rad" valueReference="30" description="Limit of the commanded roll and pitch" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.001" max="1.5" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index="37" -->
    <ScalarVariable name="thrust_min" valueReference="31" description="Lower limit of the normalized thrust command" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <!-- index="38" -->
    <ScalarVariable name="thrust_max" valueReference="32" description="Upper limit of the normalized thrust command" causality="parameter" variability="fixed">
      <Real unit="1" min="1.0" max="10.0" start="2.0"/>
    </ScalarVariable>
    <!-- index="39" -->
    <ScalarVariable name="horizon_steps" valueReference="100" description="MPC and prediction horizon in steps" causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="25"/>
    </ScalarVariable>
    <!-- index="40" -->
    <ScalarVariable name="n_particles" valueReference="101" description="Particles per target" causality="parameter" variability="fixed">
      <Integer min="1" max="100000" start="200"/>
    </ScalarVariable>
    <!-- index="41" -->
    <ScalarVariable name="altitude_bands" valueReference="102" description="Log-spaced altitude bands of precomputed MPC matrices" causality="parameter" variability="fixed">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <!-- index="42" -->
    <ScalarVariable name="seed" valueReference="103" description="Seed of the particle generator" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index="43" -->
    <ScalarVariable name="rejection" valueReference="120" description="Target rejection on" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index="44" -->
    <ScalarVariable name="attitude_feedforward" valueReference="121" description="Steady-attitude reference (false: the paper&apos;s zero attitude)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index="45" -->
    <ScalarVariable name="majority_trigger" valueReference="123" description="Rejection&apos;s second trigger: drop a target whose predicted motion needs a faster climb than climb_rate_max_m_s while the rest would fit" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index="46" -->
    <ScalarVariable name="camera" valueReference="130" description="Camera mount: gimbaled (nadir-stabilized) or fixed (body-mounted)" causality="parameter" variability="fixed">
      <String start="gimbaled"/>
    </ScalarVariable>
    <!-- index="47" -->
    <ScalarVariable name="x_m" valueReference="200" description="Vehicle position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="48" -->
    <ScalarVariable name="y_m" valueReference="201" description="Vehicle position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="49" -->
    <ScalarVariable name="z_m" valueReference="202" description="Vehicle altitude (z up)" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index="50" -->
    <ScalarVariable name="vx_m_s" valueReference="203" description="Vehicle velocity east" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="51" -->
    <ScalarVariable name="vy_m_s" valueReference="204" description="Vehicle velocity north" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="52" -->
    <ScalarVariable name="vz_m_s" valueReference="205" description="Vehicle velocity up" causality="input" variability="continuous">
      <Real unit="m/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="53" -->
    <ScalarVariable name="roll_rad" valueReference="206" description="Vehicle roll" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="54" -->
    <ScalarVariable name="pitch_rad" valueReference="207" description="Vehicle pitch" causality="input" variability="continuous">
      <Real unit="rad" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="55" -->
    <ScalarVariable name="thrust" valueReference="208" description="Vehicle normalized thrust T/(m g)" causality="input" variability="continuous">
      <Real unit="1" min="-10000000.0" max="10000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="56" -->
    <ScalarVariable name="target[0].id" valueReference="300" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="57" -->
    <ScalarVariable name="target[0].measured" valueReference="301" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="58" -->
    <ScalarVariable name="target[0].x_meas_m" valueReference="302" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="59" -->
    <ScalarVariable name="target[0].y_meas_m" valueReference="303" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="60" -->
    <ScalarVariable name="target[0].t_meas_s" valueReference="304" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="61" -->
    <ScalarVariable name="target[1].id" valueReference="305" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="62" -->
    <ScalarVariable name="target[1].measured" valueReference="306" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="63" -->
    <ScalarVariable name="target[1].x_meas_m" valueReference="307" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="64" -->
    <ScalarVariable name="target[1].y_meas_m" valueReference="308" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="65" -->
    <ScalarVariable name="target[1].t_meas_s" valueReference="309" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="66" -->
    <ScalarVariable name="target[2].id" valueReference="310" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="67" -->
    <ScalarVariable name="target[2].measured" valueReference="311" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="68" -->
    <ScalarVariable name="target[2].x_meas_m" valueReference="312" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="69" -->
    <ScalarVariable name="target[2].y_meas_m" valueReference="313" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="70" -->
    <ScalarVariable name="target[2].t_meas_s" valueReference="314" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="71" -->
    <ScalarVariable name="target[3].id" valueReference="315" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="72" -->
    <ScalarVariable name="target[3].measured" valueReference="316" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="73" -->
    <ScalarVariable name="target[3].x_meas_m" valueReference="317" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="74" -->
    <ScalarVariable name="target[3].y_meas_m" valueReference="318" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="75" -->
    <ScalarVariable name="target[3].t_meas_s" valueReference="319" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="76" -->
    <ScalarVariable name="target[4].id" valueReference="320" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="77" -->
    <ScalarVariable name="target[4].measured" valueReference="321" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="78" -->
    <ScalarVariable name="target[4].x_meas_m" valueReference="322" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="79" -->
    <ScalarVariable name="target[4].y_meas_m" valueReference="323" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="80" -->
    <ScalarVariable name="target[4].t_meas_s" valueReference="324" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="81" -->
    <ScalarVariable name="target[5].id" valueReference="325" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="82" -->
    <ScalarVariable name="target[5].measured" valueReference="326" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="83" -->
    <ScalarVariable name="target[5].x_meas_m" valueReference="327" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="84" -->
    <ScalarVariable name="target[5].y_meas_m" valueReference="328" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="85" -->
    <ScalarVariable name="target[5].t_meas_s" valueReference="329" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="86" -->
    <ScalarVariable name="target[6].id" valueReference="330" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="87" -->
    <ScalarVariable name="target[6].measured" valueReference="331" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="88" -->
    <ScalarVariable name="target[6].x_meas_m" valueReference="332" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="89" -->
    <ScalarVariable name="target[6].y_meas_m" valueReference="333" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="90" -->
    <ScalarVariable name="target[6].t_meas_s" valueReference="334" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="91" -->
    <ScalarVariable name="target[7].id" valueReference="335" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="92" -->
    <ScalarVariable name="target[7].measured" valueReference="336" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="93" -->
    <ScalarVariable name="target[7].x_meas_m" valueReference="337" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="94" -->
    <ScalarVariable name="target[7].y_meas_m" valueReference="338" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="95" -->
    <ScalarVariable name="target[7].t_meas_s" valueReference="339" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="96" -->
    <ScalarVariable name="target[8].id" valueReference="340" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="97" -->
    <ScalarVariable name="target[8].measured" valueReference="341" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="98" -->
    <ScalarVariable name="target[8].x_meas_m" valueReference="342" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="99" -->
    <ScalarVariable name="target[8].y_meas_m" valueReference="343" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="100" -->
    <ScalarVariable name="target[8].t_meas_s" valueReference="344" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="101" -->
    <ScalarVariable name="target[9].id" valueReference="345" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="102" -->
    <ScalarVariable name="target[9].measured" valueReference="346" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="103" -->
    <ScalarVariable name="target[9].x_meas_m" valueReference="347" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="104" -->
    <ScalarVariable name="target[9].y_meas_m" valueReference="348" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="105" -->
    <ScalarVariable name="target[9].t_meas_s" valueReference="349" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="106" -->
    <ScalarVariable name="target[10].id" valueReference="350" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="107" -->
    <ScalarVariable name="target[10].measured" valueReference="351" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="108" -->
    <ScalarVariable name="target[10].x_meas_m" valueReference="352" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="109" -->
    <ScalarVariable name="target[10].y_meas_m" valueReference="353" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="110" -->
    <ScalarVariable name="target[10].t_meas_s" valueReference="354" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="111" -->
    <ScalarVariable name="target[11].id" valueReference="355" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="112" -->
    <ScalarVariable name="target[11].measured" valueReference="356" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="113" -->
    <ScalarVariable name="target[11].x_meas_m" valueReference="357" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="114" -->
    <ScalarVariable name="target[11].y_meas_m" valueReference="358" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="115" -->
    <ScalarVariable name="target[11].t_meas_s" valueReference="359" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="116" -->
    <ScalarVariable name="target[12].id" valueReference="360" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="117" -->
    <ScalarVariable name="target[12].measured" valueReference="361" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="118" -->
    <ScalarVariable name="target[12].x_meas_m" valueReference="362" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="119" -->
    <ScalarVariable name="target[12].y_meas_m" valueReference="363" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="120" -->
    <ScalarVariable name="target[12].t_meas_s" valueReference="364" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="121" -->
    <ScalarVariable name="target[13].id" valueReference="365" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="122" -->
    <ScalarVariable name="target[13].measured" valueReference="366" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="123" -->
    <ScalarVariable name="target[13].x_meas_m" valueReference="367" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="124" -->
    <ScalarVariable name="target[13].y_meas_m" valueReference="368" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="125" -->
    <ScalarVariable name="target[13].t_meas_s" valueReference="369" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="126" -->
    <ScalarVariable name="target[14].id" valueReference="370" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="127" -->
    <ScalarVariable name="target[14].measured" valueReference="371" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="128" -->
    <ScalarVariable name="target[14].x_meas_m" valueReference="372" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="129" -->
    <ScalarVariable name="target[14].y_meas_m" valueReference="373" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="130" -->
    <ScalarVariable name="target[14].t_meas_s" valueReference="374" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="131" -->
    <ScalarVariable name="target[15].id" valueReference="375" description="Id of the target in this slot (-1: empty)" causality="input" variability="discrete">
      <Integer min="-1" max="2147483647" start="-1"/>
    </ScalarVariable>
    <!-- index="132" -->
    <ScalarVariable name="target[15].measured" valueReference="376" description="A measurement of this slot&apos;s target is available" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index="133" -->
    <ScalarVariable name="target[15].x_meas_m" valueReference="377" description="Measured position east" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="134" -->
    <ScalarVariable name="target[15].y_meas_m" valueReference="378" description="Measured position north" causality="input" variability="continuous">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="135" -->
    <ScalarVariable name="target[15].t_meas_s" valueReference="379" description="Time of the measurement" causality="input" variability="continuous">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="136" -->
    <ScalarVariable name="roll_cmd_rad" valueReference="600" description="Commanded roll" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="137" -->
    <ScalarVariable name="pitch_cmd_rad" valueReference="601" description="Commanded pitch" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index="138" -->
    <ScalarVariable name="thrust_cmd" valueReference="602" description="Commanded normalized thrust" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index="139" -->
    <ScalarVariable name="ref_x_m" valueReference="603" description="Reference position east (first horizon step)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="140" -->
    <ScalarVariable name="ref_y_m" valueReference="604" description="Reference position north (first horizon step)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="141" -->
    <ScalarVariable name="ref_z_m" valueReference="605" description="Reference altitude (first horizon step)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="142" -->
    <ScalarVariable name="z_required_m" valueReference="606" description="Largest unclamped required altitude of the tracked set over the horizon" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="143" -->
    <ScalarVariable name="wind_est_x_m_s" valueReference="607" description="Estimated wind east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="144" -->
    <ScalarVariable name="wind_est_y_m_s" valueReference="608" description="Estimated wind north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="145" -->
    <ScalarVariable name="mpc_status" valueReference="620" description="0 unconstrained optimum, 1 constrained QP, 2 fallback" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="146" -->
    <ScalarVariable name="fallback_count" valueReference="621" description="Number of MPC fallbacks so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="147" -->
    <ScalarVariable name="active_constraints" valueReference="622" description="Active inequality constraints at the solution" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="148" -->
    <ScalarVariable name="band" valueReference="623" description="Altitude band of the MPC matrices" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="149" -->
    <ScalarVariable name="tracked_count" valueReference="624" description="Targets in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="150" -->
    <ScalarVariable name="rejection_events" valueReference="625" description="Rejections and re-admissions so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="151" -->
    <ScalarVariable name="target[0].tracked" valueReference="700" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="152" -->
    <ScalarVariable name="target[0].rejected" valueReference="701" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="153" -->
    <ScalarVariable name="target[0].predicted_in_view" valueReference="702" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="154" -->
    <ScalarVariable name="target[1].tracked" valueReference="703" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="155" -->
    <ScalarVariable name="target[1].rejected" valueReference="704" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="156" -->
    <ScalarVariable name="target[1].predicted_in_view" valueReference="705" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="157" -->
    <ScalarVariable name="target[2].tracked" valueReference="706" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="158" -->
    <ScalarVariable name="target[2].rejected" valueReference="707" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="159" -->
    <ScalarVariable name="target[2].predicted_in_view" valueReference="708" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="160" -->
    <ScalarVariable name="target[3].tracked" valueReference="709" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="161" -->
    <ScalarVariable name="target[3].rejected" valueReference="710" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="162" -->
    <ScalarVariable name="target[3].predicted_in_view" valueReference="711" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="163" -->
    <ScalarVariable name="target[4].tracked" valueReference="712" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="164" -->
    <ScalarVariable name="target[4].rejected" valueReference="713" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="165" -->
    <ScalarVariable name="target[4].predicted_in_view" valueReference="714" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="166" -->
    <ScalarVariable name="target[5].tracked" valueReference="715" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="167" -->
    <ScalarVariable name="target[5].rejected" valueReference="716" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="168" -->
    <ScalarVariable name="target[5].predicted_in_view" valueReference="717" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="169" -->
    <ScalarVariable name="target[6].tracked" valueReference="718" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="170" -->
    <ScalarVariable name="target[6].rejected" valueReference="719" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="171" -->
    <ScalarVariable name="target[6].predicted_in_view" valueReference="720" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="172" -->
    <ScalarVariable name="target[7].tracked" valueReference="721" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="173" -->
    <ScalarVariable name="target[7].rejected" valueReference="722" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="174" -->
    <ScalarVariable name="target[7].predicted_in_view" valueReference="723" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="175" -->
    <ScalarVariable name="target[8].tracked" valueReference="724" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="176" -->
    <ScalarVariable name="target[8].rejected" valueReference="725" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="177" -->
    <ScalarVariable name="target[8].predicted_in_view" valueReference="726" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="178" -->
    <ScalarVariable name="target[9].tracked" valueReference="727" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="179" -->
    <ScalarVariable name="target[9].rejected" valueReference="728" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="180" -->
    <ScalarVariable name="target[9].predicted_in_view" valueReference="729" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="181" -->
    <ScalarVariable name="target[10].tracked" valueReference="730" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="182" -->
    <ScalarVariable name="target[10].rejected" valueReference="731" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="183" -->
    <ScalarVariable name="target[10].predicted_in_view" valueReference="732" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="184" -->
    <ScalarVariable name="target[11].tracked" valueReference="733" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="185" -->
    <ScalarVariable name="target[11].rejected" valueReference="734" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="186" -->
    <ScalarVariable name="target[11].predicted_in_view" valueReference="735" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="187" -->
    <ScalarVariable name="target[12].tracked" valueReference="736" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="188" -->
    <ScalarVariable name="target[12].rejected" valueReference="737" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="189" -->
    <ScalarVariable name="target[12].predicted_in_view" valueReference="738" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="190" -->
    <ScalarVariable name="target[13].tracked" valueReference="739" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="191" -->
    <ScalarVariable name="target[13].rejected" valueReference="740" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="192" -->
    <ScalarVariable name="target[13].predicted_in_view" valueReference="741" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="193" -->
    <ScalarVariable name="target[14].tracked" valueReference="742" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="194" -->
    <ScalarVariable name="target[14].rejected" valueReference="743" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="195" -->
    <ScalarVariable name="target[14].predicted_in_view" valueReference="744" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="196" -->
    <ScalarVariable name="target[15].tracked" valueReference="745" description="The slot&apos;s target is in the tracked set" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="197" -->
    <ScalarVariable name="target[15].rejected" valueReference="746" description="The slot&apos;s target is rejected" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="198" -->
    <ScalarVariable name="target[15].predicted_in_view" valueReference="747" description="The estimated position is in the field of view now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
