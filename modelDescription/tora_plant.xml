<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tora_plant" guid="{876da5b8-625b-d064-9128-fd00f06a4846}" description="TORA / RTAC benchmark plant with a sinusoidal disturbance exosystem (Quan &amp; Cai)" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tora_plant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="tora_plant" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x1" valueReference="0" description="cart position (normalised)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="1" description="cart velocity" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="2" description="rotor angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x4" valueReference="3" description="rotor angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x1)" valueReference="4" description="derivative of x1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(x2)" valueReference="5" description="derivative of x2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x3)" valueReference="6" description="derivative of x3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(x4)" valueReference="7" description="derivative of x4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="8" description="measured output y = x3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="F_d" valueReference="9" description="disturbance force actually applied: exosystem + F_ext" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="10" description="control torque on the rotor" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="11" description="external force added to the exosystem's F_d" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="eps" valueReference="12" description="coupling 0 &lt; eps &lt; 1 between cart and rotor" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" max="0.9999999999999999" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="x0[1]" valueReference="13" description="initial x1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[2]" valueReference="14" description="initial x2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[3]" valueReference="15" description="initial x3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[4]" valueReference="16" description="initial x4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias" valueReference="17" description="constant part of the disturbance force" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="18" description="frequency 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="19" description="frequency 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="20" description="frequency 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[4]" valueReference="21" description="frequency 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[5]" valueReference="22" description="frequency 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[6]" valueReference="23" description="frequency 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[7]" valueReference="24" description="frequency 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[8]" valueReference="25" description="frequency 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[1]" valueReference="26" description="amplitude 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="amp[2]" valueReference="27" description="amplitude 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[3]" valueReference="28" description="amplitude 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[4]" valueReference="29" description="amplitude 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[5]" valueReference="30" description="amplitude 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[6]" valueReference="31" description="amplitude 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[7]" valueReference="32" description="amplitude 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[8]" valueReference="33" description="amplitude 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[1]" valueReference="34" description="phase 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[2]" valueReference="35" description="phase 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[3]" valueReference="36" description="phase 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[4]" valueReference="37" description="phase 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[5]" valueReference="38" description="phase 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[6]" valueReference="39" description="phase 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[7]" valueReference="40" description="phase 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[8]" valueReference="41" description="phase 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="42" description="exosystem bias state" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="43" description="exosystem state 1 of frequency 1" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="44" description="exosystem state 2 of frequency 1" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="45" description="exosystem state 1 of frequency 2" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="46" description="exosystem state 2 of frequency 2" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="47" description="exosystem state 1 of frequency 3" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="48" description="exosystem state 2 of frequency 3" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="49" description="exosystem state 1 of frequency 4" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="50" description="exosystem state 2 of frequency 4" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="51" description="exosystem state 1 of frequency 5" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[11]" valueReference="52" description="exosystem state 2 of frequency 5" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[12]" valueReference="53" description="exosystem state 1 of frequency 6" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[13]" valueReference="54" description="exosystem state 2 of frequency 6" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[14]" valueReference="55" description="exosystem state 1 of frequency 7" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[15]" valueReference="56" description="exosystem state 2 of frequency 7" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[16]" valueReference="57" description="exosystem state 1 of frequency 8" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w[17]" valueReference="58" description="exosystem state 2 of frequency 8" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(w[1])" valueReference="59" description="derivative of w[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[2])" valueReference="60" description="derivative of w[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="44"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[3])" valueReference="61" description="derivative of w[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[4])" valueReference="62" description="derivative of w[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[5])" valueReference="63" description="derivative of w[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[6])" valueReference="64" description="derivative of w[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[7])" valueReference="65" description="derivative of w[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[8])" valueReference="66" description="derivative of w[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[9])" valueReference="67" description="derivative of w[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[10])" valueReference="68" description="derivative of w[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[11])" valueReference="69" description="derivative of w[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="53"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[12])" valueReference="70" description="derivative of w[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="54"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[13])" valueReference="71" description="derivative of w[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[14])" valueReference="72" description="derivative of w[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[15])" valueReference="73" description="derivative of w[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[16])" valueReference="74" description="derivative of w[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[17])" valueReference="75" description="derivative of w[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="n_freq" valueReference="0" description="number of active disturbance frequencies" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1 2 3 4 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="1 2 3 4 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="1 2 3 4 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="1 2 3 4 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 12 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="2" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="12 13 14 16 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="11 12 13 16 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="10" dependencies="12 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 77" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="27 35 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="45" dependencies="27 35 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="46" dependencies="28 36 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="47" dependencies="28 36 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="48" dependencies="29 37 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="29 37 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="50" dependencies="30 38 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51" dependencies="30 38 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="31 39 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="53" dependencies="31 39 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="54" dependencies="32 40 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="55" dependencies="32 40 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="56" dependencies="33 41 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="57" dependencies="33 41 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="58" dependencies="34 42 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="59" dependencies="34 42 77" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="60" dependencies="" dependenciesKind=""/>
      <Unknown index="61" dependencies="19 27 35 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="19 27 35 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="20 28 36 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="20 28 36 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="21 29 37 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="21 29 37 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="22 30 38 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="22 30 38 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="23 31 39 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="23 31 39 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="24 32 40 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="24 32 40 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="25 33 41 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="25 33 41 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="26 34 42 77" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="26 34 42 77" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
