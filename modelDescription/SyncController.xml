<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SyncController" guid="{9972fb85-07e8-62c4-db5c-3119cf54057f}" description="Synchronized (cross-coupled) control of a 3-actuator parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SyncController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q_ref_3" valueReference="2" description="desired position q^d of joint 3" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_1" valueReference="3" description="desired velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_2" valueReference="4" description="desired velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_3" valueReference="5" description="desired velocity of joint 3" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_1" valueReference="6" description="desired acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_2" valueReference="7" description="desired acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_3" valueReference="8" description="desired acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="9" description="measured position of joint 1" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_2" valueReference="10" description="measured position of joint 2" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_3" valueReference="11" description="measured position of joint 3" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="12" description="measured velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_2" valueReference="13" description="measured velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_3" valueReference="14" description="measured velocity of joint 3" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_1" valueReference="15" description="actuator force of joint 1, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="16" description="actuator force of joint 2, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="17" description="actuator force of joint 3, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="eps_1" valueReference="18" description="synchronization error eps_1 = s_1 dq_1 - s_2 dq_2, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_2" valueReference="19" description="synchronization error eps_2 = s_2 dq_2 - s_3 dq_3, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_3" valueReference="20" description="synchronization error eps_3 = s_3 dq_3 - s_1 dq_1, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_1" valueReference="21" description="coupled position error e_1, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_2" valueReference="22" description="coupled position error e_2, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_3" valueReference="23" description="coupled position error e_3, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="24" description="control law: 1 = synchronous (the paper, eq. 6-12), 2 = pid (independent joint PID), 3 = adaptive (Slotine-Li, eq. 24-25)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="coupling" valueReference="25" description="coupling coefficients: 1 = inverse_reference (s_i = 1/q_ref_i, eq. 23), 2 = constant (s_i as set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="s_1" valueReference="26" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_2" valueReference="27" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_3" valueReference="28" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_min" valueReference="29" description="inverse_reference guard: |q_ref_i| below this is an error (fmi2Error), never inf/NaN; before the first valid reference the coupling of the start values is held (start-up)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="30" description="weight of the synchronization integral, eq. (7)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="0.24743394432003482"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda" valueReference="31" description="command vector gain, eq. (9)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="156.75874870683333"/>
    </ScalarVariable>
    <ScalarVariable name="KH_1" valueReference="32" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_2" valueReference="33" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_3" valueReference="34" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KC_1" valueReference="35" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_2" valueReference="36" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_3" valueReference="37" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_1" valueReference="38" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_2" valueReference="39" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_3" valueReference="40" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Keps" valueReference="41" description="synchronization feedback gain K_eps, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="100000000.0" start="14.257962884444455"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaH" valueReference="42" description="robust gain Delta^H, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="0.17308841030537378"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaC" valueReference="43" description="robust gain Delta^C, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="23.203500704507537"/>
    </ScalarVariable>
    <ScalarVariable name="sat_width" valueReference="44" description="0: sign() in eq. (11); &gt; 0: tanh(x / sat_width) against chattering" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max" valueReference="45" description="output saturation |tau_i| &lt;= tau_max for every law (0 = none)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_1" valueReference="46" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_2" valueReference="47" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_3" valueReference="48" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_1" valueReference="49" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_2" valueReference="50" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_3" valueReference="51" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_1" valueReference="52" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_2" valueReference="53" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_3" valueReference="54" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_a" valueReference="55" description="adaptive: sliding surface gain, s = dq' + Lambda_a dq" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="30.266111484656875"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_1" valueReference="56" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_2" valueReference="57" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_3" valueReference="58" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_m" valueReference="59" description="adaptive: adaptation gain of the mass estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.s2/m2" min="0.0" max="100000000.0" start="4.892220481032245"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_b" valueReference="60" description="adaptive: adaptation gain of the viscous-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg/m2" min="0.0" max="10000000000.0" start="108.70188455918668"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_c" valueReference="61" description="adaptive: adaptation gain of the Coulomb-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="382.29403794523233"/>
    </ScalarVariable>
    <ScalarVariable name="v_smooth" valueReference="62" description="adaptive: velocity scale of the Coulomb regressor tanh(q_r'/v_smooth)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 10 11 12 13 14 15"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 8 10 11 12 13 14 15"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 9 10 11 12 13 14 15"/>
      <Unknown index="19" dependencies="1 2 10 11"/>
      <Unknown index="20" dependencies="2 3 11 12"/>
      <Unknown index="21" dependencies="1 3 10 12"/>
      <Unknown index="22" dependencies="1 10"/>
      <Unknown index="23" dependencies="2 11"/>
      <Unknown index="24" dependencies="3 12"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 10 11 12 13 14 15 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 8 10 11 12 13 14 15 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 9 10 11 12 13 14 15 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63"/>
      <Unknown index="19" dependencies="1 2 10 11 26 27 28"/>
      <Unknown index="20" dependencies="2 3 11 12 26 28 29"/>
      <Unknown index="21" dependencies="1 3 10 12 26 27 29"/>
      <Unknown index="22" dependencies="1 10 26 27 31"/>
      <Unknown index="23" dependencies="2 11 26 28 31"/>
      <Unknown index="24" dependencies="3 12 26 29 31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
