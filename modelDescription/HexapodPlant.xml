<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HexapodPlant" guid="{6437ef92-3b7d-eda3-07ff-93f69bd2e7a0}" description="6-UPS Stewart-Gough platform: task-space rigid-body dynamics of the platform and twelve leg bodies (virtual work), reflected actuator inertia, force saturation, Coulomb + viscous friction, encoder quantization, load pulse; unit-quaternion orientation; fixed-step RK4 substeps of h_int; workspace (stroke, tilt, yaw, condition number) checked at every stage" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HexapodPlant" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="HexapodPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.25" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau_1" valueReference="0" description="actuator force command of leg 1 (saturated at f_max_1; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864294"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="1" description="actuator force command of leg 2 (saturated at f_max_2; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864294"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="2" description="actuator force command of leg 3 (saturated at f_max_3; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864293"/>
    </ScalarVariable>
    <ScalarVariable name="tau_4" valueReference="3" description="actuator force command of leg 4 (saturated at f_max_4; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864294"/>
    </ScalarVariable>
    <ScalarVariable name="tau_5" valueReference="4" description="actuator force command of leg 5 (saturated at f_max_5; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864291"/>
    </ScalarVariable>
    <ScalarVariable name="tau_6" valueReference="5" description="actuator force command of leg 6 (saturated at f_max_6; start: the static force that holds the default platform at rest)" causality="input" variability="continuous">
      <Real unit="N" start="32.13033151864296"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="6" description="measured length of leg 1 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_2" valueReference="7" description="measured length of leg 2 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_3" valueReference="8" description="measured length of leg 3 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_4" valueReference="9" description="measured length of leg 4 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_5" valueReference="10" description="measured length of leg 5 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_6" valueReference="11" description="measured length of leg 6 (encoder, enc_res)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="12" description="measured velocity of leg 1 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_2" valueReference="13" description="measured velocity of leg 2 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_3" valueReference="14" description="measured velocity of leg 3 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_4" valueReference="15" description="measured velocity of leg 4 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_5" valueReference="16" description="measured velocity of leg 5 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_6" valueReference="17" description="measured velocity of leg 6 (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_1" valueReference="18" description="true length of leg 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_2" valueReference="19" description="true length of leg 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_3" valueReference="20" description="true length of leg 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_4" valueReference="21" description="true length of leg 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_5" valueReference="22" description="true length of leg 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_true_6" valueReference="23" description="true length of leg 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="24" description="true platform mass-centre position x, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="25" description="true platform mass-centre position y, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="26" description="true platform mass-centre position z, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_w" valueReference="27" description="true platform orientation, unit quaternion (platform to base frame), scalar part" causality="output" variability="continuous">
      <Real nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_x" valueReference="28" description="true platform orientation, unit quaternion, x part" causality="output" variability="continuous">
      <Real nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_y" valueReference="29" description="true platform orientation, unit quaternion, y part" causality="output" variability="continuous">
      <Real nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="quat_z" valueReference="30" description="true platform orientation, unit quaternion, z part" causality="output" variability="continuous">
      <Real nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="31" description="true platform velocity x, base frame" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="32" description="true platform velocity y, base frame" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="vz" valueReference="33" description="true platform velocity z, base frame" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="27"/>
    </ScalarVariable>
    <ScalarVariable name="wx" valueReference="34" description="true platform angular velocity x, base frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wy" valueReference="35" description="true platform angular velocity y, base frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wz" valueReference="36" description="true platform angular velocity z, base frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" nominal="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tilt" valueReference="37" description="tilt of the platform normal from the base normal" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="38" description="rotation about the platform normal (swing-twist)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="a_1_x" valueReference="39" description="Universal-joint centre a_i in the base frame, leg 1, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.30540010175542026"/>
    </ScalarVariable>
    <ScalarVariable name="a_1_y" valueReference="40" description="Universal-joint centre a_i in the base frame, leg 1, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11115654658084234"/>
    </ScalarVariable>
    <ScalarVariable name="a_1_z" valueReference="41" description="Universal-joint centre a_i in the base frame, leg 1, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_x" valueReference="42" description="Universal-joint centre a_i in the base frame, leg 2, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.30540010175542026"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_y" valueReference="43" description="Universal-joint centre a_i in the base frame, leg 2, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.11115654658084234"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_z" valueReference="44" description="Universal-joint centre a_i in the base frame, leg 2, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_x" valueReference="45" description="Universal-joint centre a_i in the base frame, leg 3, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.05643565774175235"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_y" valueReference="46" description="Universal-joint centre a_i in the base frame, leg 3, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.3200625197289676"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_z" valueReference="47" description="Universal-joint centre a_i in the base frame, leg 3, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_x" valueReference="48" description="Universal-joint centre a_i in the base frame, leg 4, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.24896444401366782"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_y" valueReference="49" description="Universal-joint centre a_i in the base frame, leg 4, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.20890597314812534"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_z" valueReference="50" description="Universal-joint centre a_i in the base frame, leg 4, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_x" valueReference="51" description="Universal-joint centre a_i in the base frame, leg 5, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.24896444401366785"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_y" valueReference="52" description="Universal-joint centre a_i in the base frame, leg 5, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.20890597314812526"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_z" valueReference="53" description="Universal-joint centre a_i in the base frame, leg 5, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_x" valueReference="54" description="Universal-joint centre a_i in the base frame, leg 6, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.05643565774175236"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_y" valueReference="55" description="Universal-joint centre a_i in the base frame, leg 6, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.3200625197289676"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_z" valueReference="56" description="Universal-joint centre a_i in the base frame, leg 6, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_x" valueReference="57" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0921596671012655"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_y" valueReference="58" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.08444877595195753"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_z" valueReference="59" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_x" valueReference="60" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0921596671012655"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_y" valueReference="61" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.08444877595195753"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_z" valueReference="62" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_x" valueReference="63" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.027054951742262863"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_y" valueReference="64" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.12203700088999167"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_z" valueReference="65" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_x" valueReference="66" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11921461884352835"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_y" valueReference="67" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.03758822493803417"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_z" valueReference="68" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_x" valueReference="69" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11921461884352837"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_y" valueReference="70" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03758822493803413"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_z" valueReference="71" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_x" valueReference="72" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.027054951742262807"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_y" valueReference="73" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.12203700088999168"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_z" valueReference="74" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="l_min" valueReference="75" description="Shortest leg length (joint centre to joint centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="20.0" start="0.48"/>
    </ScalarVariable>
    <ScalarVariable name="l_max" valueReference="76" description="Longest leg length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="20.0" start="0.72"/>
    </ScalarVariable>
    <ScalarVariable name="max_tilt" valueReference="77" description="Workspace: largest tilt of the platform normal from the base normal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="1.5" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="max_yaw" valueReference="78" description="Workspace: largest rotation about the platform normal (swing-twist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="3.141592653589793" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="max_condition" valueReference="79" description="Workspace: largest condition number of the leg Jacobian, angular columns divided by the platform radius" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_platform" valueReference="80" description="Platform (with payload) mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="10000.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_xx" valueReference="81" description="Platform inertia tensor about its mass centre, platform frame, component _xx" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_yy" valueReference="82" description="Platform inertia tensor about its mass centre, platform frame, component _yy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.085"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_zz" valueReference="83" description="Platform inertia tensor about its mass centre, platform frame, component _zz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_xy" valueReference="84" description="Platform inertia tensor about its mass centre, platform frame, component _xy" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_xz" valueReference="85" description="Platform inertia tensor about its mass centre, platform frame, component _xz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_platform_yz" valueReference="86" description="Platform inertia tensor about its mass centre, platform frame, component _yz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="-10000.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_1" valueReference="87" description="Cylinder mass, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_2" valueReference="88" description="Cylinder mass, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_3" valueReference="89" description="Cylinder mass, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_4" valueReference="90" description="Cylinder mass, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_5" valueReference="91" description="Cylinder mass, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_cylinder_6" valueReference="92" description="Cylinder mass, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_1" valueReference="93" description="Cylinder mass centre's distance from the universal joint, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_2" valueReference="94" description="Cylinder mass centre's distance from the universal joint, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_3" valueReference="95" description="Cylinder mass centre's distance from the universal joint, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_4" valueReference="96" description="Cylinder mass centre's distance from the universal joint, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_5" valueReference="97" description="Cylinder mass centre's distance from the universal joint, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_cylinder_6" valueReference="98" description="Cylinder mass centre's distance from the universal joint, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_1" valueReference="99" description="Cylinder transverse inertia about its mass centre, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_2" valueReference="100" description="Cylinder transverse inertia about its mass centre, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_3" valueReference="101" description="Cylinder transverse inertia about its mass centre, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_4" valueReference="102" description="Cylinder transverse inertia about its mass centre, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_5" valueReference="103" description="Cylinder transverse inertia about its mass centre, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="I_cylinder_6" valueReference="104" description="Cylinder transverse inertia about its mass centre, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.03"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_1" valueReference="105" description="Piston mass, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_2" valueReference="106" description="Piston mass, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_3" valueReference="107" description="Piston mass, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_4" valueReference="108" description="Piston mass, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_5" valueReference="109" description="Piston mass, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_piston_6" valueReference="110" description="Piston mass, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_1" valueReference="111" description="Piston mass centre's distance from the spherical joint, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_2" valueReference="112" description="Piston mass centre's distance from the spherical joint, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_3" valueReference="113" description="Piston mass centre's distance from the spherical joint, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_4" valueReference="114" description="Piston mass centre's distance from the spherical joint, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_5" valueReference="115" description="Piston mass centre's distance from the spherical joint, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="e_piston_6" valueReference="116" description="Piston mass centre's distance from the spherical joint, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="10.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_1" valueReference="117" description="Piston transverse inertia about its mass centre, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_2" valueReference="118" description="Piston transverse inertia about its mass centre, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_3" valueReference="119" description="Piston transverse inertia about its mass centre, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_4" valueReference="120" description="Piston transverse inertia about its mass centre, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_5" valueReference="121" description="Piston transverse inertia about its mass centre, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="I_piston_6" valueReference="122" description="Piston transverse inertia about its mass centre, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.0" max="1000.0" start="0.0075"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_1" valueReference="123" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="19.73920880217872"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_2" valueReference="124" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="21.318345506353015"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_3" valueReference="125" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="18.16007209800442"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_4" valueReference="126" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="20.528777154265864"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_5" valueReference="127" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="18.949640450091568"/>
    </ScalarVariable>
    <ScalarVariable name="m_act_6" valueReference="128" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="1000.0" start="22.107913858440163"/>
    </ScalarVariable>
    <ScalarVariable name="g_x" valueReference="129" description="Gravity in the base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" displayUnit="mm/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g_y" valueReference="130" description="Gravity in the base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" displayUnit="mm/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g_z" valueReference="131" description="Gravity in the base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" displayUnit="mm/s2" min="-100.0" max="100.0" start="-9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_1" valueReference="132" description="Actuator force limit (saturation), leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_2" valueReference="133" description="Actuator force limit (saturation), leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_3" valueReference="134" description="Actuator force limit (saturation), leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_4" valueReference="135" description="Actuator force limit (saturation), leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_5" valueReference="136" description="Actuator force limit (saturation), leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_max_6" valueReference="137" description="Actuator force limit (saturation), leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.001" max="1000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_1" valueReference="138" description="Coulomb friction level, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_2" valueReference="139" description="Coulomb friction level, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="24.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_3" valueReference="140" description="Coulomb friction level, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="28.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_4" valueReference="141" description="Coulomb friction level, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="22.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_5" valueReference="142" description="Coulomb friction level, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="26.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc_6" valueReference="143" description="Coulomb friction level, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_1" valueReference="144" description="Viscous friction coefficient, leg 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_2" valueReference="145" description="Viscous friction coefficient, leg 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_3" valueReference="146" description="Viscous friction coefficient, leg 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="80.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_4" valueReference="147" description="Viscous friction coefficient, leg 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="65.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_5" valueReference="148" description="Viscous friction coefficient, leg 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="75.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_6" valueReference="149" description="Viscous friction coefficient, leg 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000.0" start="85.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_s" valueReference="150" description="Coulomb smoothing speed in Fc tanh(l' / v_s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="mm/s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="enc_res" valueReference="151" description="Encoder resolution per count (0 = exact measurement)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.001" start="7.62939453125e-8"/>
    </ScalarVariable>
    <ScalarVariable name="vel_mode" valueReference="152" description="Measured velocity: 0 = true velocity, 1 = differenced encoder positions over the communication step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="load_enabled" valueReference="153" description="Whether the load pulse acts" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_x" valueReference="154" description="Load force on the platform at its mass centre, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_y" valueReference="155" description="Load force on the platform at its mass centre, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_force_z" valueReference="156" description="Load force on the platform at its mass centre, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="-100.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_torque_x" valueReference="157" description="Load torque on the platform, base frame, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_torque_y" valueReference="158" description="Load torque on the platform, base frame, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_torque_z" valueReference="159" description="Load torque on the platform, base frame, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="load_start" valueReference="160" description="Load pulse start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="load_duration" valueReference="161" description="Load pulse duration (&lt;= 0: a step that never ends)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="p0_x" valueReference="162" description="Initial position of the platform's mass centre (at rest), x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0_y" valueReference="163" description="Initial position of the platform's mass centre (at rest), y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0_z" valueReference="164" description="Initial position of the platform's mass centre (at rest), z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.5953999665613556"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_x" valueReference="165" description="Initial orientation (rotation vector: axis times angle, base frame)_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_y" valueReference="166" description="Initial orientation (rotation vector: axis times angle, base frame)_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_z" valueReference="167" description="Initial orientation (rotation vector: axis times angle, base frame)_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="h_int" valueReference="168" description="RK4 substep (communication steps are split into substeps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="der(quat_w)" valueReference="169" description="quaternion rate, scalar part (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(quat_x)" valueReference="170" description="quaternion rate, x part (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(quat_y)" valueReference="171" description="quaternion rate, y part (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(quat_z)" valueReference="172" description="quaternion rate, z part (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx)" valueReference="173" description="platform acceleration x (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy)" valueReference="174" description="platform acceleration y (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(vz)" valueReference="175" description="platform acceleration z (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(wx)" valueReference="176" description="platform angular acceleration x (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(wy)" valueReference="177" description="platform angular acceleration y (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(wz)" valueReference="178" description="platform angular acceleration z (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="37"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="8" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="9" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="10" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="11" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="12" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="13" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="14" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="15" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="16" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="17" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="18" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="19" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="20" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="21" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="22" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="23" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="24" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="25" dependencies="25"/>
      <Unknown index="26" dependencies="26"/>
      <Unknown index="27" dependencies="27"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
      <Unknown index="31" dependencies="31"/>
      <Unknown index="32" dependencies="32"/>
      <Unknown index="33" dependencies="33"/>
      <Unknown index="34" dependencies="34"/>
      <Unknown index="35" dependencies="35"/>
      <Unknown index="36" dependencies="36"/>
      <Unknown index="37" dependencies="37"/>
      <Unknown index="38" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="39" dependencies="25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    </Outputs>
    <Derivatives>
      <Unknown index="32" dependencies="32"/>
      <Unknown index="33" dependencies="33"/>
      <Unknown index="34" dependencies="34"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="8" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="9" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="10" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="11" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="12" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="20" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="21" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="22" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="23" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="24" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="25" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="26" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="27" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="28" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="29" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="30" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="31" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="39" dependencies="40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
