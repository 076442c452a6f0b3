<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{411f4e6f-c9f2-5e2b-6064-f6ddeedfdcbd}" description="Harmonic oscillator with an input and a feedthrough output (test model of fmi2-export)" version="0.1.0" generationTool="fmi3-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="testmodel" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="testmodel" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Model events and mode changes (initialization, termination, reset)"/>
    <Category name="logStatusWarning" description="Calls that returned fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi3Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi3Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" description="position" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="der(x)" valueReference="2" description="velocity" causality="local" variability="continuous" initial="calculated" derivative="1"/>
    <Float64 name="v" valueReference="3" description="velocity" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="der(v)" valueReference="4" description="acceleration" causality="local" variability="continuous" initial="calculated" derivative="3"/>
    <Float64 name="u" valueReference="5" description="force" causality="input" variability="continuous" intermediateUpdate="true" start="0.0"/>
    <Float64 name="y" valueReference="6" description="x + k u (direct feedthrough of u)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="omega" valueReference="7" description="angular frequency" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="k" valueReference="8" description="feedthrough gain" causality="parameter" variability="tunable" initial="exact" start="0.5"/>
    <Float64 name="x0" valueReference="9" description="initial position" causality="parameter" variability="fixed" initial="exact" start="1.0"/>
    <Boolean name="panic" valueReference="10" description="panic in the derivatives (tests the C boundary)" causality="parameter" variability="tunable" initial="exact" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1 3" dependenciesKind="dependent dependent"/>
    <Output valueReference="3" dependencies="1 3" dependenciesKind="dependent dependent"/>
    <Output valueReference="6" dependencies="1 3 5" dependenciesKind="dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="2"/>
    <ContinuousStateDerivative valueReference="4"/>
    <InitialUnknown valueReference="1" dependencies="9 10" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="2" dependencies="10" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="3" dependencies="10" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="4" dependencies="5 7 9 10" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="6" dependencies="5 8 9 10" dependenciesKind="dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
