<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="targets" instantiationToken="{9d2e4f70-1b3a-4c58-a6e1-5f7c0d8b3e03}" description="Ground targets (synthetic walkers/bikers/cars or CSV replay) and their measurements" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="targets" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <Unit name="1/s">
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="spread_m" valueReference="1" description="Synthetic: diameter of the disc of initial positions (group: of the slots)" causality="parameter" variability="fixed" unit="m" min="0.0" max="100000.0" start="40.0"/>
    <Float64 name="center_x_m" valueReference="2" description="Synthetic: center of that disc, east" causality="parameter" variability="fixed" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="center_y_m" valueReference="3" description="Synthetic: center of that disc, north" causality="parameter" variability="fixed" unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    <Float64 name="roam_radius_m" valueReference="4" description="Synthetic: targets turn back beyond this distance from the center (0 = free)" causality="parameter" variability="fixed" unit="m" min="0.0" max="1000000.0" start="20.0"/>
    <Float64 name="rate_hz" valueReference="5" description="Measurement rate" causality="parameter" variability="fixed" unit="1/s" min="0.01" max="1000.0" start="5.0"/>
    <Float64 name="noise_sigma_m" valueReference="6" description="Standard deviation of the Gaussian measurement noise per axis" causality="parameter" variability="fixed" unit="m" min="0.0" max="100.0" start="0.0"/>
    <Float64 name="dropout_prob" valueReference="7" description="Probability that a measurement is lost" causality="parameter" variability="fixed" unit="1" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="rogue_start_s" valueReference="8" description="Rogue target: time it starts leaving" causality="parameter" variability="fixed" unit="s" min="0.0" max="10000000.0" start="15.0"/>
    <Float64 name="rogue_speed_m_s" valueReference="9" description="Rogue target: its speed from then on" causality="parameter" variability="fixed" unit="m/s" min="0.0" max="100.0" start="5.0"/>
    <Float64 name="rogue_heading_rad" valueReference="10" description="Rogue target: its heading from north toward east" causality="parameter" variability="fixed" unit="rad" min="-10.0" max="10.0" start="1.0"/>
    <Int32 name="count" valueReference="30" description="Synthetic: number of targets; CSV: most targets replayed" causality="parameter" variability="fixed" min="1" max="16" start="5"/>
    <Int32 name="seed" valueReference="31" description="Seed of the synthetic targets" causality="parameter" variability="fixed" min="0" max="2147483647" start="42"/>
    <Int32 name="measurement_seed" valueReference="32" description="Seed of the measurement noise and dropouts" causality="parameter" variability="fixed" min="0" max="2147483647" start="7"/>
    <Int32 name="rogue_index" valueReference="33" description="Synthetic: index of the rogue target (-1: none)" causality="parameter" variability="fixed" min="-1" max="15" start="-1"/>
    <Int32 name="csv_max_rows" valueReference="34" description="CSV: most lines read from csv_path (header and blank lines count); a longer file is refused" causality="parameter" variability="fixed" min="1" max="2147483647" start="1000000"/>
    <String name="source" valueReference="40" description="synthetic | group | csv" causality="parameter" variability="fixed">
      <Start value="synthetic"/>
    </String>
    <String name="kind" valueReference="41" description="Synthetic: walk | bike | car | mixed" causality="parameter" variability="fixed">
      <Start value="walk"/>
    </String>
    <String name="csv_path" valueReference="42" description="CSV file t_s,target_id,x_m,y_m,kind (relative: resources, then working directory)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <String name="target_ids" valueReference="43" description="CSV: comma-separated ids to replay (empty: the `count` longest present)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Int32 name="valid_count" valueReference="90" description="Number of slots with a valid target" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[0].id" valueReference="100" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[0].valid" valueReference="101" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[0].kind" valueReference="102" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[0].x_m" valueReference="103" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[0].y_m" valueReference="104" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[0].vx_m_s" valueReference="105" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[0].vy_m_s" valueReference="106" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[0].measured" valueReference="107" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[0].x_meas_m" valueReference="108" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[0].y_meas_m" valueReference="109" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[0].t_meas_s" valueReference="110" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[1].id" valueReference="111" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[1].valid" valueReference="112" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[1].kind" valueReference="113" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[1].x_m" valueReference="114" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[1].y_m" valueReference="115" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[1].vx_m_s" valueReference="116" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[1].vy_m_s" valueReference="117" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[1].measured" valueReference="118" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[1].x_meas_m" valueReference="119" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[1].y_meas_m" valueReference="120" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[1].t_meas_s" valueReference="121" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[2].id" valueReference="122" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[2].valid" valueReference="123" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[2].kind" valueReference="124" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[2].x_m" valueReference="125" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[2].y_m" valueReference="126" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[2].vx_m_s" valueReference="127" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[2].vy_m_s" valueReference="128" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[2].measured" valueReference="129" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[2].x_meas_m" valueReference="130" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[2].y_meas_m" valueReference="131" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[2].t_meas_s" valueReference="132" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[3].id" valueReference="133" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[3].valid" valueReference="134" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[3].kind" valueReference="135" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[3].x_m" valueReference="136" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[3].y_m" valueReference="137" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[3].vx_m_s" valueReference="138" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[3].vy_m_s" valueReference="139" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[3].measured" valueReference="140" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[3].x_meas_m" valueReference="141" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[3].y_meas_m" valueReference="142" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[3].t_meas_s" valueReference="143" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[4].id" valueReference="144" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[4].valid" valueReference="145" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[4].kind" valueReference="146" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[4].x_m" valueReference="147" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[4].y_m" valueReference="148" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[4].vx_m_s" valueReference="149" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[4].vy_m_s" valueReference="150" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[4].measured" valueReference="151" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[4].x_meas_m" valueReference="152" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[4].y_meas_m" valueReference="153" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[4].t_meas_s" valueReference="154" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[5].id" valueReference="155" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[5].valid" valueReference="156" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[5].kind" valueReference="157" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[5].x_m" valueReference="158" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[5].y_m" valueReference="159" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[5].vx_m_s" valueReference="160" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[5].vy_m_s" valueReference="161" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[5].measured" valueReference="162" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[5].x_meas_m" valueReference="163" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[5].y_meas_m" valueReference="164" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[5].t_meas_s" valueReference="165" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[6].id" valueReference="166" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[6].valid" valueReference="167" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[6].kind" valueReference="168" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[6].x_m" valueReference="169" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[6].y_m" valueReference="170" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[6].vx_m_s" valueReference="171" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[6].vy_m_s" valueReference="172" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[6].measured" valueReference="173" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[6].x_meas_m" valueReference="174" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[6].y_meas_m" valueReference="175" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[6].t_meas_s" valueReference="176" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[7].id" valueReference="177" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[7].valid" valueReference="178" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[7].kind" valueReference="179" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[7].x_m" valueReference="180" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[7].y_m" valueReference="181" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[7].vx_m_s" valueReference="182" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[7].vy_m_s" valueReference="183" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[7].measured" valueReference="184" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[7].x_meas_m" valueReference="185" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[7].y_meas_m" valueReference="186" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[7].t_meas_s" valueReference="187" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[8].id" valueReference="188" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[8].valid" valueReference="189" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[8].kind" valueReference="190" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[8].x_m" valueReference="191" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[8].y_m" valueReference="192" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[8].vx_m_s" valueReference="193" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[8].vy_m_s" valueReference="194" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[8].measured" valueReference="195" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[8].x_meas_m" valueReference="196" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[8].y_meas_m" valueReference="197" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[8].t_meas_s" valueReference="198" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[9].id" valueReference="199" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[9].valid" valueReference="200" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[9].kind" valueReference="201" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[9].x_m" valueReference="202" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[9].y_m" valueReference="203" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[9].vx_m_s" valueReference="204" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[9].vy_m_s" valueReference="205" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[9].measured" valueReference="206" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[9].x_meas_m" valueReference="207" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[9].y_meas_m" valueReference="208" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[9].t_meas_s" valueReference="209" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[10].id" valueReference="210" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[10].valid" valueReference="211" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[10].kind" valueReference="212" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[10].x_m" valueReference="213" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[10].y_m" valueReference="214" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[10].vx_m_s" valueReference="215" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[10].vy_m_s" valueReference="216" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[10].measured" valueReference="217" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[10].x_meas_m" valueReference="218" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[10].y_meas_m" valueReference="219" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[10].t_meas_s" valueReference="220" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[11].id" valueReference="221" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[11].valid" valueReference="222" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[11].kind" valueReference="223" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[11].x_m" valueReference="224" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[11].y_m" valueReference="225" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[11].vx_m_s" valueReference="226" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[11].vy_m_s" valueReference="227" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[11].measured" valueReference="228" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[11].x_meas_m" valueReference="229" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[11].y_meas_m" valueReference="230" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[11].t_meas_s" valueReference="231" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[12].id" valueReference="232" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[12].valid" valueReference="233" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[12].kind" valueReference="234" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[12].x_m" valueReference="235" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[12].y_m" valueReference="236" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[12].vx_m_s" valueReference="237" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[12].vy_m_s" valueReference="238" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[12].measured" valueReference="239" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[12].x_meas_m" valueReference="240" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[12].y_meas_m" valueReference="241" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[12].t_meas_s" valueReference="242" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[13].id" valueReference="243" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[13].valid" valueReference="244" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[13].kind" valueReference="245" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[13].x_m" valueReference="246" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[13].y_m" valueReference="247" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[13].vx_m_s" valueReference="248" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[13].vy_m_s" valueReference="249" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[13].measured" valueReference="250" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[13].x_meas_m" valueReference="251" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[13].y_meas_m" valueReference="252" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[13].t_meas_s" valueReference="253" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[14].id" valueReference="254" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[14].valid" valueReference="255" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[14].kind" valueReference="256" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[14].x_m" valueReference="257" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[14].y_m" valueReference="258" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[14].vx_m_s" valueReference="259" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[14].vy_m_s" valueReference="260" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[14].measured" valueReference="261" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[14].x_meas_m" valueReference="262" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[14].y_meas_m" valueReference="263" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[14].t_meas_s" valueReference="264" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
    <Int32 name="target[15].id" valueReference="265" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="target[15].valid" valueReference="266" description="The target exists now" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="target[15].kind" valueReference="267" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[15].x_m" valueReference="268" description="True position east" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[15].y_m" valueReference="269" description="True position north" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="target[15].vx_m_s" valueReference="270" description="True velocity east" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="target[15].vy_m_s" valueReference="271" description="True velocity north" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Boolean name="target[15].measured" valueReference="272" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="target[15].x_meas_m" valueReference="273" description="Newest measured position east" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[15].y_meas_m" valueReference="274" description="Newest measured position north" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target[15].t_meas_s" valueReference="275" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="90"/>
    <Output valueReference="100"/>
    <Output valueReference="101"/>
    <Output valueReference="102"/>
    <Output valueReference="103"/>
    <Output valueReference="104"/>
    <Output valueReference="105"/>
    <Output valueReference="106"/>
    <Output valueReference="107"/>
    <Output valueReference="108"/>
    <Output valueReference="109"/>
    <Output valueReference="110"/>
    <Output valueReference="111"/>
    <Output valueReference="112"/>
    <Output valueReference="113"/>
    <Output valueReference="114"/>
    <Output valueReference="115"/>
    <Output valueReference="116"/>
    <Output valueReference="117"/>
    <Output valueReference="118"/>
    <Output valueReference="119"/>
    <Output valueReference="120"/>
    <Output valueReference="121"/>
    <Output valueReference="122"/>
    <Output valueReference="123"/>
    <Output valueReference="124"/>
    <Output valueReference="125"/>
    <Output valueReference="126"/>
    <Output valueReference="127"/>
    <Output valueReference="128"/>
    <Output valueReference="129"/>
    <Output valueReference="130"/>
    <Output valueReference="131"/>
    <Output valueReference="132"/>
    <Output valueReference="133"/>
    <Output valueReference="134"/>
    <Output valueReference="135"/>
    <Output valueReference="136"/>
    <Output valueReference="137"/>
    <Output valueReference="138"/>
    <Output valueReference="139"/>
    <Output valueReference="140"/>
    <Output valueReference="141"/>
    <Output valueReference="142"/>
    <Output valueReference="143"/>
    <Output valueReference="144"/>
    <Output valueReference="145"/>
    <Output valueReference="146"/>
    <Output valueReference="147"/>
    <Output valueReference="148"/>
    <Output valueReference="149"/>
    <Output valueReference="150"/>
    <Output valueReference="151"/>
    <Output valueReference="152"/>
    <Output valueReference="153"/>
    <Output valueReference="154"/>
    <Output valueReference="155"/>
    <Output valueReference="156"/>
    <Output valueReference="157"/>
    <Output valueReference="158"/>
    <Output valueReference="159"/>
    <Output valueReference="160"/>
    <Output valueReference="161"/>
    <Output valueReference="162"/>
    <Output valueReference="163"/>
    <Output valueReference="164"/>
    <Output valueReference="165"/>
    <Output valueReference="166"/>
    <Output valueReference="167"/>
    <Output valueReference="168"/>
    <Output valueReference="169"/>
    <Output valueReference="170"/>
    <Output valueReference="171"/>
    <Output valueReference="172"/>
    <Output valueReference="173"/>
    <Output valueReference="174"/>
    <Output valueReference="175"/>
    <Output valueReference="176"/>
    <Output valueReference="177"/>
    <Output valueReference="178"/>
    <Output valueReference="179"/>
    <Output valueReference="180"/>
    <Output valueReference="181"/>
    <Output valueReference="182"/>
    <Output valueReference="183"/>
    <Output valueReference="184"/>
    <Output valueReference="185"/>
    <Output valueReference="186"/>
    <Output valueReference="187"/>
    <Output valueReference="188"/>
    <Output valueReference="189"/>
    <Output valueReference="190"/>
    <Output valueReference="191"/>
    <Output valueReference="192"/>
    <Output valueReference="193"/>
    <Output valueReference="194"/>
    <Output valueReference="195"/>
    <Output valueReference="196"/>
    <Output valueReference="197"/>
    <Output valueReference="198"/>
    <Output valueReference="199"/>
    <Output valueReference="200"/>
    <Output valueReference="201"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="204"/>
    <Output valueReference="205"/>
    <Output valueReference="206"/>
    <Output valueReference="207"/>
    <Output valueReference="208"/>
    <Output valueReference="209"/>
    <Output valueReference="210"/>
    <Output valueReference="211"/>
    <Output valueReference="212"/>
    <Output valueReference="213"/>
    <Output valueReference="214"/>
    <Output valueReference="215"/>
    <Output valueReference="216"/>
    <Output valueReference="217"/>
    <Output valueReference="218"/>
    <Output valueReference="219"/>
    <Output valueReference="220"/>
    <Output valueReference="221"/>
    <Output valueReference="222"/>
    <Output valueReference="223"/>
    <Output valueReference="224"/>
    <Output valueReference="225"/>
    <Output valueReference="226"/>
    <Output valueReference="227"/>
    <Output valueReference="228"/>
    <Output valueReference="229"/>
    <Output valueReference="230"/>
    <Output valueReference="231"/>
    <Output valueReference="232"/>
    <Output valueReference="233"/>
    <Output valueReference="234"/>
    <Output valueReference="235"/>
    <Output valueReference="236"/>
    <Output valueReference="237"/>
    <Output valueReference="238"/>
    <Output valueReference="239"/>
    <Output valueReference="240"/>
    <Output valueReference="241"/>
    <Output valueReference="242"/>
    <Output valueReference="243"/>
    <Output valueReference="244"/>
    <Output valueReference="245"/>
    <Output valueReference="246"/>
    <Output valueReference="247"/>
    <Output valueReference="248"/>
    <Output valueReference="249"/>
    <Output valueReference="250"/>
    <Output valueReference="251"/>
    <Output valueReference="252"/>
    <Output valueReference="253"/>
    <Output valueReference="254"/>
    <Output valueReference="255"/>
    <Output valueReference="256"/>
    <Output valueReference="257"/>
    <Output valueReference="258"/>
    <Output valueReference="259"/>
    <Output valueReference="260"/>
    <Output valueReference="261"/>
    <Output valueReference="262"/>
    <Output valueReference="263"/>
    <Output valueReference="264"/>
    <Output valueReference="265"/>
    <Output valueReference="266"/>
    <Output valueReference="267"/>
    <Output valueReference="268"/>
    <Output valueReference="269"/>
    <Output valueReference="270"/>
    <Output valueReference="271"/>
    <Output valueReference="272"/>
    <Output valueReference="273"/>
    <Output valueReference="274"/>
    <Output valueReference="275"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="208"/>
    <InitialUnknown valueReference="209"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="216"/>
    <InitialUnknown valueReference="217"/>
    <InitialUnknown valueReference="218"/>
    <InitialUnknown valueReference="219"/>
    <InitialUnknown valueReference="220"/>
    <InitialUnknown valueReference="221"/>
    <InitialUnknown valueReference="222"/>
    <InitialUnknown valueReference="223"/>
    <InitialUnknown valueReference="224"/>
    <InitialUnknown valueReference="225"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="258"/>
    <InitialUnknown valueReference="259"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="268"/>
    <InitialUnknown valueReference="269"/>
    <InitialUnknown valueReference="270"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="274"/>
    <InitialUnknown valueReference="275"/>
  </ModelStructure>
</fmiModelDescription>
