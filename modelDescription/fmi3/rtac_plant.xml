<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="rtac_plant" instantiationToken="{0d3f1b6d-a773-fb64-753b-354c18963eb2}" description="The physical RTAC / TORA benchmark (Bupp, Bernstein, Coppola 1998) in SI units, with a sinusoidal disturbance force" version="0.1.0" generationTool="fmi3-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="rtac_plant" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="rtac_plant" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="q" valueReference="1" description="cart position" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="q_dot" valueReference="2" description="cart velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="theta" valueReference="3" description="rotor angle" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="theta_dot" valueReference="4" description="rotor angular velocity" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="der(q)" valueReference="5" description="derivative of q" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="1"/>
    <Float64 name="der(q_dot)" valueReference="6" description="derivative of q_dot" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="2"/>
    <Float64 name="der(theta)" valueReference="7" description="derivative of theta" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="3"/>
    <Float64 name="der(theta_dot)" valueReference="8" description="derivative of theta_dot" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="4"/>
    <Float64 name="F_d" valueReference="9" description="disturbance force actually applied: exosystem + F_ext" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="N" valueReference="10" description="torque on the rotor" causality="input" variability="continuous" intermediateUpdate="true" unit="N.m" start="0.0"/>
    <Float64 name="F_ext" valueReference="11" description="external force on the cart, added to the exosystem&apos;s" causality="input" variability="continuous" intermediateUpdate="true" unit="N" start="0.0"/>
    <Float64 name="M" valueReference="12" description="cart mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5e-324" start="1.3608"/>
    <Float64 name="m" valueReference="13" description="rotor mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="5e-324" start="0.096"/>
    <Float64 name="e" valueReference="14" description="eccentricity of the rotor&apos;s mass" causality="parameter" variability="fixed" initial="exact" unit="m" min="5e-324" start="0.0592"/>
    <Float64 name="I" valueReference="15" description="rotor inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="5e-324" start="0.0002175"/>
    <Float64 name="k" valueReference="16" description="spring constant" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="5e-324" start="186.3"/>
    <Float64 name="q0" valueReference="17" description="initial cart position" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="q_dot0" valueReference="18" description="initial cart velocity" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="theta0" valueReference="19" description="initial rotor angle" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="theta_dot0" valueReference="20" description="initial rotor angular velocity" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="bias" valueReference="21" description="constant part of the disturbance force" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="omega" valueReference="22" description="frequency 1 of F_d; frequency 2 of F_d; frequency 3 of F_d; frequency 4 of F_d; frequency 5 of F_d; frequency 6 of F_d; frequency 7 of F_d; frequency 8 of F_d" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="22.617075964985634 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="amp" valueReference="23" description="amplitude 1 of F_d; amplitude 2 of F_d; amplitude 3 of F_d; amplitude 4 of F_d; amplitude 5 of F_d; amplitude 6 of F_d; amplitude 7 of F_d; amplitude 8 of F_d" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.0" start="0.07265681899609946 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="phase" valueReference="24" description="phase 1 of F_d; phase 2 of F_d; phase 3 of F_d; phase 4 of F_d; phase 5 of F_d; phase 6 of F_d; phase 7 of F_d; phase 8 of F_d" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="w" valueReference="25" description="exosystem bias state; exosystem state 1 of frequency 1; exosystem state 2 of frequency 1; exosystem state 1 of frequency 2; exosystem state 2 of frequency 2; exosystem state 1 of frequency 3; exosystem state 2 of frequency 3; exosystem state 1 of frequency 4; exosystem state 2 of frequency 4; exosystem state 1 of frequency 5; exosystem state 2 of frequency 5; exosystem state 1 of frequency 6; exosystem state 2 of frequency 6; exosystem state 1 of frequency 7; exosystem state 2 of frequency 7; exosystem state 1 of frequency 8; exosystem state 2 of frequency 8" causality="local" variability="continuous" initial="calculated" unit="N">
      <Dimension start="17"/>
    </Float64>
    <Float64 name="der(w)" valueReference="26" description="derivative of w[1]; derivative of w[2]; derivative of w[3]; derivative of w[4]; derivative of w[5]; derivative of w[6]; derivative of w[7]; derivative of w[8]; derivative of w[9]; derivative of w[10]; derivative of w[11]; derivative of w[12]; derivative of w[13]; derivative of w[14]; derivative of w[15]; derivative of w[16]; derivative of w[17]" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="25">
      <Dimension start="17"/>
    </Float64>
    <Int32 name="n_freq" valueReference="27" description="number of active disturbance frequencies" causality="parameter" variability="fixed" initial="exact" min="0" max="8" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="1 2 3 4 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="2" dependencies="1 2 3 4 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="3" dependencies="1 2 3 4 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="4" dependencies="1 2 3 4 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="1 2 3 4 11 25" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="5"/>
    <ContinuousStateDerivative valueReference="6"/>
    <ContinuousStateDerivative valueReference="7"/>
    <ContinuousStateDerivative valueReference="8"/>
    <ContinuousStateDerivative valueReference="26"/>
    <InitialUnknown valueReference="1" dependencies="17" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="2" dependencies="18" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="3" dependencies="19" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="4" dependencies="20" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="5" dependencies="18" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="6" dependencies="10 11 12 13 14 15 16 17 19 20 21 23 24 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="20" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="8" dependencies="10 11 12 13 14 15 16 17 19 20 21 23 24 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="11 21 23 24 27" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="21 23 24 27" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="22 23 24 27" dependenciesKind="dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
