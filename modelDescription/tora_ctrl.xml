<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="tora_ctrl" guid="{51725569-b511-c07d-5815-99e729655b96}" description="Additive-state-decomposition tracking controller for the TORA (Quan &amp; Cai, Theorem 5)" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="tora_ctrl" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="tora_ctrl" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <ScalarVariable name="x1" valueReference="0" description="measured cart position x1" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x2" valueReference="1" description="measured cart velocity x2" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x3" valueReference="2" description="measured rotor angle x3" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x4" valueReference="3" description="measured rotor rate x4" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="4" description="reference for y = x3, |r| &lt; pi/2" causality="input" variability="continuous">
      <Real unit="rad" min="-1.5707963267948963" max="1.5707963267948963" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="5" description="control torque, eq. (RTACmodelcontroller)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="F_d_hat" valueReference="6" description="disturbance estimate l1 C_d^T w_hat (Theorem 1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_p" valueReference="7" description="filtered tracking error (C + aB)^T x_p hat - r, eq. (definition)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y_p" valueReference="8" description="primary output: third component of x_p hat" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_s[1]" valueReference="9" description="secondary state estimate x_s hat 1 (Theorem 4)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_s[2]" valueReference="10" description="secondary state estimate x_s hat 2 (Theorem 4)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_s[3]" valueReference="11" description="secondary state estimate x_s hat 3 (Theorem 4)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_s[4]" valueReference="12" description="secondary state estimate x_s hat 4 (Theorem 4)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_p" valueReference="13" description="primary control v_p, eq. (controllerforpri)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="14" description="secondary control v_s, eq. (RTAC_controlforsecon)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps" valueReference="15" description="coupling 0 &lt; eps &lt; 1 assumed by the controller" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" max="0.9999999999999999" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="16" description="filter constant a &gt; 0 of e_p" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[1]" valueReference="17" description="state feedback gain K1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[2]" valueReference="18" description="state feedback gain K2" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="K[3]" valueReference="19" description="state feedback gain K3" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="K[4]" valueReference="20" description="state feedback gain K4" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2.0"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="21" description="disturbance observer gain l1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="22" description="disturbance observer gain l2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="23" description="backstepping gain; 0 selects the paper's rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r changes" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="24" description="internal-model frequency 1 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="25" description="internal-model frequency 2 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="26" description="internal-model frequency 3 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[4]" valueReference="27" description="internal-model frequency 4 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[5]" valueReference="28" description="internal-model frequency 5 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[6]" valueReference="29" description="internal-model frequency 6 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[7]" valueReference="30" description="internal-model frequency 7 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[8]" valueReference="31" description="internal-model frequency 8 (&gt; 0, not 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[1]" valueReference="32" description="disturbance observer state 1" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[2]" valueReference="33" description="disturbance observer state 2" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[3]" valueReference="34" description="disturbance observer state 3" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[4]" valueReference="35" description="disturbance observer state 4" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[5]" valueReference="36" description="disturbance observer state 5" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[6]" valueReference="37" description="disturbance observer state 6" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[7]" valueReference="38" description="disturbance observer state 7" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[8]" valueReference="39" description="disturbance observer state 8" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[9]" valueReference="40" description="disturbance observer state 9" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[10]" valueReference="41" description="disturbance observer state 10" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[11]" valueReference="42" description="disturbance observer state 11" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[12]" valueReference="43" description="disturbance observer state 12" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[13]" valueReference="44" description="disturbance observer state 13" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[14]" valueReference="45" description="disturbance observer state 14" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[15]" valueReference="46" description="disturbance observer state 15" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="w_hat[16]" valueReference="47" description="disturbance observer state 16" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x4_hat" valueReference="48" description="disturbance observer estimate of x4" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[1]" valueReference="49" description="internal model state 1" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[2]" valueReference="50" description="internal model state 2" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[3]" valueReference="51" description="internal model state 3" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[4]" valueReference="52" description="internal model state 4" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[5]" valueReference="53" description="internal model state 5" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[6]" valueReference="54" description="internal model state 6" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[7]" valueReference="55" description="internal model state 7" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[8]" valueReference="56" description="internal model state 8" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[9]" valueReference="57" description="internal model state 9" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[10]" valueReference="58" description="internal model state 10" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[11]" valueReference="59" description="internal model state 11" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[12]" valueReference="60" description="internal model state 12" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[13]" valueReference="61" description="internal model state 13" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[14]" valueReference="62" description="internal model state 14" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[15]" valueReference="63" description="internal model state 15" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[16]" valueReference="64" description="internal model state 16" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="xi[17]" valueReference="65" description="internal model state 17" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[1])" valueReference="66" description="derivative of w_hat[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[2])" valueReference="67" description="derivative of w_hat[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[3])" valueReference="68" description="derivative of w_hat[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[4])" valueReference="69" description="derivative of w_hat[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[5])" valueReference="70" description="derivative of w_hat[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[6])" valueReference="71" description="derivative of w_hat[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[7])" valueReference="72" description="derivative of w_hat[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[8])" valueReference="73" description="derivative of w_hat[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="40"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[9])" valueReference="74" description="derivative of w_hat[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="41"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[10])" valueReference="75" description="derivative of w_hat[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="42"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[11])" valueReference="76" description="derivative of w_hat[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="43"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[12])" valueReference="77" description="derivative of w_hat[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="44"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[13])" valueReference="78" description="derivative of w_hat[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[14])" valueReference="79" description="derivative of w_hat[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[15])" valueReference="80" description="derivative of w_hat[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(w_hat[16])" valueReference="81" description="derivative of w_hat[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(x4_hat)" valueReference="82" description="derivative of x4_hat" causality="local" variability="continuous" initial="calculated">
      <Real derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[1])" valueReference="83" description="derivative of xi[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[2])" valueReference="84" description="derivative of xi[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[3])" valueReference="85" description="derivative of xi[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[4])" valueReference="86" description="derivative of xi[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="53"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[5])" valueReference="87" description="derivative of xi[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="54"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[6])" valueReference="88" description="derivative of xi[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[7])" valueReference="89" description="derivative of xi[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[8])" valueReference="90" description="derivative of xi[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[9])" valueReference="91" description="derivative of xi[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[10])" valueReference="92" description="derivative of xi[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[11])" valueReference="93" description="derivative of xi[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="60"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[12])" valueReference="94" description="derivative of xi[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[13])" valueReference="95" description="derivative of xi[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[14])" valueReference="96" description="derivative of xi[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[15])" valueReference="97" description="derivative of xi[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[16])" valueReference="98" description="derivative of xi[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="der(xi[17])" valueReference="99" description="derivative of xi[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="66"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_s[1])" valueReference="100" description="derivative of x_s[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_s[2])" valueReference="101" description="derivative of x_s[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_s[3])" valueReference="102" description="derivative of x_s[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_s[4])" valueReference="103" description="derivative of x_s[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="n_freq" valueReference="0" description="number of internal-model frequencies" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="8" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="104" description="the dimensionless torque u stands for: (1 - eps^2 cos^2 x3) u - eps cos x3 (x1 - eps sin x3 (1 + x4^2)) (RTAC-NOTES.md)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="105" description="0: continuous; &gt; 0: the controller samples x1, x2, x3, x4 and r at t_start + k sample_period and holds u in between" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="106" description="limit on the dimensionless torque |v| that u stands for; 0: no limit" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anti_windup" valueReference="0" description="with u_max: the observers see the applied control and the internal model's integrator tracks the limit (back-calculation); false: plain clipping" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="noise_sigma[1]" valueReference="107" description="standard deviation of Gaussian noise on the measured x1 at each sample" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_sigma[2]" valueReference="108" description="standard deviation of Gaussian noise on the measured x2 at each sample" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_sigma[3]" valueReference="109" description="standard deviation of Gaussian noise on the measured x3 at each sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_sigma[4]" valueReference="110" description="standard deviation of Gaussian noise on the measured x4 at each sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quantization[1]" valueReference="111" description="quantization step (resolution) of the measured x1; 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quantization[2]" valueReference="112" description="quantization step (resolution) of the measured x2; 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quantization[3]" valueReference="113" description="quantization step (resolution) of the measured x3; 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="quantization[4]" valueReference="114" description="quantization step (resolution) of the measured x4; 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="1" description="seed of the sensor noise (ChaCha8; sample k draws from stream k)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="1 2 3 4 5 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="3 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 10 11 12 13 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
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
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="3 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="90" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="91" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="92" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="93" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="94" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 105 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
