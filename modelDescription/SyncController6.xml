<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SyncController6" guid="{c486f6cb-a2b6-f397-463b-8928bf77759a}" description="Synchronized (cross-coupled) control of a 6-actuator parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SyncController6" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="q_ref_4" valueReference="3" description="desired position q^d of joint 4" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_5" valueReference="4" description="desired position q^d of joint 5" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_6" valueReference="5" description="desired position q^d of joint 6" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_1" valueReference="6" description="desired velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_2" valueReference="7" description="desired velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_3" valueReference="8" description="desired velocity of joint 3" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_4" valueReference="9" description="desired velocity of joint 4" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_5" valueReference="10" description="desired velocity of joint 5" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_6" valueReference="11" description="desired velocity of joint 6" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_1" valueReference="12" description="desired acceleration of joint 1" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_2" valueReference="13" description="desired acceleration of joint 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_3" valueReference="14" description="desired acceleration of joint 3" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_4" valueReference="15" description="desired acceleration of joint 4" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_5" valueReference="16" description="desired acceleration of joint 5" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_6" valueReference="17" description="desired acceleration of joint 6" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="18" description="measured position of joint 1" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_2" valueReference="19" description="measured position of joint 2" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_3" valueReference="20" description="measured position of joint 3" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_4" valueReference="21" description="measured position of joint 4" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_5" valueReference="22" description="measured position of joint 5" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="q_6" valueReference="23" description="measured position of joint 6" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="24" description="measured velocity of joint 1" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_2" valueReference="25" description="measured velocity of joint 2" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_3" valueReference="26" description="measured velocity of joint 3" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_4" valueReference="27" description="measured velocity of joint 4" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_5" valueReference="28" description="measured velocity of joint 5" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_6" valueReference="29" description="measured velocity of joint 6" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_1" valueReference="30" description="actuator force of joint 1, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="31" description="actuator force of joint 2, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="32" description="actuator force of joint 3, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_4" valueReference="33" description="actuator force of joint 4, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_5" valueReference="34" description="actuator force of joint 5, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_6" valueReference="35" description="actuator force of joint 6, eq. (11) (or PID / adaptive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="eps_1" valueReference="36" description="synchronization error eps_1 = s_1 dq_1 - s_2 dq_2, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_2" valueReference="37" description="synchronization error eps_2 = s_2 dq_2 - s_3 dq_3, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_3" valueReference="38" description="synchronization error eps_3 = s_3 dq_3 - s_4 dq_4, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_4" valueReference="39" description="synchronization error eps_4 = s_4 dq_4 - s_5 dq_5, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_5" valueReference="40" description="synchronization error eps_5 = s_5 dq_5 - s_6 dq_6, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eps_6" valueReference="41" description="synchronization error eps_6 = s_6 dq_6 - s_1 dq_1, eq. (6)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_1" valueReference="42" description="coupled position error e_1, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_2" valueReference="43" description="coupled position error e_2, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_3" valueReference="44" description="coupled position error e_3, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_4" valueReference="45" description="coupled position error e_4, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_5" valueReference="46" description="coupled position error e_5, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_6" valueReference="47" description="coupled position error e_6, eq. (7)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="48" description="control law: 1 = synchronous (the paper, eq. 6-12), 2 = pid (independent joint PID), 3 = adaptive (Slotine-Li, eq. 24-25)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="coupling" valueReference="49" description="coupling coefficients: 1 = inverse_reference (s_i = 1/q_ref_i, eq. 23), 2 = constant (s_i as set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="s_1" valueReference="50" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_2" valueReference="51" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_3" valueReference="52" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_4" valueReference="53" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_5" valueReference="54" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_6" valueReference="55" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/m" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_min" valueReference="56" description="inverse_reference guard: |q_ref_i| below this is an error (fmi2Error), never inf/NaN; before the first valid reference the coupling of the start values is held (start-up)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="57" description="weight of the synchronization integral, eq. (7)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="0.24743394432003482"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda" valueReference="58" description="command vector gain, eq. (9)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="156.75874870683333"/>
    </ScalarVariable>
    <ScalarVariable name="KH_1" valueReference="59" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_2" valueReference="60" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_3" valueReference="61" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_4" valueReference="62" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_5" valueReference="63" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KH_6" valueReference="64" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="2.8599160346064085"/>
    </ScalarVariable>
    <ScalarVariable name="KC_1" valueReference="65" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_2" valueReference="66" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_3" valueReference="67" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_4" valueReference="68" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_5" valueReference="69" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="KC_6" valueReference="70" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="4.568463094609456"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_1" valueReference="71" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_2" valueReference="72" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_3" valueReference="73" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_4" valueReference="74" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_5" valueReference="75" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Kr_6" valueReference="76" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="848.0404246591817"/>
    </ScalarVariable>
    <ScalarVariable name="Keps" valueReference="77" description="synchronization feedback gain K_eps, eq. (11)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" min="0.0" max="100000000.0" start="14.257962884444455"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaH" valueReference="78" description="robust gain Delta^H, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" min="0.0" max="100000.0" start="0.17308841030537378"/>
    </ScalarVariable>
    <ScalarVariable name="DeltaC" valueReference="79" description="robust gain Delta^C, eq. (12)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="23.203500704507537"/>
    </ScalarVariable>
    <ScalarVariable name="sat_width" valueReference="80" description="0: sign() in eq. (11); &gt; 0: tanh(x / sat_width) against chattering" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max" valueReference="81" description="output saturation |tau_i| &lt;= tau_max for every law (0 = none)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" min="0.0" max="1000000000.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_1" valueReference="82" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_2" valueReference="83" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_3" valueReference="84" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_4" valueReference="85" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_5" valueReference="86" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_6" valueReference="87" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="28700.46043721302"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_1" valueReference="88" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_2" valueReference="89" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_3" valueReference="90" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_4" valueReference="91" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_5" valueReference="92" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_6" valueReference="93" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/(m.s)" min="0.0" max="1000000000000.0" start="12099331.180627132"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_1" valueReference="94" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_2" valueReference="95" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_3" valueReference="96" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_4" valueReference="97" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_5" valueReference="98" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_6" valueReference="99" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2394.415862405497"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda_a" valueReference="100" description="adaptive: sliding surface gain, s = dq' + Lambda_a dq" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" max="1000000.0" start="30.266111484656875"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_1" valueReference="101" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_2" valueReference="102" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_3" valueReference="103" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_4" valueReference="104" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_5" valueReference="105" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Ka_6" valueReference="106" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2372.9542864811638"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_m" valueReference="107" description="adaptive: adaptation gain of the mass estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.s2/m2" min="0.0" max="100000000.0" start="4.892220481032245"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_b" valueReference="108" description="adaptive: adaptation gain of the viscous-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg/m2" min="0.0" max="10000000000.0" start="108.70188455918668"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma_c" valueReference="109" description="adaptive: adaptation gain of the Coulomb-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000000.0" start="382.29403794523233"/>
    </ScalarVariable>
    <ScalarVariable name="v_smooth" valueReference="110" description="adaptive: velocity scale of the Coulomb regressor tanh(q_r'/v_smooth)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="0.0" max="10.0" start="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies="1 2 6 7 8 12 13 19 20 24 25 26 30"/>
      <Unknown index="32" dependencies="1 2 3 7 8 9 14 19 20 21 25 26 27"/>
      <Unknown index="33" dependencies="2 3 4 8 9 10 15 20 21 22 26 27 28"/>
      <Unknown index="34" dependencies="3 4 5 9 10 11 16 21 22 23 27 28 29"/>
      <Unknown index="35" dependencies="4 5 6 10 11 12 17 22 23 24 28 29 30"/>
      <Unknown index="36" dependencies="1 5 6 7 11 12 18 19 23 24 25 29 30"/>
      <Unknown index="37" dependencies="1 2 19 20"/>
      <Unknown index="38" dependencies="2 3 20 21"/>
      <Unknown index="39" dependencies="3 4 21 22"/>
      <Unknown index="40" dependencies="4 5 22 23"/>
      <Unknown index="41" dependencies="5 6 23 24"/>
      <Unknown index="42" dependencies="1 6 19 24"/>
      <Unknown index="43" dependencies="1 19"/>
      <Unknown index="44" dependencies="2 20"/>
      <Unknown index="45" dependencies="3 21"/>
      <Unknown index="46" dependencies="4 22"/>
      <Unknown index="47" dependencies="5 23"/>
      <Unknown index="48" dependencies="6 24"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="31" dependencies="1 2 6 7 8 12 13 19 20 24 25 26 30 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="32" dependencies="1 2 3 7 8 9 14 19 20 21 25 26 27 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="33" dependencies="2 3 4 8 9 10 15 20 21 22 26 27 28 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="34" dependencies="3 4 5 9 10 11 16 21 22 23 27 28 29 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="35" dependencies="4 5 6 10 11 12 17 22 23 24 28 29 30 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="36" dependencies="1 5 6 7 11 12 18 19 23 24 25 29 30 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="37" dependencies="1 2 19 20 50 51 52"/>
      <Unknown index="38" dependencies="2 3 20 21 50 52 53"/>
      <Unknown index="39" dependencies="3 4 21 22 50 53 54"/>
      <Unknown index="40" dependencies="4 5 22 23 50 54 55"/>
      <Unknown index="41" dependencies="5 6 23 24 50 55 56"/>
      <Unknown index="42" dependencies="1 6 19 24 50 51 56"/>
      <Unknown index="43" dependencies="1 19 50 51 58"/>
      <Unknown index="44" dependencies="2 20 50 52 58"/>
      <Unknown index="45" dependencies="3 21 50 53 58"/>
      <Unknown index="46" dependencies="4 22 50 54 58"/>
      <Unknown index="47" dependencies="5 23 50 55 58"/>
      <Unknown index="48" dependencies="6 24 50 56 58"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
