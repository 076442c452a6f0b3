<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="rtac_plant" guid="{549077f8-7631-f4b0-7d12-cf70cff709eb}" description="The physical RTAC / TORA benchmark (Bupp, Bernstein, Coppola 1998) in SI units, with a sinusoidal disturbance force" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="rtac_plant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="rtac_plant" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q" valueReference="0" description="cart position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot" valueReference="1" description="cart velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="2" description="rotor angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot" valueReference="3" description="rotor angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(q)" valueReference="4" description="derivative of q" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_dot)" valueReference="5" description="derivative of q_dot" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="6" description="derivative of theta" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta_dot)" valueReference="7" description="derivative of theta_dot" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="F_d" valueReference="8" description="disturbance force actually applied: exosystem + F_ext" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="9" description="torque on the rotor" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_ext" valueReference="10" description="external force on the cart, added to the exosystem's" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="11" description="cart mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="1.3608"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="12" description="rotor mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="5e-324" start="0.096"/>
    </ScalarVariable>
    <ScalarVariable name="e" valueReference="13" description="eccentricity of the rotor's mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="5e-324" start="0.0592"/>
    </ScalarVariable>
    <ScalarVariable name="I" valueReference="14" description="rotor inertia about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="5e-324" start="0.0002175"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="15" description="spring constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="5e-324" start="186.3"/>
    </ScalarVariable>
    <ScalarVariable name="q0" valueReference="16" description="initial cart position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_dot0" valueReference="17" description="initial cart velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="18" description="initial rotor angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot0" valueReference="19" description="initial rotor angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="bias" valueReference="20" description="constant part of the disturbance force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="21" description="frequency 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="22.617075964985634"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="22" description="frequency 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="23" description="frequency 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[4]" valueReference="24" description="frequency 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[5]" valueReference="25" description="frequency 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[6]" valueReference="26" description="frequency 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[7]" valueReference="27" description="frequency 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[8]" valueReference="28" description="frequency 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[1]" valueReference="29" description="amplitude 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.07265681899609946"/>
    </ScalarVariable>
    <ScalarVariable name="amp[2]" valueReference="30" description="amplitude 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[3]" valueReference="31" description="amplitude 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[4]" valueReference="32" description="amplitude 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[5]" valueReference="33" description="amplitude 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[6]" valueReference="34" description="amplitude 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[7]" valueReference="35" description="amplitude 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amp[8]" valueReference="36" description="amplitude 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[1]" valueReference="37" description="phase 1 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[2]" valueReference="38" description="phase 2 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[3]" valueReference="39" description="phase 3 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[4]" valueReference="40" description="phase 4 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[5]" valueReference="41" description="phase 5 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[6]" valueReference="42" description="phase 6 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[7]" valueReference="43" description="phase 7 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phase[8]" valueReference="44" description="phase 8 of F_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w[1]" valueReference="45" description="exosystem bias state" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[2]" valueReference="46" description="exosystem state 1 of frequency 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="0.07265681899609946"/>
    </ScalarVariable>
    <ScalarVariable name="w[3]" valueReference="47" description="exosystem state 2 of frequency 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" nominal="0.07265681899609946"/>
    </ScalarVariable>
    <ScalarVariable name="w[4]" valueReference="48" description="exosystem state 1 of frequency 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[5]" valueReference="49" description="exosystem state 2 of frequency 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[6]" valueReference="50" description="exosystem state 1 of frequency 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[7]" valueReference="51" description="exosystem state 2 of frequency 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[8]" valueReference="52" description="exosystem state 1 of frequency 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[9]" valueReference="53" description="exosystem state 2 of frequency 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[10]" valueReference="54" description="exosystem state 1 of frequency 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[11]" valueReference="55" description="exosystem state 2 of frequency 5" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[12]" valueReference="56" description="exosystem state 1 of frequency 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[13]" valueReference="57" description="exosystem state 2 of frequency 6" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[14]" valueReference="58" description="exosystem state 1 of frequency 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[15]" valueReference="59" description="exosystem state 2 of frequency 7" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[16]" valueReference="60" description="exosystem state 1 of frequency 8" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="w[17]" valueReference="61" description="exosystem state 2 of frequency 8" causality="local" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[1])" valueReference="62" description="derivative of w[1]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[2])" valueReference="63" description="derivative of w[2]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[3])" valueReference="64" description="derivative of w[3]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[4])" valueReference="65" description="derivative of w[4]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[5])" valueReference="66" description="derivative of w[5]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[6])" valueReference="67" description="derivative of w[6]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[7])" valueReference="68" description="derivative of w[7]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[8])" valueReference="69" description="derivative of w[8]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="53"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[9])" valueReference="70" description="derivative of w[9]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="54"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[10])" valueReference="71" description="derivative of w[10]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[11])" valueReference="72" description="derivative of w[11]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[12])" valueReference="73" description="derivative of w[12]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[13])" valueReference="74" description="derivative of w[13]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[14])" valueReference="75" description="derivative of w[14]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[15])" valueReference="76" description="derivative of w[15]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="60"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[16])" valueReference="77" description="derivative of w[16]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(w[17])" valueReference="78" description="derivative of w[17]" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="n_freq" valueReference="0" description="number of active disturbance frequencies" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1 2 3 4 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="2" dependencies="1 2 3 4 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="3" dependencies="1 2 3 4 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="4" dependencies="1 2 3 4 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 11 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="2" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="10 11 12 13 14 15 16 17 19 20 21 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="8" dependencies="10 11 12 13 14 15 16 17 19 20 21 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="11 21 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 80" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="30 38 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="48" dependencies="30 38 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="49" dependencies="31 39 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="50" dependencies="31 39 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="51" dependencies="32 40 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="32 40 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="53" dependencies="33 41 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="54" dependencies="33 41 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="55" dependencies="34 42 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="56" dependencies="34 42 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="57" dependencies="35 43 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="58" dependencies="35 43 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="59" dependencies="36 44 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="60" dependencies="36 44 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="61" dependencies="37 45 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="62" dependencies="37 45 80" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="63" dependencies="" dependenciesKind=""/>
      <Unknown index="64" dependencies="22 30 38 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="22 30 38 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="23 31 39 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="23 31 39 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="24 32 40 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="24 32 40 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="25 33 41 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="25 33 41 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="26 34 42 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="26 34 42 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="27 35 43 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="27 35 43 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="28 36 44 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="28 36 44 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="29 37 45 80" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="29 37 45 80" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
