<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{73d026f6-1771-6eee-e385-e0722b8ee499}" description="Harmonic oscillator with an input and a feedthrough output (test model of fmi2-export)" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="testmodel" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="testmodel" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events and mode changes (initialization, termination, reset)"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="position" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1" description="velocity" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="2" description="velocity" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="3" description="acceleration" causality="local" variability="continuous" initial="calculated">
      <Real derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="4" description="force" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="5" description="x + k u (direct feedthrough of u)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="6" description="angular frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="7" description="feedthrough gain" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="8" description="initial position" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="panic" valueReference="0" description="panic in the derivatives (tests the C boundary)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="3" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="1 3 5" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2"/>
      <Unknown index="4"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="9 10" dependenciesKind="dependent dependent"/>
      <Unknown index="2" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="5 7 9 10" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="5 8 9 10" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
