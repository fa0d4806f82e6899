<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="demo" instantiationToken="{5f6c1b2e-8d3a-4c7e-9a41-0e2d7b9c3a10}" description="First-order lag, a test FMU of the uavtrack export layer" generationTool="uavtrack-fmu-export" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="demo" canGetAndSetFMUState="true" canSerializeFMUState="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="demo" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="tau" valueReference="1" description="Time constant" causality="parameter" variability="fixed" unit="s" min="0.001" max="100.0" start="0.5"/>
    <Float64 name="gain" valueReference="2" description="Static gain" causality="parameter" variability="tunable" unit="1" min="-10.0" max="10.0" start="1.0"/>
    <Float64 name="u" valueReference="3" description="Input" causality="input" variability="continuous" unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="y" valueReference="4" description="Output, the lag&apos;s state" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="der(y)" valueReference="5" description="Derivative of y" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="4"/>
    <Int32 name="n_substeps" valueReference="6" description="RK4 sub-steps per communication step (Co-Simulation)" causality="parameter" variability="fixed" min="1" max="1000" start="4"/>
    <Float64 name="y_min" valueReference="7" description="Lower clamp of y (Co-Simulation); must be below y_max" causality="parameter" variability="fixed" unit="m" start="-100.0"/>
    <Float64 name="y_max" valueReference="8" description="Upper clamp of y (Co-Simulation); must be above y_min" causality="parameter" variability="fixed" unit="m" start="100.0"/>
    <String name="label" valueReference="9" description="A label, to test String parameters (non-empty)" causality="parameter" variability="fixed">
      <Start value="demo"/>
    </String>
    <Int32 name="steps" valueReference="11" description="Number of communication steps taken" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="saturated" valueReference="12" description="Whether the last step clamped y" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="label_length" valueReference="13" description="Length of label in bytes" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4"/>
    <Output valueReference="11"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <ContinuousStateDerivative valueReference="5"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
