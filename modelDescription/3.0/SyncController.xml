<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SyncController" instantiationToken="{9a5bb8d4-df24-c8e8-f066-f3f147bb10cd}" description="Synchronized (cross-coupled) control of an n-actuator parallel manipulator or dual-drive gantry (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), n = 2..16 set in configuration mode, with PID and adaptive (Slotine-Li) laws for comparison" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi3 (Rust) 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="SyncController" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" canReturnEarlyAfterIntermediateUpdate="false" providesIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="mm/s2" factor="1000"/>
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
    <Category name="logStatusWarning" description="Functions that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Functions that return fmi3Discard"/>
    <Category name="logStatusError" description="Functions that return fmi3Error"/>
    <Category name="logStatusFatal" description="Functions that return fmi3Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <UInt64 name="n" valueReference="0" description="number of axes (actuators in the ring); sets the size of every array" causality="structuralParameter" variability="fixed" start="3" min="2" max="16"/>
    <Float64 name="q_ref" valueReference="1" description="desired position q^d of joint i" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0.02">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="v_ref" valueReference="2" description="desired velocity of joint i" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" start="0">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="a_ref" valueReference="3" description="desired acceleration of joint i" causality="input" variability="continuous" unit="m/s2" start="0">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="q" valueReference="4" description="measured position of joint i" causality="input" variability="continuous" unit="m" displayUnit="mm" start="0.02">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="v" valueReference="5" description="measured velocity of joint i" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" start="0">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="tau" valueReference="6" description="actuator force of joint i, eq. (11) (or PID / adaptive)" causality="output" variability="continuous" unit="N">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="eps" valueReference="7" description="synchronization error eps_i = s_i dq_i - s_i+1 dq_i+1, eq. (6)" causality="output" variability="continuous">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="e" valueReference="8" description="coupled position error e_i, eq. (7)" causality="output" variability="continuous">
      <Dimension valueReference="0"/>
    </Float64>
    <Int32 name="law" valueReference="9" description="control law: 1 = synchronous (the paper, eq. 6-12), 2 = pid (independent joint PID), 3 = adaptive (Slotine-Li, eq. 24-25)" causality="parameter" variability="fixed" initial="exact" min="1" max="3" start="1"/>
    <Int32 name="coupling" valueReference="10" description="coupling coefficients: 1 = inverse_reference (s_i = 1/q_ref_i, eq. 23), 2 = constant (s_i as set)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="s" valueReference="11" description="constant coupling coefficient s_i (coupling = constant), nonzero" causality="parameter" variability="tunable" initial="exact" unit="1/m" min="-1000000" max="1000000" start="20">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="q_ref_min" valueReference="12" description="inverse_reference guard: |q_ref_i| below this is an error (fmi2Error), never inf/NaN; before the first valid reference the coupling of the start values is held (start-up)" causality="parameter" variability="tunable" initial="exact" unit="m" displayUnit="mm" min="0" max="1" start="0.001"/>
    <Float64 name="beta" valueReference="13" description="weight of the synchronization integral, eq. (7)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0" max="100000" start="0.24743394432003482"/>
    <Float64 name="Lambda" valueReference="14" description="command vector gain, eq. (9)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0" max="1000000" start="156.75874870683333"/>
    <Float64 name="KH" valueReference="15" description="feedforward gain K^H_i, eq. (11)" causality="parameter" variability="tunable" initial="exact" unit="kg" min="0" max="100000" start="2.8599160346064085">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="KC" valueReference="16" description="feedforward gain K^C_i, eq. (11)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="1000000" start="4.568463094609456">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Kr" valueReference="17" description="feedback gain K_ri, eq. (11)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="100000000" start="848.0404246591817">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Keps" valueReference="18" description="synchronization feedback gain K_eps, eq. (11)" causality="parameter" variability="tunable" initial="exact" unit="N.m" min="0" max="100000000" start="14.257962884444455"/>
    <Float64 name="DeltaH" valueReference="19" description="robust gain Delta^H, eq. (12)" causality="parameter" variability="tunable" initial="exact" unit="kg" min="0" max="100000" start="0.17308841030537378"/>
    <Float64 name="DeltaC" valueReference="20" description="robust gain Delta^C, eq. (12)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="1000000" start="23.203500704507537"/>
    <Float64 name="sat_width" valueReference="21" description="0: sign() in eq. (11); &gt; 0: tanh(x / sat_width) against chattering" causality="parameter" variability="tunable" initial="exact" unit="m/s" displayUnit="mm/s" min="0" max="10" start="0.01"/>
    <Float64 name="tau_max" valueReference="22" description="output saturation |tau_i| &lt;= tau_max for every law (0 = none)" causality="parameter" variability="tunable" initial="exact" unit="N" min="0" max="1000000000" start="1000"/>
    <Float64 name="Kp" valueReference="23" description="PID proportional gain" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="28700.46043721302">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Ki" valueReference="24" description="PID integral gain (conditional-integration anti-windup)" causality="parameter" variability="tunable" initial="exact" unit="N/(m.s)" min="0" max="1000000000000" start="12099331.180627132">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Kd" valueReference="25" description="PID derivative gain" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="100000000" start="2394.415862405497">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Lambda_a" valueReference="26" description="adaptive: sliding surface gain, s = dq' + Lambda_a dq" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0" max="1000000" start="30.266111484656875"/>
    <Float64 name="Ka" valueReference="27" description="adaptive: feedback gain K_a, eq. (24)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" min="0" max="100000000" start="2372.9542864811638">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="Gamma_m" valueReference="28" description="adaptive: adaptation gain of the mass estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact" unit="kg.s2/m2" min="0" max="100000000" start="4.892220481032245"/>
    <Float64 name="Gamma_b" valueReference="29" description="adaptive: adaptation gain of the viscous-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact" unit="kg/m2" min="0" max="10000000000" start="108.70188455918668"/>
    <Float64 name="Gamma_c" valueReference="30" description="adaptive: adaptation gain of the Coulomb-friction estimate, eq. (25)" causality="parameter" variability="tunable" initial="exact" unit="N/m" min="0" max="10000000000" start="382.29403794523233"/>
    <Float64 name="v_smooth" valueReference="31" description="adaptive: velocity scale of the Coulomb regressor tanh(q_r'/v_smooth)" causality="parameter" variability="tunable" initial="exact" unit="m/s" displayUnit="mm/s" min="0" max="10" start="0.01"/>
    <Float64 name="time" valueReference="32" description="simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies="1 2 3 4 5"/>
    <Output valueReference="7" dependencies="1 4"/>
    <Output valueReference="8" dependencies="1 4"/>
    <InitialUnknown valueReference="6" dependencies="1 2 3 4 5 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
    <InitialUnknown valueReference="7" dependencies="1 4 10 11"/>
    <InitialUnknown valueReference="8" dependencies="1 4 10 11 13"/>
  </ModelStructure>
</fmiModelDescription>
