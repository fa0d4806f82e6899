<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="demo" guid="{5f6c1b2e-8d3a-4c7e-9a41-0e2d7b9c3a10}" description="First-order lag, a test FMU of the uavtrack export layer" generationTool="uavtrack-fmu-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="demo" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="demo" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- index="1" -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index="2" -->
    <ScalarVariable name="tau" valueReference="1" description="Time constant" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index="3" -->
    <ScalarVariable name="gain" valueReference="2" description="Static gain" causality="parameter" variability="tunable">
      <Real unit="1" min="-10.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index="4" -->
    <ScalarVariable name="u" valueReference="3" description="Input" causality="input" variability="continuous">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index="5" -->
    <ScalarVariable name="y" valueReference="4" description="Output, the lag&apos;s state" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index="6" -->
    <ScalarVariable name="der(y)" valueReference="5" description="Derivative of y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="5"/>
    </ScalarVariable>
    <!-- index="7" -->
    <ScalarVariable name="n_substeps" valueReference="6" description="RK4 sub-steps per communication step (Co-Simulation)" causality="parameter" variability="fixed">
      <Integer min="1" max="1000" start="4"/>
    </ScalarVariable>
    <!-- index="8" -->
    <ScalarVariable name="y_min" valueReference="7" description="Lower clamp of y (Co-Simulation); must be below y_max" causality="parameter" variability="fixed">
      <Real unit="m" start="-100.0"/>
    </ScalarVariable>
    <!-- index="9" -->
    <ScalarVariable name="y_max" valueReference="8" description="Upper clamp of y (Co-Simulation); must be above y_min" causality="parameter" variability="fixed">
      <Real unit="m" start="100.0"/>
    </ScalarVariable>
    <!-- index="10" -->
    <ScalarVariable name="label" valueReference="9" description="A label, to test String parameters (non-empty)" causality="parameter" variability="fixed">
      <String start="demo"/>
    </ScalarVariable>
    <!-- index="11" -->
    <ScalarVariable name="steps" valueReference="11" description="Number of communication steps taken" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index="12" -->
    <ScalarVariable name="saturated" valueReference="12" description="Whether the last step clamped y" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index="13" -->
    <ScalarVariable name="label_length" valueReference="13" description="Length of label in bytes" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </Outputs>
    <Derivatives>
      <Unknown index="6"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
