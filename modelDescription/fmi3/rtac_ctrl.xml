<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="rtac_ctrl" instantiationToken="{dcd7355f-93d0-1571-b842-6ba9d48cf0c2}" description="Additive-state-decomposition tracking controller (Quan &amp; Cai, Theorem 5) for the physical RTAC: SI measurements in, torque out" version="0.1.0" generationTool="fmi3-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="rtac_ctrl" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="rtac_ctrl" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Float64 name="q" valueReference="1" description="measured cart position" causality="input" variability="continuous" intermediateUpdate="true" unit="m" start="0.0"/>
    <Float64 name="q_dot" valueReference="2" description="measured cart velocity" causality="input" variability="continuous" intermediateUpdate="true" unit="m/s" start="0.0"/>
    <Float64 name="theta" valueReference="3" description="measured rotor angle" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" start="0.0"/>
    <Float64 name="theta_dot" valueReference="4" description="measured rotor angular velocity" causality="input" variability="continuous" intermediateUpdate="true" unit="rad/s" start="0.0"/>
    <Float64 name="r" valueReference="5" description="reference for the rotor angle theta, |r| &lt; pi/2" causality="input" variability="continuous" intermediateUpdate="true" unit="rad" min="-1.5707963267948963" max="1.5707963267948963" start="0.5"/>
    <Float64 name="N" valueReference="6" description="torque on the rotor: the paper&apos;s u through the inverse input transformation" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="u" valueReference="7" description="the paper&apos;s control u (normalized, transformed), eq. (RTACmodelcontroller)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="F_d_hat" valueReference="8" description="disturbance force estimate, in N (Theorem 1)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="M" valueReference="9" description="cart mass of the nominal plant" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="1.3608"/>
    <Float64 name="m" valueReference="10" description="rotor mass of the nominal plant" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.0" start="0.096"/>
    <Float64 name="e" valueReference="11" description="eccentricity of the nominal plant&apos;s rotor" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.0592"/>
    <Float64 name="I" valueReference="12" description="rotor inertia of the nominal plant" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0.0" start="0.0002175"/>
    <Float64 name="k" valueReference="13" description="spring constant of the nominal plant" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" start="186.3"/>
    <Float64 name="a" valueReference="14" description="filter constant a &gt; 0 of e_p" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="1.0"/>
    <Float64 name="K" valueReference="15" description="state feedback gain K1; state feedback gain K2; state feedback gain K3; state feedback gain K4" causality="parameter" variability="fixed" initial="exact" start="0.0 -0.2 -1.0 -2.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="l1" valueReference="16" description="disturbance observer gain l1 &gt; 0" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="10.0"/>
    <Float64 name="l2" valueReference="17" description="disturbance observer gain l2 &gt; 0" causality="parameter" variability="fixed" initial="exact" min="5e-324" start="10.0"/>
    <Float64 name="b" valueReference="18" description="backstepping gain; 0 selects the paper&apos;s rule b = 0.75 * 2(1 - 2|r|/pi), recomputed when r changes" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0"/>
    <Float64 name="omega" valueReference="19" description="internal-model frequency 1 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 2 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 3 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 4 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 5 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 6 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 7 in rad/s (&gt; 0, not sqrt(k/(M+m))); internal-model frequency 8 in rad/s (&gt; 0, not sqrt(k/(M+m)))" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="22.617075964985634 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="w_hat" valueReference="20" description="disturbance observer state 1; disturbance observer state 2; disturbance observer state 3; disturbance observer state 4; disturbance observer state 5; disturbance observer state 6; disturbance observer state 7; disturbance observer state 8; disturbance observer state 9; disturbance observer state 10; disturbance observer state 11; disturbance observer state 12; disturbance observer state 13; disturbance observer state 14; disturbance observer state 15; disturbance observer state 16" causality="local" variability="continuous" initial="calculated">
      <Dimension start="16"/>
    </Float64>
    <Float64 name="x4_hat" valueReference="21" description="disturbance observer estimate of x4" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="xi" valueReference="22" description="internal model state 1; internal model state 2; internal model state 3; internal model state 4; internal model state 5; internal model state 6; internal model state 7; internal model state 8; internal model state 9; internal model state 10; internal model state 11; internal model state 12; internal model state 13; internal model state 14; internal model state 15; internal model state 16; internal model state 17" causality="local" variability="continuous" initial="calculated">
      <Dimension start="17"/>
    </Float64>
    <Float64 name="x_s" valueReference="23" description="secondary state estimate 1; secondary state estimate 2; secondary state estimate 3; secondary state estimate 4" causality="local" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="der(w_hat)" valueReference="24" description="derivative of w_hat[1]; derivative of w_hat[2]; derivative of w_hat[3]; derivative of w_hat[4]; derivative of w_hat[5]; derivative of w_hat[6]; derivative of w_hat[7]; derivative of w_hat[8]; derivative of w_hat[9]; derivative of w_hat[10]; derivative of w_hat[11]; derivative of w_hat[12]; derivative of w_hat[13]; derivative of w_hat[14]; derivative of w_hat[15]; derivative of w_hat[16]" causality="local" variability="continuous" initial="calculated" derivative="20">
      <Dimension start="16"/>
    </Float64>
    <Float64 name="der(x4_hat)" valueReference="25" description="derivative of x4_hat" causality="local" variability="continuous" initial="calculated" derivative="21"/>
    <Float64 name="der(xi)" valueReference="26" description="derivative of xi[1]; derivative of xi[2]; derivative of xi[3]; derivative of xi[4]; derivative of xi[5]; derivative of xi[6]; derivative of xi[7]; derivative of xi[8]; derivative of xi[9]; derivative of xi[10]; derivative of xi[11]; derivative of xi[12]; derivative of xi[13]; derivative of xi[14]; derivative of xi[15]; derivative of xi[16]; derivative of xi[17]" causality="local" variability="continuous" initial="calculated" derivative="22">
      <Dimension start="17"/>
    </Float64>
    <Float64 name="der(x_s)" valueReference="27" description="derivative of x_s[1]; derivative of x_s[2]; derivative of x_s[3]; derivative of x_s[4]" causality="local" variability="continuous" initial="calculated" derivative="23">
      <Dimension start="4"/>
    </Float64>
    <Int32 name="n_freq" valueReference="28" description="number of internal-model frequencies" causality="parameter" variability="fixed" initial="exact" min="0" max="8" start="1"/>
    <Float64 name="sample_period" valueReference="29" description="0: continuous; &gt; 0: the controller samples q, q_dot, theta, theta_dot and r at t_start + k sample_period and holds N in between" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.0"/>
    <Float64 name="N_max" valueReference="30" description="torque limit |N| &lt;= N_max; 0: no limit" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" start="0.0"/>
    <Boolean name="anti_windup" valueReference="31" description="with N_max: the observers see the applied torque and the internal model&apos;s integrator tracks the limit (back-calculation); false: plain clipping" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="noise_sigma" valueReference="32" description="standard deviation of Gaussian noise on the measured q at each sample [m]; standard deviation of Gaussian noise on the measured q_dot at each sample [m/s]; standard deviation of Gaussian noise on the measured theta at each sample [rad]; standard deviation of Gaussian noise on the measured theta_dot at each sample [rad/s]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="quantization" valueReference="33" description="quantization step (resolution) of the measured q; 0: none [m]; quantization step (resolution) of the measured q_dot; 0: none [m/s]; quantization step (resolution) of the measured theta; 0: none [rad]; quantization step (resolution) of the measured theta_dot; 0: none [rad/s]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Int32 name="noise_seed" valueReference="34" description="seed of the sensor noise (ChaCha8; sample k draws from stream k)" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies="1 2 3 4 5 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="1 2 3 4 5 20 21 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="20 21 22 23" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="24"/>
    <ContinuousStateDerivative valueReference="25"/>
    <ContinuousStateDerivative valueReference="26"/>
    <ContinuousStateDerivative valueReference="27"/>
    <InitialUnknown valueReference="6" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="7" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="20" dependencies="9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="21" dependencies="9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="22" dependencies="9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="23" dependencies="9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
