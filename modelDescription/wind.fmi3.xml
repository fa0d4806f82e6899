<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="wind" instantiationToken="{4d1c8a52-7e0b-4f6a-b3f1-9a2e6c0d5b17}" description="Wind at the vehicle: mean wind plus seeded Dryden turbulence (MIL-F-8785C low altitude; intensities from W20, scale lengths from altitude)" generationTool="uavtrack 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="wind" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
  <UnitDefinitions>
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
    <Float64 name="mean_speed_m_s" valueReference="1" description="Mean wind speed (horizontal)" causality="parameter" variability="fixed" unit="m/s" min="0.0" max="50.0" start="0.0"/>
    <Float64 name="direction_rad" valueReference="2" description="Direction the mean wind blows from, clockwise from north (3*pi/2 = west wind, blowing east)" causality="parameter" variability="fixed" unit="rad" min="-7.0" max="7.0" start="4.71238898038469"/>
    <String name="turbulence" valueReference="3" description="Dryden turbulence severity: none | light | moderate | severe (W20 = 0, 15, 30, 45 kt)" causality="parameter" variability="fixed">
      <Start value="light"/>
    </String>
    <Int32 name="seed" valueReference="4" description="Seed of the turbulence" causality="parameter" variability="fixed" min="0" max="2147483647" start="1"/>
    <Float64 name="airspeed_floor_m_s" valueReference="5" description="Floor of the airspeed that sets the gust filters&apos; time constants (hover)" causality="parameter" variability="fixed" unit="m/s" min="0.1" max="100.0" start="1.0"/>
    <Float64 name="z_m" valueReference="10" description="Vehicle altitude (sets intensities and scale lengths; clamped to 10-1000 ft)" causality="input" variability="continuous" unit="m" min="-10000.0" max="10000.0" start="20.0"/>
    <Float64 name="vx_m_s" valueReference="11" description="Vehicle velocity east" causality="input" variability="continuous" unit="m/s" min="-200.0" max="200.0" start="0.0"/>
    <Float64 name="vy_m_s" valueReference="12" description="Vehicle velocity north" causality="input" variability="continuous" unit="m/s" min="-200.0" max="200.0" start="0.0"/>
    <Float64 name="vz_m_s" valueReference="13" description="Vehicle velocity up" causality="input" variability="continuous" unit="m/s" min="-200.0" max="200.0" start="0.0"/>
    <Float64 name="wind_x_m_s" valueReference="20" description="Wind velocity east (mean + gust)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wind_y_m_s" valueReference="21" description="Wind velocity north (mean + gust)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wind_z_m_s" valueReference="22" description="Wind velocity up (gust)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="gust_u_m_s" valueReference="23" description="Longitudinal gust (along the mean wind)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="gust_v_m_s" valueReference="24" description="Lateral gust (90 deg left of the mean wind)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="gust_w_m_s" valueReference="25" description="Vertical gust (up)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="airspeed_m_s" valueReference="26" description="Airspeed that sets the filters: |mean wind - vehicle velocity|, floored" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
  </ModelStructure>
</fmiModelDescription>
