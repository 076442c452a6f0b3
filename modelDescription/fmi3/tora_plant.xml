<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="tora_plant" instantiationToken="{98f6db13-44b4-a514-f92d-8fa14a3a37e0}" description="TORA / RTAC benchmark plant with a sinusoidal disturbance exosystem (Quan &amp; Cai)" version="0.1.0" generationTool="fmi3-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="tora_plant" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="tora_plant" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <Float64 name="x1" valueReference="1" description="cart position (normalised)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x2" valueReference="2" description="cart velocity" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x3" valueReference="3" description="rotor angle" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x4" valueReference="4" description="rotor angular velocity" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="der(x1)" valueReference="5" description="derivative of x1" causality="local" variability="continuous" initial="calculated" derivative="1"/>
    <Float64 name="der(x2)" valueReference="6" description="derivative of x2" causality="local" variability="continuous" initial="calculated" derivative="2"/>
    <Float64 name="der(x3)" valueReference="7" description="derivative of x3" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="3"/>
    <Float64 name="der(x4)" valueReference="8" description="derivative of x4" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="4"/>
    <Float64 name="y" valueReference="9" description="measured output y = x3" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="F_d" valueReference="10" description="disturbance force actually applied: exosystem + F_ext" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="u" valueReference="11" description="control torque on the rotor" causality="input" variability="continuous" intermediateUpdate="true" start="0.0"/>
    <Float64 name="F_ext" valueReference="12" description="external force added to the exosystem&apos;s F_d" causality="input" variability="continuous" intermediateUpdate="true" start="0.0"/>
    <Float64 name="eps" valueReference="13" description="coupling 0 &lt; eps &lt; 1 between cart and rotor" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.9999999999999999" start="0.2"/>
    <Float64 name="x0" valueReference="14" description="initial x1; initial x2; initial x3 [rad]; initial x4 [rad/s]" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="bias" valueReference="15" description="constant part of the disturbance force" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="omega" valueReference="16" description="frequency 1 of F_d; frequency 2 of F_d; frequency 3 of F_d; frequency 4 of F_d; frequency 5 of F_d; frequency 6 of F_d; frequency 7 of F_d; frequency 8 of F_d" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="2.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="amp" valueReference="17" description="amplitude 1 of F_d; amplitude 2 of F_d; amplitude 3 of F_d; amplitude 4 of F_d; amplitude 5 of F_d; amplitude 6 of F_d; amplitude 7 of F_d; amplitude 8 of F_d" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.02 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="phase" valueReference="18" description="phase 1 of F_d; phase 2 of F_d; phase 3 of F_d; phase 4 of F_d; phase 5 of F_d; phase 6 of F_d; phase 7 of F_d; phase 8 of F_d" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="w" valueReference="19" description="exosystem bias state; exosystem state 1 of frequency 1; exosystem state 2 of frequency 1; exosystem state 1 of frequency 2; exosystem state 2 of frequency 2; exosystem state 1 of frequency 3; exosystem state 2 of frequency 3; exosystem state 1 of frequency 4; exosystem state 2 of frequency 4; exosystem state 1 of frequency 5; exosystem state 2 of frequency 5; exosystem state 1 of frequency 6; exosystem state 2 of frequency 6; exosystem state 1 of frequency 7; exosystem state 2 of frequency 7; exosystem state 1 of frequency 8; exosystem state 2 of frequency 8" causality="local" variability="continuous" initial="calculated">
      <Dimension start="17"/>
    </Float64>
    <Float64 name="der(w)" valueReference="20" description="derivative of w[1]; derivative of w[2]; derivative of w[3]; derivative of w[4]; derivative of w[5]; derivative of w[6]; derivative of w[7]; derivative of w[8]; derivative of w[9]; derivative of w[10]; derivative of w[11]; derivative of w[12]; derivative of w[13]; derivative of w[14]; derivative of w[15]; derivative of w[16]; derivative of w[17]" causality="local" variability="continuous" initial="calculated" derivative="19">
      <Dimension start="17"/>
    </Float64>
    <Int32 name="n_freq" valueReference="21" description="number of active disturbance frequencies" causality="parameter" variability="fixed" initial="exact" min="0" max="8" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1 2 3 4 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="2" dependencies="1 2 3 4 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="3" dependencies="1 2 3 4 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="4" dependencies="1 2 3 4 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="1 2 3 4 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="1 2 3 4 12 19" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="5"/>
    <ContinuousStateDerivative valueReference="6"/>
    <ContinuousStateDerivative valueReference="7"/>
    <ContinuousStateDerivative valueReference="8"/>
    <ContinuousStateDerivative valueReference="20"/>
    <InitialUnknown valueReference="1" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="2" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="3" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="4" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="5" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="6" dependencies="12 13 14 15 17 18 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="8" dependencies="11 12 13 14 15 17 18 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="14" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="10" dependencies="12 15 17 18 21" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="19" dependencies="15 17 18 21" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="16 17 18 21" dependenciesKind="dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
