<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SyncController2" guid="{35867114-5a84-b977-0c22-9e9f0875baba}" description="Synchronized (cross-coupled) control of a 2-actuator parallel manipulator or dual-drive gantry (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SyncController2" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="mm/s2" factor="1000.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/(m.s)">
      <BaseUnit kg="1" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
      <DisplayUnit name="1/mm" factor="0.001"/>
    </Unit>
    <Unit name="kg.s2/m2">
      <BaseUnit kg="1" m="-2" s="2"/>
    </Unit>
    <Unit name="kg/m2">
      <BaseUnit kg="1" m="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, parameter changes, steps"/>
    <Category name="logStatusWarning" description="Functions that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Functions that return fmi2Discard"/>
    <Category name="logStatusError" description="Functions that return fmi2Error"/>
    <Category name="logStatusFatal" description="Functions that return fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q_ref_1" valueReference="0" description="desired position q^d of joint 1" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_2" valueReference="1" description="desired position q^d of joint 2" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_1" valueReference="2" description="desired velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_2" valueReference="3" description="desired velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_1" valueReference="4" description="desired acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_2" valueReference="5" description="desired acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="6" description="measured position of joint 1" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_2" valueReference="7" description="measured position of joint 2" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="8" description="measured velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_2" valueReference="9" description="measured velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_1" valueReference="10" description="actuator force of joint 1, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="11" description="actuator force of joint 2, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="eps_1" valueReference="12" description="synchronization error eps_1 = s_1 dq_1 - s_2 dq_2, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_2" valueReference="13" description="synchronization error eps_2 = s_2 dq_2 - s_1 dq_1, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_1" valueReference="14" description="coupled position error e_1, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_2" valueReference="15" description="coupled position error e_2, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="16" description="control law: 1 = synchronous (the paper, eq. 6-12), 2 = pid (independent joint PID), 3 = adaptive (Slotine-Li, eq. 24-25)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="coupling" valueReference="17" description="coupling coefficients: 1 = inverse_reference (s_i = 1/q_ref_i, eq. 23), 2 = constant (s_i as set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="s_1" valueReference="18" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_2" valueReference="19" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_min" valueReference="20" description="inverse_reference guard: |q_ref_i| below this is an error (fmi2Error), never inf/NaN; before the first valid reference the coupling of the start values is held (start-up)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="21" description="weight of the synchronization integral, eq. (7)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="0.24743394432003482"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda" valueReference="22" description="command vector gain, eq. (9)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="156.75874870683333"/>
    </ScalarVariable>
    <ScalarVariable name="KH_1" valueReference="23" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_2" valueReference="24" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KC_1" valueReference="25" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_2" valueReference="26" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_1" valueReference="27" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_2" valueReference="28" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Keps" valueReference="29" description="synchronization feedback gain K_eps, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="100000000.0" start="14.257962884444455"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaH" valueReference="30" description="robust gain Delta^H, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="0.17308841030537378"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaC" valueReference="31" description="robust gain Delta^C, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="23.203500704507537"/>
    </ScalarVariable>
    <ScalarVariable name="sat_width" valueReference="32" description="0: sign() in eq. (11); &gt; 0: tanh(x / sat_width) against chattering" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max" valueReference="33" description="output saturation |tau_i| &lt;= tau_max for every law (0 = none)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_1" valueReference="34" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_2" valueReference="35" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_1" valueReference="36" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_2" valueReference="37" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_1" valueReference="38" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_2" valueReference="39" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_a" valueReference="40" description="adaptive: sliding surface gain, s = dq' + Lambda_a dq" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="30.266111484656875"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_1" valueReference="41" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_2" valueReference="42" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_m" valueReference="43" description="adaptive: adaptation gain of the mass estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.s2/m2" min="0.0" max="100000000.0" start="4.892220481032245"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_b" valueReference="44" description="adaptive: adaptation gain of the viscous-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg/m2" min="0.0" max="10000000000.0" start="108.70188455918668"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_c" valueReference="45" description="adaptive: adaptation gain of the Coulomb-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="382.29403794523233"/>
    </ScalarVariable>
    <ScalarVariable name="v_smooth" valueReference="46" description="adaptive: velocity scale of the Coulomb regressor tanh(q_r'/v_smooth)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="1 2 3 4 5 7 8 9 10"/>
      <Unknown index="12" dependencies="1 2 3 4 6 7 8 9 10"/>
      <Unknown index="13" dependencies="1 2 7 8"/>
      <Unknown index="14" dependencies="1 2 7 8"/>
      <Unknown index="15" dependencies="1 7"/>
      <Unknown index="16" dependencies="2 8"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="1 2 3 4 5 7 8 9 10 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
      <Unknown index="12" dependencies="1 2 3 4 6 7 8 9 10 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47"/>
      <Unknown index="13" dependencies="1 2 7 8 18 19 20"/>
      <Unknown index="14" dependencies="1 2 7 8 18 19 20"/>
      <Unknown index="15" dependencies="1 7 18 19 22"/>
      <Unknown index="16" dependencies="2 8 18 20 22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
