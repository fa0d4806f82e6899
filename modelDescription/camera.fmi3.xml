<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="camera" instantiationToken="{4d2c9e71-3a5b-4f08-9c6e-1b7a2d5e8f13}" description="6-DOF camera body for the homography visual servo: servo mode (driven by v_c, w_c, renders the target through its true intrinsics) or teach mode (flies a scripted trajectory, outputs p_d(t), its rates and p*)" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="camera" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="fx_px" valueReference="1" description="True intrinsics: focal length along x" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="fy_px" valueReference="2" description="True intrinsics: focal length along y" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="skew_px" valueReference="3" description="True intrinsics: skew" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="cx_px" valueReference="4" description="True intrinsics: principal point x" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="320.0"/>
    <Float64 name="cy_px" valueReference="5" description="True intrinsics: principal point y" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="240.0"/>
    <Float64 name="width_px" valueReference="6" description="Image width (features outside [0, width] are flagged)" causality="parameter" variability="fixed" unit="px" min="1.0" max="1000000.0" start="640.0"/>
    <Float64 name="height_px" valueReference="7" description="Image height (features outside [0, height] are flagged)" causality="parameter" variability="fixed" unit="px" min="1.0" max="1000000.0" start="480.0"/>
    <Float64 name="noise_std_px" valueReference="8" description="Standard deviation of the Gaussian pixel noise" causality="parameter" variability="fixed" unit="px" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="min_depth_m" valueReference="9" description="Points at or below this depth are behind the camera" causality="parameter" variability="fixed" unit="m" min="0.0" max="1000.0" start="1e-6"/>
    <Float64 name="lag_time_constant_s" valueReference="10" description="Servo mode: first-order velocity lag (0 = ideal)" causality="parameter" variability="fixed" unit="s" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="ref_x_m" valueReference="11" description="Reference pose F*: camera origin x (world)" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ref_y_m" valueReference="12" description="Reference pose F*: camera origin y (world)" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ref_z_m" valueReference="13" description="Reference pose F*: camera origin z (world)" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="1.5"/>
    <Float64 name="ref_qw" valueReference="14" description="Reference pose F*: quaternion w of world &lt;- camera" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="ref_qx" valueReference="15" description="Reference pose F*: quaternion x of world &lt;- camera" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="ref_qy" valueReference="16" description="Reference pose F*: quaternion y of world &lt;- camera" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="ref_qz" valueReference="17" description="Reference pose F*: quaternion z of world &lt;- camera" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="initial_rot_x_rad" valueReference="18" description="Servo mode: initial rotation offset (own frame) x" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.1"/>
    <Float64 name="initial_rot_y_rad" valueReference="19" description="Servo mode: initial rotation offset (own frame) y" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="-0.15"/>
    <Float64 name="initial_rot_z_rad" valueReference="20" description="Servo mode: initial rotation offset (own frame) z" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.3"/>
    <Float64 name="initial_offset_x_m" valueReference="21" description="Servo mode: initial offset (own frame) x" causality="parameter" variability="fixed" unit="m" min="-100.0" max="100.0" start="0.1"/>
    <Float64 name="initial_offset_y_m" valueReference="22" description="Servo mode: initial offset (own frame) y" causality="parameter" variability="fixed" unit="m" min="-100.0" max="100.0" start="0.05"/>
    <Float64 name="initial_offset_z_m" valueReference="23" description="Servo mode: initial offset (own frame) z" causality="parameter" variability="fixed" unit="m" min="-100.0" max="100.0" start="-0.2"/>
    <Float64 name="teach_duration_s" valueReference="24" description="Teach script duration T (0: one frame at F*)" causality="parameter" variability="fixed" unit="s" min="0.0" max="10000.0" start="0.0"/>
    <Float64 name="teach_frame_dt_s" valueReference="25" description="Teach script: time between recorded frames" causality="parameter" variability="fixed" unit="s" min="0.0001" max="10.0" start="0.01"/>
    <Float64 name="teach_start_rot_x_rad" valueReference="26" description="Teach script: start rotation offset x (in F*)" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_start_rot_y_rad" valueReference="27" description="Teach script: start rotation offset y (in F*)" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_start_rot_z_rad" valueReference="28" description="Teach script: start rotation offset z (in F*)" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_start_offset_x_m" valueReference="29" description="Teach script: start offset x (in F*)" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="teach_start_offset_y_m" valueReference="30" description="Teach script: start offset y (in F*)" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="teach_start_offset_z_m" valueReference="31" description="Teach script: start offset z (in F*)" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="teach_wiggle_rot_x_rad" valueReference="32" description="Teach script: wiggle rotation amplitude x" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_wiggle_rot_y_rad" valueReference="33" description="Teach script: wiggle rotation amplitude y" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_wiggle_rot_z_rad" valueReference="34" description="Teach script: wiggle rotation amplitude z" causality="parameter" variability="fixed" unit="rad" min="-3.0" max="3.0" start="0.0"/>
    <Float64 name="teach_wiggle_offset_x_m" valueReference="35" description="Teach script: wiggle offset amplitude x" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="teach_wiggle_offset_y_m" valueReference="36" description="Teach script: wiggle offset amplitude y" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="teach_wiggle_offset_z_m" valueReference="37" description="Teach script: wiggle offset amplitude z" causality="parameter" variability="fixed" unit="m" min="-10.0" max="10.0" start="0.0"/>
    <Float64 name="point[0].x_m" valueReference="60" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.2"/>
    <Float64 name="point[0].y_m" valueReference="61" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.15"/>
    <Float64 name="point[0].z_m" valueReference="62" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[1].x_m" valueReference="63" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.25"/>
    <Float64 name="point[1].y_m" valueReference="64" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="point[1].z_m" valueReference="65" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[2].x_m" valueReference="66" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="point[2].y_m" valueReference="67" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.22"/>
    <Float64 name="point[2].z_m" valueReference="68" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[3].x_m" valueReference="69" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.22"/>
    <Float64 name="point[3].y_m" valueReference="70" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.18"/>
    <Float64 name="point[3].z_m" valueReference="71" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[4].x_m" valueReference="72" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.05"/>
    <Float64 name="point[4].y_m" valueReference="73" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="point[4].z_m" valueReference="74" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[5].x_m" valueReference="75" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.32"/>
    <Float64 name="point[5].y_m" valueReference="76" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.03"/>
    <Float64 name="point[5].z_m" valueReference="77" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[6].x_m" valueReference="78" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.04"/>
    <Float64 name="point[6].y_m" valueReference="79" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.28"/>
    <Float64 name="point[6].z_m" valueReference="80" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="point[7].x_m" valueReference="81" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="-0.31"/>
    <Float64 name="point[7].y_m" valueReference="82" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.02"/>
    <Float64 name="point[7].z_m" valueReference="83" description="Target point on the plane (world frame); the first n_points are used" causality="parameter" variability="fixed" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Int32 name="n_points" valueReference="90" description="Number of target points rendered (slots 0 .. n_points-1)" causality="parameter" variability="fixed" min="4" max="8" start="4"/>
    <Int32 name="seed" valueReference="91" description="Seed of the pixel-noise generator" causality="parameter" variability="fixed" min="0" max="2147483647" start="1"/>
    <Int32 name="lag_substeps" valueReference="92" description="Sub-steps per doStep when the velocity lag is on" causality="parameter" variability="fixed" min="1" max="10000" start="10"/>
    <String name="mode" valueReference="95" description="servo: driven by v_c, w_c; teach: flies the teach script (p_d(t), p*)" causality="parameter" variability="fixed">
      <Start value="servo"/>
    </String>
    <Float64 name="v_c_x_m_s" valueReference="100" description="Commanded linear velocity, camera frame x" causality="input" variability="continuous" unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="v_c_y_m_s" valueReference="101" description="Commanded linear velocity, camera frame y" causality="input" variability="continuous" unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="v_c_z_m_s" valueReference="102" description="Commanded linear velocity, camera frame z (optical axis)" causality="input" variability="continuous" unit="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="w_c_x_rad_s" valueReference="103" description="Commanded angular velocity, camera frame x" causality="input" variability="continuous" unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="w_c_y_rad_s" valueReference="104" description="Commanded angular velocity, camera frame y" causality="input" variability="continuous" unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="w_c_z_rad_s" valueReference="105" description="Commanded angular velocity, camera frame z" causality="input" variability="continuous" unit="rad/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="feature[0].u_px" valueReference="200" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[0].v_px" valueReference="201" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[0].du_px_s" valueReference="202" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[0].dv_px_s" valueReference="203" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[0].in_front" valueReference="240" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[0].in_image" valueReference="250" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[0].u_px" valueReference="260" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[0].v_px" valueReference="261" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[1].u_px" valueReference="204" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[1].v_px" valueReference="205" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[1].du_px_s" valueReference="206" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[1].dv_px_s" valueReference="207" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[1].in_front" valueReference="241" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[1].in_image" valueReference="251" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[1].u_px" valueReference="262" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[1].v_px" valueReference="263" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[2].u_px" valueReference="208" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[2].v_px" valueReference="209" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[2].du_px_s" valueReference="210" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[2].dv_px_s" valueReference="211" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[2].in_front" valueReference="242" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[2].in_image" valueReference="252" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[2].u_px" valueReference="264" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[2].v_px" valueReference="265" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[3].u_px" valueReference="212" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[3].v_px" valueReference="213" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[3].du_px_s" valueReference="214" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[3].dv_px_s" valueReference="215" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[3].in_front" valueReference="243" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[3].in_image" valueReference="253" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[3].u_px" valueReference="266" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[3].v_px" valueReference="267" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[4].u_px" valueReference="216" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[4].v_px" valueReference="217" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[4].du_px_s" valueReference="218" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[4].dv_px_s" valueReference="219" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[4].in_front" valueReference="244" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[4].in_image" valueReference="254" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[4].u_px" valueReference="268" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[4].v_px" valueReference="269" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[5].u_px" valueReference="220" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[5].v_px" valueReference="221" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[5].du_px_s" valueReference="222" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[5].dv_px_s" valueReference="223" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[5].in_front" valueReference="245" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[5].in_image" valueReference="255" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[5].u_px" valueReference="270" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[5].v_px" valueReference="271" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[6].u_px" valueReference="224" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[6].v_px" valueReference="225" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[6].du_px_s" valueReference="226" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[6].dv_px_s" valueReference="227" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[6].in_front" valueReference="246" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[6].in_image" valueReference="256" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[6].u_px" valueReference="272" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[6].v_px" valueReference="273" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[7].u_px" valueReference="228" description="Pixel u (image right) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[7].v_px" valueReference="229" description="Pixel v (image down) of the point; teach mode: p_d(t)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="feature[7].du_px_s" valueReference="230" description="Teach mode: rate of p_d u (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Float64 name="feature[7].dv_px_s" valueReference="231" description="Teach mode: rate of p_d v (frame differences); servo mode: 0" causality="output" variability="discrete" initial="calculated" unit="px/s"/>
    <Boolean name="feature[7].in_front" valueReference="247" description="The point is in front of the camera (depth &gt; min_depth_m)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="feature[7].in_image" valueReference="257" description="The pixel lies inside the image [0, width] x [0, height]" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="reference[7].u_px" valueReference="274" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="reference[7].v_px" valueReference="275" description="Reference pixels p* (teach: last taught frame; servo: seen from F*)" causality="output" variability="discrete" initial="calculated" unit="px"/>
    <Float64 name="x_m" valueReference="280" description="True camera origin x (world)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="y_m" valueReference="281" description="True camera origin y (world)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="z_m" valueReference="282" description="True camera origin z (world)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="qw" valueReference="283" description="True orientation: quaternion w (&gt;= 0) of world &lt;- camera" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="qx" valueReference="284" description="True orientation: quaternion x of world &lt;- camera" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="qy" valueReference="285" description="True orientation: quaternion y of world &lt;- camera" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="qz" valueReference="286" description="True orientation: quaternion z of world &lt;- camera" causality="output" variability="discrete" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200"/>
    <Output valueReference="201"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="240"/>
    <Output valueReference="250"/>
    <Output valueReference="260"/>
    <Output valueReference="261"/>
    <Output valueReference="204"/>
    <Output valueReference="205"/>
    <Output valueReference="206"/>
    <Output valueReference="207"/>
    <Output valueReference="241"/>
    <Output valueReference="251"/>
    <Output valueReference="262"/>
    <Output valueReference="263"/>
    <Output valueReference="208"/>
    <Output valueReference="209"/>
    <Output valueReference="210"/>
    <Output valueReference="211"/>
    <Output valueReference="242"/>
    <Output valueReference="252"/>
    <Output valueReference="264"/>
    <Output valueReference="265"/>
    <Output valueReference="212"/>
    <Output valueReference="213"/>
    <Output valueReference="214"/>
    <Output valueReference="215"/>
    <Output valueReference="243"/>
    <Output valueReference="253"/>
    <Output valueReference="266"/>
    <Output valueReference="267"/>
    <Output valueReference="216"/>
    <Output valueReference="217"/>
    <Output valueReference="218"/>
    <Output valueReference="219"/>
    <Output valueReference="244"/>
    <Output valueReference="254"/>
    <Output valueReference="268"/>
    <Output valueReference="269"/>
    <Output valueReference="220"/>
    <Output valueReference="221"/>
    <Output valueReference="222"/>
    <Output valueReference="223"/>
    <Output valueReference="245"/>
    <Output valueReference="255"/>
    <Output valueReference="270"/>
    <Output valueReference="271"/>
    <Output valueReference="224"/>
    <Output valueReference="225"/>
    <Output valueReference="226"/>
    <Output valueReference="227"/>
    <Output valueReference="246"/>
    <Output valueReference="256"/>
    <Output valueReference="272"/>
    <Output valueReference="273"/>
    <Output valueReference="228"/>
    <Output valueReference="229"/>
    <Output valueReference="230"/>
    <Output valueReference="231"/>
    <Output valueReference="247"/>
    <Output valueReference="257"/>
    <Output valueReference="274"/>
    <Output valueReference="275"/>
    <Output valueReference="280"/>
    <Output valueReference="281"/>
    <Output valueReference="282"/>
    <Output valueReference="283"/>
    <Output valueReference="284"/>
    <Output valueReference="285"/>
    <Output valueReference="286"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="268"/>
    <InitialUnknown valueReference="269"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="270"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="274"/>
    <InitialUnknown valueReference="275"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="284"/>
    <InitialUnknown valueReference="285"/>
    <InitialUnknown valueReference="286"/>
  </ModelStructure>
</fmiModelDescription>
