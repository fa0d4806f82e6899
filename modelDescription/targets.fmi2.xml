<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="targets" guid="{9d2e4f70-1b3a-4c58-a6e1-5f7c0d8b3e03}" description="Ground targets (synthetic walkers/bikers/cars or CSV replay) and their measurements" generationTool="uavtrack 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="targets" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- index="1" -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="2" -->
    <ScalarVariable name="spread_m" valueReference="1" description="Synthetic: diameter of the disc of initial positions (group: of the slots)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="100000.0" start="40.0"/>
    </ScalarVariable>
    <!-- index="3" -->
    <ScalarVariable name="center_x_m" valueReference="2" description="Synthetic: center of that disc, east" causality="parameter" variability="fixed">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="4" -->
    <ScalarVariable name="center_y_m" valueReference="3" description="Synthetic: center of that disc, north" causality="parameter" variability="fixed">
      <Real unit="m" min="-10000000.0" max="10000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="roam_radius_m" valueReference="4" description="Synthetic: targets turn back beyond this distance from the center (0 = free)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="rate_hz" valueReference="5" description="Measurement rate" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.01" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="noise_sigma_m" valueReference="6" description="Standard deviation of the Gaussian measurement noise per axis" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="dropout_prob" valueReference="7" description="Probability that a measurement is lost" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="9" -->
    <ScalarVariable name="rogue_start_s" valueReference="8" description="Rogue target: time it starts leaving" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10000000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index="10" -->
    <ScalarVariable name="rogue_speed_m_s" valueReference="9" description="Rogue target: its speed from then on" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index="11" -->
    <ScalarVariable name="rogue_heading_rad" valueReference="10" description="Rogue target: its heading from north toward east" causality="parameter" variability="fixed">
      <Real unit="rad" min="-10.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="12" -->
    <ScalarVariable name="count" valueReference="30" description="Synthetic: number of targets; CSV: most targets replayed" causality="parameter" variability="fixed">
      <Integer min="1" max="16" start="5"/>
    </ScalarVariable>
    <!-- index="13" -->
    <ScalarVariable name="seed" valueReference="31" description="Seed of the synthetic targets" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="42"/>
    </ScalarVariable>
    <!-- index="14" -->
    <ScalarVariable name="measurement_seed" valueReference="32" description="Seed of the measurement noise and dropouts" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="7"/>
    </ScalarVariable>
    <!-- index="15" -->
    <ScalarVariable name="rogue_index" valueReference="33" description="Synthetic: index of the rogue target (-1: none)" causality="parameter" variability="fixed">
      <Integer min="-1" max="15" start="-1"/>
    </ScalarVariable>
    <!-- index="16" -->
    <ScalarVariable name="csv_max_rows" valueReference="34" description="CSV: most lines read from csv_path (header and blank lines count); a longer file is refused" causality="parameter" variability="fixed">
      <Integer min="1" max="2147483647" start="1000000"/>
    </ScalarVariable>
    <!-- index="17" -->
    <ScalarVariable name="source" valueReference="40" description="synthetic | group | csv" causality="parameter" variability="fixed">
      <String start="synthetic"/>
    </ScalarVariable>
    <!-- index="18" -->
    <ScalarVariable name="kind" valueReference="41" description="Synthetic: walk | bike | car | mixed" causality="parameter" variability="fixed">
      <String start="walk"/>
    </ScalarVariable>
    <!-- index="19" -->
    <ScalarVariable name="csv_path" valueReference="42" description="CSV file t_s,target_id,x_m,y_m,kind (relative: resources, then working directory)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index="20" -->
    <ScalarVariable name="target_ids" valueReference="43" description="CSV: comma-separated ids to replay (empty: the `count` longest present)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index="21" -->
    <ScalarVariable name="valid_count" valueReference="90" description="Number of slots with a valid target" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="22" -->
    <ScalarVariable name="target[0].id" valueReference="100" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="23" -->
    <ScalarVariable name="target[0].valid" valueReference="101" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="24" -->
    <ScalarVariable name="target[0].kind" valueReference="102" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="25" -->
    <ScalarVariable name="target[0].x_m" valueReference="103" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="26" -->
    <ScalarVariable name="target[0].y_m" valueReference="104" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="27" -->
    <ScalarVariable name="target[0].vx_m_s" valueReference="105" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="28" -->
    <ScalarVariable name="target[0].vy_m_s" valueReference="106" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="29" -->
    <ScalarVariable name="target[0].measured" valueReference="107" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="30" -->
    <ScalarVariable name="target[0].x_meas_m" valueReference="108" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="31" -->
    <ScalarVariable name="target[0].y_meas_m" valueReference="109" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="32" -->
    <ScalarVariable name="target[0].t_meas_s" valueReference="110" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="33" -->
    <ScalarVariable name="target[1].id" valueReference="111" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="34" -->
    <ScalarVariable name="target[1].valid" valueReference="112" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="35" -->
    <ScalarVariable name="target[1].kind" valueReference="113" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="36" -->
    <ScalarVariable name="target[1].x_m" valueReference="114" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="37" -->
    <ScalarVariable name="target[1].y_m" valueReference="115" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="38" -->
    <ScalarVariable name="target[1].vx_m_s" valueReference="116" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="39" -->
    <ScalarVariable name="target[1].vy_m_s" valueReference="117" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="40" -->
    <ScalarVariable name="target[1].measured" valueReference="118" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="41" -->
    <ScalarVariable name="target[1].x_meas_m" valueReference="119" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="42" -->
    <ScalarVariable name="target[1].y_meas_m" valueReference="120" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="43" -->
    <ScalarVariable name="target[1].t_meas_s" valueReference="121" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="44" -->
    <ScalarVariable name="target[2].id" valueReference="122" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="45" -->
    <ScalarVariable name="target[2].valid" valueReference="123" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="46" -->
    <ScalarVariable name="target[2].kind" valueReference="124" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="47" -->
    <ScalarVariable name="target[2].x_m" valueReference="125" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="48" -->
    <ScalarVariable name="target[2].y_m" valueReference="126" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="49" -->
    <ScalarVariable name="target[2].vx_m_s" valueReference="127" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="50" -->
    <ScalarVariable name="target[2].vy_m_s" valueReference="128" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="51" -->
    <ScalarVariable name="target[2].measured" valueReference="129" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="52" -->
    <ScalarVariable name="target[2].x_meas_m" valueReference="130" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="53" -->
    <ScalarVariable name="target[2].y_meas_m" valueReference="131" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="54" -->
    <ScalarVariable name="target[2].t_meas_s" valueReference="132" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="55" -->
    <ScalarVariable name="target[3].id" valueReference="133" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="56" -->
    <ScalarVariable name="target[3].valid" valueReference="134" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="57" -->
    <ScalarVariable name="target[3].kind" valueReference="135" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="58" -->
    <ScalarVariable name="target[3].x_m" valueReference="136" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="59" -->
    <ScalarVariable name="target[3].y_m" valueReference="137" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="60" -->
    <ScalarVariable name="target[3].vx_m_s" valueReference="138" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="61" -->
    <ScalarVariable name="target[3].vy_m_s" valueReference="139" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="62" -->
    <ScalarVariable name="target[3].measured" valueReference="140" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="63" -->
    <ScalarVariable name="target[3].x_meas_m" valueReference="141" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="64" -->
    <ScalarVariable name="target[3].y_meas_m" valueReference="142" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="65" -->
    <ScalarVariable name="target[3].t_meas_s" valueReference="143" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="66" -->
    <ScalarVariable name="target[4].id" valueReference="144" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="67" -->
    <ScalarVariable name="target[4].valid" valueReference="145" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="68" -->
    <ScalarVariable name="target[4].kind" valueReference="146" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="69" -->
    <ScalarVariable name="target[4].x_m" valueReference="147" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="70" -->
    <ScalarVariable name="target[4].y_m" valueReference="148" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="71" -->
    <ScalarVariable name="target[4].vx_m_s" valueReference="149" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="72" -->
    <ScalarVariable name="target[4].vy_m_s" valueReference="150" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="73" -->
    <ScalarVariable name="target[4].measured" valueReference="151" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="74" -->
    <ScalarVariable name="target[4].x_meas_m" valueReference="152" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="75" -->
    <ScalarVariable name="target[4].y_meas_m" valueReference="153" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="76" -->
    <ScalarVariable name="target[4].t_meas_s" valueReference="154" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="77" -->
    <ScalarVariable name="target[5].id" valueReference="155" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="78" -->
    <ScalarVariable name="target[5].valid" valueReference="156" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="79" -->
    <ScalarVariable name="target[5].kind" valueReference="157" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="80" -->
    <ScalarVariable name="target[5].x_m" valueReference="158" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="81" -->
    <ScalarVariable name="target[5].y_m" valueReference="159" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="82" -->
    <ScalarVariable name="target[5].vx_m_s" valueReference="160" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="83" -->
    <ScalarVariable name="target[5].vy_m_s" valueReference="161" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="84" -->
    <ScalarVariable name="target[5].measured" valueReference="162" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="85" -->
    <ScalarVariable name="target[5].x_meas_m" valueReference="163" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="86" -->
    <ScalarVariable name="target[5].y_meas_m" valueReference="164" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="87" -->
    <ScalarVariable name="target[5].t_meas_s" valueReference="165" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="88" -->
    <ScalarVariable name="target[6].id" valueReference="166" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="89" -->
    <ScalarVariable name="target[6].valid" valueReference="167" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="90" -->
    <ScalarVariable name="target[6].kind" valueReference="168" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="91" -->
    <ScalarVariable name="target[6].x_m" valueReference="169" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="92" -->
    <ScalarVariable name="target[6].y_m" valueReference="170" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="93" -->
    <ScalarVariable name="target[6].vx_m_s" valueReference="171" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="94" -->
    <ScalarVariable name="target[6].vy_m_s" valueReference="172" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="95" -->
    <ScalarVariable name="target[6].measured" valueReference="173" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="96" -->
    <ScalarVariable name="target[6].x_meas_m" valueReference="174" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="97" -->
    <ScalarVariable name="target[6].y_meas_m" valueReference="175" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="98" -->
    <ScalarVariable name="target[6].t_meas_s" valueReference="176" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="99" -->
    <ScalarVariable name="target[7].id" valueReference="177" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="100" -->
    <ScalarVariable name="target[7].valid" valueReference="178" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="101" -->
    <ScalarVariable name="target[7].kind" valueReference="179" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="102" -->
    <ScalarVariable name="target[7].x_m" valueReference="180" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="103" -->
    <ScalarVariable name="target[7].y_m" valueReference="181" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="104" -->
    <ScalarVariable name="target[7].vx_m_s" valueReference="182" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="105" -->
    <ScalarVariable name="target[7].vy_m_s" valueReference="183" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="106" -->
    <ScalarVariable name="target[7].measured" valueReference="184" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="107" -->
    <ScalarVariable name="target[7].x_meas_m" valueReference="185" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="108" -->
    <ScalarVariable name="target[7].y_meas_m" valueReference="186" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="109" -->
    <ScalarVariable name="target[7].t_meas_s" valueReference="187" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="110" -->
    <ScalarVariable name="target[8].id" valueReference="188" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="111" -->
    <ScalarVariable name="target[8].valid" valueReference="189" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="112" -->
    <ScalarVariable name="target[8].kind" valueReference="190" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="113" -->
    <ScalarVariable name="target[8].x_m" valueReference="191" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="114" -->
    <ScalarVariable name="target[8].y_m" valueReference="192" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="115" -->
    <ScalarVariable name="target[8].vx_m_s" valueReference="193" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="116" -->
    <ScalarVariable name="target[8].vy_m_s" valueReference="194" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="117" -->
    <ScalarVariable name="target[8].measured" valueReference="195" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="118" -->
    <ScalarVariable name="target[8].x_meas_m" valueReference="196" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="119" -->
    <ScalarVariable name="target[8].y_meas_m" valueReference="197" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="120" -->
    <ScalarVariable name="target[8].t_meas_s" valueReference="198" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="121" -->
    <ScalarVariable name="target[9].id" valueReference="199" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="122" -->
    <ScalarVariable name="target[9].valid" valueReference="200" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="123" -->
    <ScalarVariable name="target[9].kind" valueReference="201" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="124" -->
    <ScalarVariable name="target[9].x_m" valueReference="202" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="125" -->
    <ScalarVariable name="target[9].y_m" valueReference="203" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="126" -->
    <ScalarVariable name="target[9].vx_m_s" valueReference="204" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="127" -->
    <ScalarVariable name="target[9].vy_m_s" valueReference="205" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="128" -->
    <ScalarVariable name="target[9].measured" valueReference="206" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="129" -->
    <ScalarVariable name="target[9].x_meas_m" valueReference="207" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="130" -->
    <ScalarVariable name="target[9].y_meas_m" valueReference="208" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="131" -->
    <ScalarVariable name="target[9].t_meas_s" valueReference="209" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="132" -->
    <ScalarVariable name="target[10].id" valueReference="210" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="133" -->
    <ScalarVariable name="target[10].valid" valueReference="211" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="134" -->
    <ScalarVariable name="target[10].kind" valueReference="212" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="135" -->
    <ScalarVariable name="target[10].x_m" valueReference="213" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="136" -->
    <ScalarVariable name="target[10].y_m" valueReference="214" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="137" -->
    <ScalarVariable name="target[10].vx_m_s" valueReference="215" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="138" -->
    <ScalarVariable name="target[10].vy_m_s" valueReference="216" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="139" -->
    <ScalarVariable name="target[10].measured" valueReference="217" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="140" -->
    <ScalarVariable name="target[10].x_meas_m" valueReference="218" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="141" -->
    <ScalarVariable name="target[10].y_meas_m" valueReference="219" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="142" -->
    <ScalarVariable name="target[10].t_meas_s" valueReference="220" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="143" -->
    <ScalarVariable name="target[11].id" valueReference="221" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="144" -->
    <ScalarVariable name="target[11].valid" valueReference="222" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="145" -->
    <ScalarVariable name="target[11].kind" valueReference="223" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="146" -->
    <ScalarVariable name="target[11].x_m" valueReference="224" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="147" -->
    <ScalarVariable name="target[11].y_m" valueReference="225" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="148" -->
    <ScalarVariable name="target[11].vx_m_s" valueReference="226" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="149" -->
    <ScalarVariable name="target[11].vy_m_s" valueReference="227" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="150" -->
    <ScalarVariable name="target[11].measured" valueReference="228" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="151" -->
    <ScalarVariable name="target[11].x_meas_m" valueReference="229" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="152" -->
    <ScalarVariable name="target[11].y_meas_m" valueReference="230" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="153" -->
    <ScalarVariable name="target[11].t_meas_s" valueReference="231" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="154" -->
    <ScalarVariable name="target[12].id" valueReference="232" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="155" -->
    <ScalarVariable name="target[12].valid" valueReference="233" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="156" -->
    <ScalarVariable name="target[12].kind" valueReference="234" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="157" -->
    <ScalarVariable name="target[12].x_m" valueReference="235" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="158" -->
    <ScalarVariable name="target[12].y_m" valueReference="236" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="159" -->
    <ScalarVariable name="target[12].vx_m_s" valueReference="237" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="160" -->
    <ScalarVariable name="target[12].vy_m_s" valueReference="238" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="161" -->
    <ScalarVariable name="target[12].measured" valueReference="239" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="162" -->
    <ScalarVariable name="target[12].x_meas_m" valueReference="240" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="163" -->
    <ScalarVariable name="target[12].y_meas_m" valueReference="241" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="164" -->
    <ScalarVariable name="target[12].t_meas_s" valueReference="242" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="165" -->
    <ScalarVariable name="target[13].id" valueReference="243" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="166" -->
    <ScalarVariable name="target[13].valid" valueReference="244" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="167" -->
    <ScalarVariable name="target[13].kind" valueReference="245" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="168" -->
    <ScalarVariable name="target[13].x_m" valueReference="246" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="169" -->
    <ScalarVariable name="target[13].y_m" valueReference="247" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="170" -->
    <ScalarVariable name="target[13].vx_m_s" valueReference="248" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="171" -->
    <ScalarVariable name="target[13].vy_m_s" valueReference="249" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="172" -->
    <ScalarVariable name="target[13].measured" valueReference="250" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="173" -->
    <ScalarVariable name="target[13].x_meas_m" valueReference="251" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="174" -->
    <ScalarVariable name="target[13].y_meas_m" valueReference="252" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="175" -->
    <ScalarVariable name="target[13].t_meas_s" valueReference="253" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="176" -->
    <ScalarVariable name="target[14].id" valueReference="254" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="177" -->
    <ScalarVariable name="target[14].valid" valueReference="255" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="178" -->
    <ScalarVariable name="target[14].kind" valueReference="256" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="179" -->
    <ScalarVariable name="target[14].x_m" valueReference="257" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="180" -->
    <ScalarVariable name="target[14].y_m" valueReference="258" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="181" -->
    <ScalarVariable name="target[14].vx_m_s" valueReference="259" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="182" -->
    <ScalarVariable name="target[14].vy_m_s" valueReference="260" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="183" -->
    <ScalarVariable name="target[14].measured" valueReference="261" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="184" -->
    <ScalarVariable name="target[14].x_meas_m" valueReference="262" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="185" -->
    <ScalarVariable name="target[14].y_meas_m" valueReference="263" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="186" -->
    <ScalarVariable name="target[14].t_meas_s" valueReference="264" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="187" -->
    <ScalarVariable name="target[15].id" valueReference="265" description="Target id in this slot (-1: empty)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="188" -->
    <ScalarVariable name="target[15].valid" valueReference="266" description="The target exists now" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="189" -->
    <ScalarVariable name="target[15].kind" valueReference="267" description="0 walk, 1 bike, 2 car, 3 other" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="190" -->
    <ScalarVariable name="target[15].x_m" valueReference="268" description="True position east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="191" -->
    <ScalarVariable name="target[15].y_m" valueReference="269" description="True position north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="192" -->
    <ScalarVariable name="target[15].vx_m_s" valueReference="270" description="True velocity east" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="193" -->
    <ScalarVariable name="target[15].vy_m_s" valueReference="271" description="True velocity north" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index="194" -->
    <ScalarVariable name="target[15].measured" valueReference="272" description="A measurement of this target is available" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="195" -->
    <ScalarVariable name="target[15].x_meas_m" valueReference="273" description="Newest measured position east" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="196" -->
    <ScalarVariable name="target[15].y_meas_m" valueReference="274" description="Newest measured position north" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index="197" -->
    <ScalarVariable name="target[15].t_meas_s" valueReference="275" description="Time of the newest measurement" causality="output" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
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
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
