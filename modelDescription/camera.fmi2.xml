<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="camera" guid="{4d2c9e71-3a5b-4f08-9c6e-1b7a2d5e8f13}" description="6-DOF camera body for the homography visual servo: servo mode (driven by v_c, w_c, renders the target through its true intrinsics) or teach mode (flies a scripted trajectory, outputs p_d(t), its rates and p*)" generationTool="uavtrack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="camera" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="px">
      <BaseUnit/>
    </Unit>
    <Unit name="px/s">
      <BaseUnit s="-1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="15.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index="1" -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="2" -->
    <ScalarVariable name="fx_px" valueReference="1" description="True intrinsics: focal length along x" causality="parameter" variability="fixed">
      <Real unit="px" min="0.001" max="10000000.0" start="800.0"/>
    </ScalarVariable>
    <!-- index="3" -->
    <ScalarVariable name="fy_px" valueReference="2" description="True intrinsics: focal length along y" causality="parameter" variability="fixed">
      <Real unit="px" min="0.001" max="10000000.0" start="800.0"/>
    </ScalarVariable>
    <!-- index="4" -->
    <ScalarVariable name="skew_px" valueReference="3" description="True intrinsics: skew" causality="parameter" variability="fixed">
      <Real unit="px" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="cx_px" valueReference="4" description="True intrinsics: principal point x" causality="parameter" variability="fixed">
      <Real unit="px" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="cy_px" valueReference="5" description="True intrinsics: principal point y" causality="parameter" variability="fixed">
      <Real unit="px" min="-1000000.0" max="1000000.0" start="240.0"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="width_px" valueReference="6" description="Image width (features outside [0, width] are flagged)" causality="parameter" variability="fixed">
      <Real unit="px" min="1.0" max="1000000.0" start="640.0"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="height_px" valueReference="7" description="Image height (features outside [0, height] are flagged)" causality="parameter" variability="fixed">
      <Real unit="px" min="1.0" max="1000000.0" start="480.0"/>
    </ScalarVariable>
    <!-- index="9" -->
    <ScalarVariable name="noise_std_px" valueReference="8" description="Standard deviation of the Gaussian pixel noise" causality="parameter" variability="fixed">
      <Real unit="px" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="10" -->
    <ScalarVariable name="min_depth_m" valueReference="9" description="Points at or below this depth are behind the camera" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1000.0" start="1e-6"/>
    </ScalarVariable>
    <!-- index="11" -->
    <ScalarVariable name="lag_time_constant_s" valueReference="10" description="Servo mode: first-order velocity lag (0 = ideal)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="12" -->
    <ScalarVariable name="ref_x_m" valueReference="11" description="Reference pose F*: camera origin x (world)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="13" -->
    <ScalarVariable name="ref_y_m" valueReference="12" description="Reference pose F*: camera origin y (world)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="14" -->
    <ScalarVariable name="ref_z_m" valueReference="13" description="Reference pose F*: camera origin z (world)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index="15" -->
    <ScalarVariable name="ref_qw" valueReference="14" description="Reference pose F*: quaternion w of world &lt;- camera" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="16" -->
    <ScalarVariable name="ref_qx" valueReference="15" description="Reference pose F*: quaternion x of world &lt;- camera" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="17" -->
    <ScalarVariable name="ref_qy" valueReference="16" description="Reference pose F*: quaternion y of world &lt;- camera" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="18" -->
    <ScalarVariable name="ref_qz" valueReference="17" description="Reference pose F*: quaternion z of world &lt;- camera" causality="parameter" variability="fixed">
      <Real unit="1" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="19" -->
    <ScalarVariable name="initial_rot_x_rad" valueReference="18" description="Servo mode: initial rotation offset (own frame) x" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.1"/>
    </ScalarVariable>
    <!-- index="20" -->
    <ScalarVariable name="initial_rot_y_rad" valueReference="19" description="Servo mode: initial rotation offset (own frame) y" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="-0.15"/>
    </ScalarVariable>
    <!-- index="21" -->
    <ScalarVariable name="initial_rot_z_rad" valueReference="20" description="Servo mode: initial rotation offset (own frame) z" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.3"/>
    </ScalarVariable>
    <!-- index="22" -->
    <ScalarVariable name="initial_offset_x_m" valueReference="21" description="Servo mode: initial offset (own frame) x" causality="parameter" variability="fixed">
      <Real unit="m" min="-100.0" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index="23" -->
    <ScalarVariable name="initial_offset_y_m" valueReference="22" description="Servo mode: initial offset (own frame) y" causality="parameter" variability="fixed">
      <Real unit="m" min="-100.0" max="100.0" start="0.05"/>
    </ScalarVariable>
    <!-- index="24" -->
    <ScalarVariable name="initial_offset_z_m" valueReference="23" description="Servo mode: initial offset (own frame) z" causality="parameter" variability="fixed">
      <Real unit="m" min="-100.0" max="100.0" start="-0.2"/>
    </ScalarVariable>
    <!-- index="25" -->
    <ScalarVariable name="teach_duration_s" valueReference="24" description="Teach script duration T (0: one frame at F*)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="26" -->
    <ScalarVariable name="teach_frame_dt_s" valueReference="25" description="Teach script: time between recorded frames" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- index="27" -->
    <ScalarVariable name="teach_start_rot_x_rad" valueReference="26" description="Teach script: start rotation offset x (in F*)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="28" -->
    <ScalarVariable name="teach_start_rot_y_rad" valueReference="27" description="Teach script: start rotation offset y (in F*)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="29" -->
    <ScalarVariable name="teach_start_rot_z_rad" valueReference="28" description="Teach script: start rotation offset z (in F*)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="30" -->
    <ScalarVariable name="teach_start_offset_x_m" valueReference="29" description="Teach script: start offset x (in F*)" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="31" -->
    <ScalarVariable name="teach_start_offset_y_m" valueReference="30" description="Teach script: start offset y (in F*)" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="32" -->
    <ScalarVariable name="teach_start_offset_z_m" valueReference="31" description="Teach script: start offset z (in F*)" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="33" -->
    <ScalarVariable name="teach_wiggle_rot_x_rad" valueReference="32" description="Teach script: wiggle rotation amplitude x" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="34" -->
    <ScalarVariable name="teach_wiggle_rot_y_rad" valueReference="33" description="Teach script: wiggle rotation amplitude y" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="35" -->
    <ScalarVariable name="teach_wiggle_rot_z_rad" valueReference="34" description="Teach script: wiggle rotation amplitude z" causality="parameter" variability="fixed">
      <Real unit="rad" min="-3.0" max="3.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="36" -->
    <ScalarVariable name="teach_wiggle_offset_x_m" valueReference="35" description="Teach script: wiggle offset amplitude x" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="37" -->
    <ScalarVariable name="teach_wiggle_offset_y_m" valueReference="36" description="Teach script: wiggle offset amplitude y" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="38" -->
    <ScalarVariable name="teach_wiggle_offset_z_m" valueReference="37" description="Teach script: wiggle offset amplitude z" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="39" -->
    <ScalarVariable name="point[0].x_m" valueReference="60" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.2"/>
    </ScalarVariable>
    <!-- index="40" -->
    <ScalarVariable name="point[0].y_m" valueReference="61" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.15"/>
    </ScalarVariable>
    <!-- index="41" -->
    <ScalarVariable name="point[0].z_m" valueReference="62" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="42" -->
    <ScalarVariable name="point[1].x_m" valueReference="63" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index="43" -->
    <ScalarVariable name="point[1].y_m" valueReference="64" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index="44" -->
    <ScalarVariable name="point[1].z_m" valueReference="65" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="45" -->
    <ScalarVariable name="point[2].x_m" valueReference="66" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index="46" -->
    <ScalarVariable name="point[2].y_m" valueReference="67" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.22"/>
    </ScalarVariable>
    <!-- index="47" -->
    <ScalarVariable name="point[2].z_m" valueReference="68" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="48" -->
    <ScalarVariable name="point[3].x_m" valueReference="69" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.22"/>
    </ScalarVariable>
    <!-- index="49" -->
    <ScalarVariable name="point[3].y_m" valueReference="70" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.18"/>
    </ScalarVariable>
    <!-- index="50" -->
    <ScalarVariable name="point[3].z_m" valueReference="71" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="51" -->
    <ScalarVariable name="point[4].x_m" valueReference="72" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.05"/>
    </ScalarVariable>
    <!-- index="52" -->
    <ScalarVariable name="point[4].y_m" valueReference="73" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index="53" -->
    <ScalarVariable name="point[4].z_m" valueReference="74" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="54" -->
    <ScalarVariable name="point[5].x_m" valueReference="75" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.32"/>
    </ScalarVariable>
    <!-- index="55" -->
    <ScalarVariable name="point[5].y_m" valueReference="76" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.03"/>
    </ScalarVariable>
    <!-- index="56" -->
    <ScalarVariable name="point[5].z_m" valueReference="77" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="57" -->
    <ScalarVariable name="point[6].x_m" valueReference="78" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.04"/>
    </ScalarVariable>
    <!-- index="58" -->
    <ScalarVariable name="point[6].y_m" valueReference="79" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.28"/>
    </ScalarVariable>
    <!-- index="59" -->
    <ScalarVariable name="point[6].z_m" valueReference="80" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="60" -->
    <ScalarVariable name="point[7].x_m" valueReference="81" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="-0.31"/>
    </ScalarVariable>
    <!-- index="61" -->
    <ScalarVariable name="point[7].y_m" valueReference="82" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.02"/>
    </ScalarVariable>
    <!-- index="62" -->
    <ScalarVariable name="point[7].z_m" valueReference="83" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="63" -->
    <ScalarVariable name="n_points" valueReference="90" description="Number of target points rendered (slots 0 .. n_points-1)" causality="parameter" variability="fixed">
      <Integer min="4" max="8" start="4"/>
    </ScalarVariable>
    <!-- index="64" -->
    <ScalarVariable name="seed" valueReference="91" description="Seed of the pixel-noise generator" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index="65" -->
    <ScalarVariable name="lag_substeps" valueReference="92" description="Sub-steps per doStep when the velocity lag is on" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="10"/>
    </ScalarVariable>
    <!-- index="66" -->
    <ScalarVariable name="mode" valueReference="95" description="servo: driven by v_c, w_c; teach: flies the teach script (p_d(t), p*)" causality="parameter" variability="fixed">
      <String start="servo"/>
    </ScalarVariable>
    <!-- index="67" -->
    <ScalarVariable name="v_c_x_m_s" valueReference="100" description="Commanded linear velocity, camera frame x" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="68" -->
    <ScalarVariable name="v_c_y_m_s" valueReference="101" description="Commanded linear velocity, camera frame y" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="69" -->
    <ScalarVariable name="v_c_z_m_s" valueReference="102" description="Commanded linear velocity, camera frame z (optical axis)" causality="input" variability="continuous">
      <Real unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="70" -->
    <ScalarVariable name="w_c_x_rad_s" valueReference="103" description="Commanded angular velocity, camera frame x" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="71" -->
    <ScalarVariable name="w_c_y_rad_s" valueReference="104" description="Commanded angular velocity, camera frame y" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="72" -->
    <ScalarVariable name="w_c_z_rad_s" valueReference="105" description="Commanded angular velocity, camera frame z" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="73" -->
    <ScalarVariable name="feature[0].u_px" valueReference="200" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="74" -->
    <ScalarVariable name="feature[0].v_px" valueReference="201" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="75" -->
    <ScalarVariable name="feature[0].du_px_s" valueReference="202" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="76" -->
    <ScalarVariable name="feature[0].dv_px_s" valueReference="203" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="77" -->
    <ScalarVariable name="feature[0].in_front" valueReference="240" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="78" -->
    <ScalarVariable name="feature[0].in_image" valueReference="250" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="79" -->
    <ScalarVariable name="reference[0].u_px" valueReference="260" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="80" -->
    <ScalarVariable name="reference[0].v_px" valueReference="261" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="81" -->
    <ScalarVariable name="feature[1].u_px" valueReference="204" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="82" -->
    <ScalarVariable name="feature[1].v_px" valueReference="205" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="83" -->
    <ScalarVariable name="feature[1].du_px_s" valueReference="206" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="84" -->
    <ScalarVariable name="feature[1].dv_px_s" valueReference="207" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="85" -->
    <ScalarVariable name="feature[1].in_front" valueReference="241" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="86" -->
    <ScalarVariable name="feature[1].in_image" valueReference="251" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="87" -->
    <ScalarVariable name="reference[1].u_px" valueReference="262" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="88" -->
    <ScalarVariable name="reference[1].v_px" valueReference="263" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="89" -->
    <ScalarVariable name="feature[2].u_px" valueReference="208" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="90" -->
    <ScalarVariable name="feature[2].v_px" valueReference="209" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="91" -->
    <ScalarVariable name="feature[2].du_px_s" valueReference="210" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="92" -->
    <ScalarVariable name="feature[2].dv_px_s" valueReference="211" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="93" -->
    <ScalarVariable name="feature[2].in_front" valueReference="242" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="94" -->
    <ScalarVariable name="feature[2].in_image" valueReference="252" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="95" -->
    <ScalarVariable name="reference[2].u_px" valueReference="264" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="96" -->
    <ScalarVariable name="reference[2].v_px" valueReference="265" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="97" -->
    <ScalarVariable name="feature[3].u_px" valueReference="212" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="98" -->
    <ScalarVariable name="feature[3].v_px" valueReference="213" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="99" -->
    <ScalarVariable name="feature[3].du_px_s" valueReference="214" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="100" -->
    <ScalarVariable name="feature[3].dv_px_s" valueReference="215" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="101" -->
    <ScalarVariable name="feature[3].in_front" valueReference="243" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="102" -->
    <ScalarVariable name="feature[3].in_image" valueReference="253" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="103" -->
    <ScalarVariable name="reference[3].u_px" valueReference="266" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="104" -->
    <ScalarVariable name="reference[3].v_px" valueReference="267" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="105" -->
    <ScalarVariable name="feature[4].u_px" valueReference="216" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="106" -->
    <ScalarVariable name="feature[4].v_px" valueReference="217" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="107" -->
    <ScalarVariable name="feature[4].du_px_s" valueReference="218" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="108" -->
    <ScalarVariable name="feature[4].dv_px_s" valueReference="219" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="109" -->
    <ScalarVariable name="feature[4].in_front" valueReference="244" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="110" -->
    <ScalarVariable name="feature[4].in_image" valueReference="254" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="111" -->
    <ScalarVariable name="reference[4].u_px" valueReference="268" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="112" -->
    <ScalarVariable name="reference[4].v_px" valueReference="269" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="113" -->
    <ScalarVariable name="feature[5].u_px" valueReference="220" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="114" -->
    <ScalarVariable name="feature[5].v_px" valueReference="221" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="115" -->
    <ScalarVariable name="feature[5].du_px_s" valueReference="222" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="116" -->
    <ScalarVariable name="feature[5].dv_px_s" valueReference="223" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="117" -->
    <ScalarVariable name="feature[5].in_front" valueReference="245" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="118" -->
    <ScalarVariable name="feature[5].in_image" valueReference="255" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="119" -->
    <ScalarVariable name="reference[5].u_px" valueReference="270" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="120" -->
    <ScalarVariable name="reference[5].v_px" valueReference="271" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="121" -->
    <ScalarVariable name="feature[6].u_px" valueReference="224" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="122" -->
    <ScalarVariable name="feature[6].v_px" valueReference="225" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="123" -->
    <ScalarVariable name="feature[6].du_px_s" valueReference="226" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="124" -->
    <ScalarVariable name="feature[6].dv_px_s" valueReference="227" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="125" -->
    <ScalarVariable name="feature[6].in_front" valueReference="246" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="126" -->
    <ScalarVariable name="feature[6].in_image" valueReference="256" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="127" -->
    <ScalarVariable name="reference[6].u_px" valueReference="272" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="128" -->
    <ScalarVariable name="reference[6].v_px" valueReference="273" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="129" -->
    <ScalarVariable name="feature[7].u_px" valueReference="228" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="130" -->
    <ScalarVariable name="feature[7].v_px" valueReference="229" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="131" -->
    <ScalarVariable name="feature[7].du_px_s" valueReference="230" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="132" -->
    <ScalarVariable name="feature[7].dv_px_s" valueReference="231" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="px/s"/>
    </ScalarVariable>
    <!-- index="133" -->
    <ScalarVariable name="feature[7].in_front" valueReference="247" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="134" -->
    <ScalarVariable name="feature[7].in_image" valueReference="257" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="135" -->
    <ScalarVariable name="reference[7].u_px" valueReference="274" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="136" -->
    <ScalarVariable name="reference[7].v_px" valueReference="275" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated">
      <Real unit="px"/>
    </ScalarVariable>
    <!-- index="137" -->
    <ScalarVariable name="x_m" valueReference="280" description="True camera origin x (world)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="138" -->
    <ScalarVariable name="y_m" valueReference="281" description="True camera origin y (world)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="139" -->
    <ScalarVariable name="z_m" valueReference="282" description="True camera origin z (world)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="140" -->
    <ScalarVariable name="qw" valueReference="283" description="True orientation: quaternion w (&gt;= 0) of world &lt;- camera" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index="141" -->
    <ScalarVariable name="qx" valueReference="284" description="True orientation: quaternion x of world &lt;- camera" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index="142" -->
    <ScalarVariable name="qy" valueReference="285" description="True orientation: quaternion y of world &lt;- camera" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index="143" -->
    <ScalarVariable name="qz" valueReference="286" description="True orientation: quaternion z of world &lt;- camera" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
