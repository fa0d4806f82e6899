<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="servo" instantiationToken="{9a61f3c8-5e27-4b9d-8f40-2c7d1e6b3a95}" description="Camera-independent homography visual servo (Mehta &amp; Dixon, teach by showing): 6-DOF velocity commands from live, desired and reference pixels" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="servo" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Float64 name="k_v" valueReference="1" description="Translation gain k_v" causality="parameter" variability="fixed" unit="1/s" min="1e-6" max="1000.0" start="1.0"/>
    <Float64 name="k_w" valueReference="2" description="Rotation gain k_w" causality="parameter" variability="fixed" unit="1/s" min="1e-6" max="1000.0" start="1.0"/>
    <Float64 name="z1_star_hat_m" valueReference="3" description="Constant estimate of the reference depth of point 0" causality="parameter" variability="fixed" unit="m" min="1e-6" max="1000000.0" start="1.5"/>
    <Float64 name="a_hat_fx_px" valueReference="4" description="Live camera guess A^: focal length x" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="a_hat_fy_px" valueReference="5" description="Live camera guess A^: focal length y" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="a_hat_skew_px" valueReference="6" description="Live camera guess A^: skew" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="a_hat_cx_px" valueReference="7" description="Live camera guess A^: principal point x" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="320.0"/>
    <Float64 name="a_hat_cy_px" valueReference="8" description="Live camera guess A^: principal point y" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="240.0"/>
    <Float64 name="a_d_hat_fx_px" valueReference="9" description="Teaching camera guess A^_d: focal length x" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="a_d_hat_fy_px" valueReference="10" description="Teaching camera guess A^_d: focal length y" causality="parameter" variability="fixed" unit="px" min="0.001" max="10000000.0" start="800.0"/>
    <Float64 name="a_d_hat_skew_px" valueReference="11" description="Teaching camera guess A^_d: skew" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="a_d_hat_cx_px" valueReference="12" description="Teaching camera guess A^_d: principal point x" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="320.0"/>
    <Float64 name="a_d_hat_cy_px" valueReference="13" description="Teaching camera guess A^_d: principal point y" causality="parameter" variability="fixed" unit="px" min="-1000000.0" max="1000000.0" start="240.0"/>
    <Float64 name="normal_x" valueReference="14" description="Approximate plane normal in F* (estimated coordinates) x" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="normal_y" valueReference="15" description="Approximate plane normal in F* (estimated coordinates) y" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="normal_z" valueReference="16" description="Approximate plane normal in F* (estimated coordinates) z" causality="parameter" variability="fixed" unit="1" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rate_step_s" valueReference="17" description="Time step tau of the directional difference of the rates" causality="parameter" variability="fixed" unit="s" min="1e-6" max="1.0" start="0.001"/>
    <Int32 name="n_points" valueReference="30" description="Number of feature points used (slots 0 .. n_points-1)" causality="parameter" variability="fixed" min="4" max="8" start="4"/>
    <Boolean name="require_in_image" valueReference="31" description="Refuse live features flagged outside the image (status 2)" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="feature[0].u_px" valueReference="100" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[0].v_px" valueReference="101" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[0].in_front" valueReference="102" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[0].in_image" valueReference="103" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[0].u_px" valueReference="140" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[0].v_px" valueReference="141" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[0].du_px_s" valueReference="142" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[0].dv_px_s" valueReference="143" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[0].u_px" valueReference="180" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[0].v_px" valueReference="181" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[1].u_px" valueReference="104" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[1].v_px" valueReference="105" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[1].in_front" valueReference="106" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[1].in_image" valueReference="107" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[1].u_px" valueReference="144" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[1].v_px" valueReference="145" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[1].du_px_s" valueReference="146" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[1].dv_px_s" valueReference="147" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[1].u_px" valueReference="182" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[1].v_px" valueReference="183" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[2].u_px" valueReference="108" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[2].v_px" valueReference="109" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[2].in_front" valueReference="110" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[2].in_image" valueReference="111" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[2].u_px" valueReference="148" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[2].v_px" valueReference="149" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[2].du_px_s" valueReference="150" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[2].dv_px_s" valueReference="151" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[2].u_px" valueReference="184" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[2].v_px" valueReference="185" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[3].u_px" valueReference="112" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[3].v_px" valueReference="113" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[3].in_front" valueReference="114" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[3].in_image" valueReference="115" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[3].u_px" valueReference="152" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[3].v_px" valueReference="153" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[3].du_px_s" valueReference="154" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[3].dv_px_s" valueReference="155" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[3].u_px" valueReference="186" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[3].v_px" valueReference="187" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[4].u_px" valueReference="116" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[4].v_px" valueReference="117" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[4].in_front" valueReference="118" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[4].in_image" valueReference="119" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[4].u_px" valueReference="156" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[4].v_px" valueReference="157" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[4].du_px_s" valueReference="158" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[4].dv_px_s" valueReference="159" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[4].u_px" valueReference="188" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[4].v_px" valueReference="189" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[5].u_px" valueReference="120" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[5].v_px" valueReference="121" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[5].in_front" valueReference="122" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[5].in_image" valueReference="123" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[5].u_px" valueReference="160" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[5].v_px" valueReference="161" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[5].du_px_s" valueReference="162" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[5].dv_px_s" valueReference="163" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[5].u_px" valueReference="190" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[5].v_px" valueReference="191" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[6].u_px" valueReference="124" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[6].v_px" valueReference="125" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[6].in_front" valueReference="126" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[6].in_image" valueReference="127" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[6].u_px" valueReference="164" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[6].v_px" valueReference="165" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[6].du_px_s" valueReference="166" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[6].dv_px_s" valueReference="167" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[6].u_px" valueReference="192" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[6].v_px" valueReference="193" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[7].u_px" valueReference="128" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="feature[7].v_px" valueReference="129" description="Live image p(t): pixel of the point" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Boolean name="feature[7].in_front" valueReference="130" description="The live point is in front of the camera" causality="input" variability="discrete" start="true"/>
    <Boolean name="feature[7].in_image" valueReference="131" description="The live point is inside the image" causality="input" variability="discrete" start="true"/>
    <Float64 name="desired[7].u_px" valueReference="168" description="Desired image p_d(t): pixel u" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[7].v_px" valueReference="169" description="Desired image p_d(t): pixel v" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[7].du_px_s" valueReference="170" description="Desired pixel rate dp_d/dt: u" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="desired[7].dv_px_s" valueReference="171" description="Desired pixel rate dp_d/dt: v" causality="input" variability="continuous" unit="px/s" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[7].u_px" valueReference="194" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="reference[7].v_px" valueReference="195" description="Reference image p* (last taught frame)" causality="input" variability="continuous" unit="px" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="v_c_x_m_s" valueReference="300" description="Linear velocity command, camera frame x" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="v_c_y_m_s" valueReference="301" description="Linear velocity command, camera frame y" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="v_c_z_m_s" valueReference="302" description="Linear velocity command, camera frame z (optical axis)" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="w_c_x_rad_s" valueReference="303" description="Angular velocity command, camera frame x" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="w_c_y_rad_s" valueReference="304" description="Angular velocity command, camera frame y" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="w_c_z_rad_s" valueReference="305" description="Angular velocity command, camera frame z" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="e_v_x" valueReference="306" description="Translation error e_v = m_e - m_ed, x (normalized coordinate)" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="e_v_y" valueReference="307" description="Translation error e_v, y (normalized coordinate)" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="e_v_z" valueReference="308" description="Translation error e_v, z (log depth ratio)" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="e_wn_x_rad" valueReference="309" description="Rotation tracking error e_wn = e_w - e_wd, x" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="e_wn_y_rad" valueReference="310" description="Rotation tracking error e_wn, y" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="e_wn_z_rad" valueReference="311" description="Rotation tracking error e_wn, z" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="e_v_norm" valueReference="312" description="Norm of e_v" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="e_wn_norm_rad" valueReference="313" description="Norm of e_wn" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="z1_hat_m" valueReference="314" description="Depth estimate of point 0: alpha_1 * z1_star_hat_m" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="de_wd_x_rad_s" valueReference="315" description="Desired rotation-error rate used, x" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="de_wd_y_rad_s" valueReference="316" description="Desired rotation-error rate used, y" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="de_wd_z_rad_s" valueReference="317" description="Desired rotation-error rate used, z" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="dm_ed_x_1_s" valueReference="318" description="Desired extended-coordinate rate used, x" causality="output" variability="discrete" initial="calculated" unit="1/s"/>
    <Float64 name="dm_ed_y_1_s" valueReference="319" description="Desired extended-coordinate rate used, y" causality="output" variability="discrete" initial="calculated" unit="1/s"/>
    <Float64 name="dm_ed_z_1_s" valueReference="320" description="Desired extended-coordinate rate used, z" causality="output" variability="discrete" initial="calculated" unit="1/s"/>
    <Float64 name="live_h_condition" valueReference="321" description="sigma_1 / sigma_3 of the live homography (0: not estimated)" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="desired_h_condition" valueReference="322" description="sigma_1 / sigma_3 of the desired homography (0: not estimated)" causality="output" variability="discrete" initial="calculated" unit="1"/>
    <Int32 name="status" valueReference="330" description="-1 not run; 0 ok; 1 behind camera; 2 out of image; 3 live H; 4 desired H; 5 L_w singular; 6 L_v singular; 7 non-finite; 8 count mismatch; 9 rate difference" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="status_index" valueReference="331" description="Feature index for status 1 and 2, else -1" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="homography_status" valueReference="332" description="For status 3, 4, 9: 1 too few points, 2 count mismatch, 3 degenerate, 4 non-finite, 5 inconsistent depth, 6 no positive-depth solution; else 0" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="live_solutions" valueReference="333" description="Decompositions of the live homography (4 general, 1 pure rotation)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="live_valid_solutions" valueReference="334" description="Live decompositions passing the positive-depth test" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="desired_solutions" valueReference="335" description="Decompositions of the desired homography" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="desired_valid_solutions" valueReference="336" description="Desired decompositions passing the positive-depth test" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="live_pure_rotation" valueReference="340" description="The live decomposition was treated as a pure rotation" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="300"/>
    <Output valueReference="301"/>
    <Output valueReference="302"/>
    <Output valueReference="303"/>
    <Output valueReference="304"/>
    <Output valueReference="305"/>
    <Output valueReference="306"/>
    <Output valueReference="307"/>
    <Output valueReference="308"/>
    <Output valueReference="309"/>
    <Output valueReference="310"/>
    <Output valueReference="311"/>
    <Output valueReference="312"/>
    <Output valueReference="313"/>
    <Output valueReference="314"/>
    <Output valueReference="315"/>
    <Output valueReference="316"/>
    <Output valueReference="317"/>
    <Output valueReference="318"/>
    <Output valueReference="319"/>
    <Output valueReference="320"/>
    <Output valueReference="321"/>
    <Output valueReference="322"/>
    <Output valueReference="330"/>
    <Output valueReference="331"/>
    <Output valueReference="332"/>
    <Output valueReference="333"/>
    <Output valueReference="334"/>
    <Output valueReference="335"/>
    <Output valueReference="336"/>
    <Output valueReference="340"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="317"/>
    <InitialUnknown valueReference="318"/>
    <InitialUnknown valueReference="319"/>
    <InitialUnknown valueReference="320"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="330"/>
    <InitialUnknown valueReference="331"/>
    <InitialUnknown valueReference="332"/>
    <InitialUnknown valueReference="333"/>
    <InitialUnknown valueReference="334"/>
    <InitialUnknown valueReference="335"/>
    <InitialUnknown valueReference="336"/>
    <InitialUnknown valueReference="340"/>
  </ModelStructure>
</fmiModelDescription>
