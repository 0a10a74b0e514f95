<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexapodPlant" instantiationToken="{6091a9e2-cfea-12f3-993e-bfe6a53f1d92}" description="6-UPS Stewart-Gough platform: task-space rigid-body dynamics of the platform and twelve leg bodies (virtual work), reflected actuator inertia, force saturation, Coulomb + viscous friction, encoder quantization, load pulse; unit-quaternion orientation; fixed-step RK4 substeps of h_int; workspace (stroke, tilt, yaw, condition number) checked at every stage" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi3 (Rust) 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HexapodPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HexapodPlant" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" canReturnEarlyAfterIntermediateUpdate="false" providesIntermediateUpdate="false"/>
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
    <Category name="logStatusWarning" description="Functions that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Functions that return fmi3Discard"/>
    <Category name="logStatusError" description="Functions that return fmi3Error"/>
    <Category name="logStatusFatal" description="Functions that return fmi3Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1.25" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="tau" valueReference="1" description="actuator force command of leg i (saturated at f_max_i; start: the static force that holds the default platform at rest)" causality="input" variability="continuous" unit="N" start="32.13033151864294">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q" valueReference="2" description="measured length of leg i (encoder, enc_res)" causality="output" variability="continuous" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="v" valueReference="3" description="measured velocity of leg i (vel_mode; Model Exchange: the true one)" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q_true" valueReference="4" description="true length of leg i" causality="output" variability="continuous" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="x" valueReference="5" description="true platform mass-centre position x, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm" nominal="0.1"/>
    <Float64 name="y" valueReference="6" description="true platform mass-centre position y, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm" nominal="0.1"/>
    <Float64 name="z" valueReference="7" description="true platform mass-centre position z, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm" nominal="1"/>
    <Float64 name="quat_w" valueReference="8" description="true platform orientation, unit quaternion (platform to base frame), scalar part" causality="output" variability="continuous" nominal="1"/>
    <Float64 name="quat_x" valueReference="9" description="true platform orientation, unit quaternion, x part" causality="output" variability="continuous" nominal="1"/>
    <Float64 name="quat_y" valueReference="10" description="true platform orientation, unit quaternion, y part" causality="output" variability="continuous" nominal="1"/>
    <Float64 name="quat_z" valueReference="11" description="true platform orientation, unit quaternion, z part" causality="output" variability="continuous" nominal="1"/>
    <Float64 name="vx" valueReference="12" description="true platform velocity x, base frame" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="5"/>
    <Float64 name="vy" valueReference="13" description="true platform velocity y, base frame" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="6"/>
    <Float64 name="vz" valueReference="14" description="true platform velocity z, base frame" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s" nominal="0.1" derivative="7"/>
    <Float64 name="wx" valueReference="15" description="true platform angular velocity x, base frame" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="wy" valueReference="16" description="true platform angular velocity y, base frame" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="wz" valueReference="17" description="true platform angular velocity z, base frame" causality="output" variability="continuous" unit="rad/s" displayUnit="deg/s" nominal="1"/>
    <Float64 name="tilt" valueReference="18" description="tilt of the platform normal from the base normal" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw" valueReference="19" description="rotation about the platform normal (swing-twist)" causality="output" variability="continuous" unit="rad" displayUnit="deg"/>
    <Float64 name="a_1_x" valueReference="20" description="Universal-joint centre a_i in the base frame, leg 1, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.30540010175542026"/>
    <Float64 name="a_1_y" valueReference="21" description="Universal-joint centre a_i in the base frame, leg 1, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11115654658084234"/>
    <Float64 name="a_1_z" valueReference="22" description="Universal-joint centre a_i in the base frame, leg 1, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_2_x" valueReference="23" description="Universal-joint centre a_i in the base frame, leg 2, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.30540010175542026"/>
    <Float64 name="a_2_y" valueReference="24" description="Universal-joint centre a_i in the base frame, leg 2, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.11115654658084234"/>
    <Float64 name="a_2_z" valueReference="25" description="Universal-joint centre a_i in the base frame, leg 2, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_3_x" valueReference="26" description="Universal-joint centre a_i in the base frame, leg 3, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.05643565774175235"/>
    <Float64 name="a_3_y" valueReference="27" description="Universal-joint centre a_i in the base frame, leg 3, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.3200625197289676"/>
    <Float64 name="a_3_z" valueReference="28" description="Universal-joint centre a_i in the base frame, leg 3, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_4_x" valueReference="29" description="Universal-joint centre a_i in the base frame, leg 4, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.24896444401366782"/>
    <Float64 name="a_4_y" valueReference="30" description="Universal-joint centre a_i in the base frame, leg 4, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.20890597314812534"/>
    <Float64 name="a_4_z" valueReference="31" description="Universal-joint centre a_i in the base frame, leg 4, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_5_x" valueReference="32" description="Universal-joint centre a_i in the base frame, leg 5, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.24896444401366785"/>
    <Float64 name="a_5_y" valueReference="33" description="Universal-joint centre a_i in the base frame, leg 5, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.20890597314812526"/>
    <Float64 name="a_5_z" valueReference="34" description="Universal-joint centre a_i in the base frame, leg 5, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_6_x" valueReference="35" description="Universal-joint centre a_i in the base frame, leg 6, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.05643565774175236"/>
    <Float64 name="a_6_y" valueReference="36" description="Universal-joint centre a_i in the base frame, leg 6, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.3200625197289676"/>
    <Float64 name="a_6_z" valueReference="37" description="Universal-joint centre a_i in the base frame, leg 6, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="b_1_x" valueReference="38" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.0921596671012655"/>
    <Float64 name="b_1_y" valueReference="39" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.08444877595195753"/>
    <Float64 name="b_1_z" valueReference="40" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_2_x" valueReference="41" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.0921596671012655"/>
    <Float64 name="b_2_y" valueReference="42" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.08444877595195753"/>
    <Float64 name="b_2_z" valueReference="43" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_3_x" valueReference="44" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.027054951742262863"/>
    <Float64 name="b_3_y" valueReference="45" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.12203700088999167"/>
    <Float64 name="b_3_z" valueReference="46" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_4_x" valueReference="47" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11921461884352835"/>
    <Float64 name="b_4_y" valueReference="48" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.03758822493803417"/>
    <Float64 name="b_4_z" valueReference="49" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_5_x" valueReference="50" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11921461884352837"/>
    <Float64 name="b_5_y" valueReference="51" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03758822493803413"/>
    <Float64 name="b_5_z" valueReference="52" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_6_x" valueReference="53" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.027054951742262807"/>
    <Float64 name="b_6_y" valueReference="54" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.12203700088999168"/>
    <Float64 name="b_6_z" valueReference="55" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="l_min" valueReference="56" description="Shortest leg length (joint centre to joint centre)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0.001" max="20" start="0.48"/>
    <Float64 name="l_max" valueReference="57" description="Longest leg length" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0.001" max="20" start="0.72"/>
    <Float64 name="max_tilt" valueReference="58" description="Workspace: largest tilt of the platform normal from the base normal" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="1.5" start="0.3490658503988659"/>
    <Float64 name="max_yaw" valueReference="59" description="Workspace: largest rotation about the platform normal (swing-twist)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="3.141592653589793" start="0.5235987755982988"/>
    <Float64 name="max_condition" valueReference="60" description="Workspace: largest condition number of the leg Jacobian, angular columns divided by the platform radius" causality="parameter" variability="fixed" initial="exact" min="1" max="1000000" start="20"/>
    <Float64 name="m_platform" valueReference="61" description="Platform (with payload) mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="10000" start="12"/>
    <Float64 name="I_platform_xx" valueReference="62" description="Platform inertia tensor about its mass centre, platform frame, component _xx" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0.08"/>
    <Float64 name="I_platform_yy" valueReference="63" description="Platform inertia tensor about its mass centre, platform frame, component _yy" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0.085"/>
    <Float64 name="I_platform_zz" valueReference="64" description="Platform inertia tensor about its mass centre, platform frame, component _zz" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0.135"/>
    <Float64 name="I_platform_xy" valueReference="65" description="Platform inertia tensor about its mass centre, platform frame, component _xy" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0.002"/>
    <Float64 name="I_platform_xz" valueReference="66" description="Platform inertia tensor about its mass centre, platform frame, component _xz" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0"/>
    <Float64 name="I_platform_yz" valueReference="67" description="Platform inertia tensor about its mass centre, platform frame, component _yz" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="-10000" max="10000" start="0"/>
    <Float64 name="m_cylinder_1" valueReference="68" description="Cylinder mass, leg 1" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="m_cylinder_2" valueReference="69" description="Cylinder mass, leg 2" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="m_cylinder_3" valueReference="70" description="Cylinder mass, leg 3" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="m_cylinder_4" valueReference="71" description="Cylinder mass, leg 4" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="m_cylinder_5" valueReference="72" description="Cylinder mass, leg 5" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="m_cylinder_6" valueReference="73" description="Cylinder mass, leg 6" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="3"/>
    <Float64 name="e_cylinder_1" valueReference="74" description="Cylinder mass centre's distance from the universal joint, leg 1" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_cylinder_2" valueReference="75" description="Cylinder mass centre's distance from the universal joint, leg 2" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_cylinder_3" valueReference="76" description="Cylinder mass centre's distance from the universal joint, leg 3" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_cylinder_4" valueReference="77" description="Cylinder mass centre's distance from the universal joint, leg 4" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_cylinder_5" valueReference="78" description="Cylinder mass centre's distance from the universal joint, leg 5" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_cylinder_6" valueReference="79" description="Cylinder mass centre's distance from the universal joint, leg 6" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="I_cylinder_1" valueReference="80" description="Cylinder transverse inertia about its mass centre, leg 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="I_cylinder_2" valueReference="81" description="Cylinder transverse inertia about its mass centre, leg 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="I_cylinder_3" valueReference="82" description="Cylinder transverse inertia about its mass centre, leg 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="I_cylinder_4" valueReference="83" description="Cylinder transverse inertia about its mass centre, leg 4" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="I_cylinder_5" valueReference="84" description="Cylinder transverse inertia about its mass centre, leg 5" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="I_cylinder_6" valueReference="85" description="Cylinder transverse inertia about its mass centre, leg 6" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.03"/>
    <Float64 name="m_piston_1" valueReference="86" description="Piston mass, leg 1" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="m_piston_2" valueReference="87" description="Piston mass, leg 2" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="m_piston_3" valueReference="88" description="Piston mass, leg 3" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="m_piston_4" valueReference="89" description="Piston mass, leg 4" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="m_piston_5" valueReference="90" description="Piston mass, leg 5" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="m_piston_6" valueReference="91" description="Piston mass, leg 6" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="1"/>
    <Float64 name="e_piston_1" valueReference="92" description="Piston mass centre's distance from the spherical joint, leg 1" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_piston_2" valueReference="93" description="Piston mass centre's distance from the spherical joint, leg 2" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_piston_3" valueReference="94" description="Piston mass centre's distance from the spherical joint, leg 3" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_piston_4" valueReference="95" description="Piston mass centre's distance from the spherical joint, leg 4" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_piston_5" valueReference="96" description="Piston mass centre's distance from the spherical joint, leg 5" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="e_piston_6" valueReference="97" description="Piston mass centre's distance from the spherical joint, leg 6" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="10" start="0.15"/>
    <Float64 name="I_piston_1" valueReference="98" description="Piston transverse inertia about its mass centre, leg 1" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="I_piston_2" valueReference="99" description="Piston transverse inertia about its mass centre, leg 2" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="I_piston_3" valueReference="100" description="Piston transverse inertia about its mass centre, leg 3" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="I_piston_4" valueReference="101" description="Piston transverse inertia about its mass centre, leg 4" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="I_piston_5" valueReference="102" description="Piston transverse inertia about its mass centre, leg 5" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="I_piston_6" valueReference="103" description="Piston transverse inertia about its mass centre, leg 6" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" max="1000" start="0.0075"/>
    <Float64 name="m_act_1" valueReference="104" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 1" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="19.73920880217872"/>
    <Float64 name="m_act_2" valueReference="105" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 2" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="21.318345506353015"/>
    <Float64 name="m_act_3" valueReference="106" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 3" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="18.16007209800442"/>
    <Float64 name="m_act_4" valueReference="107" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 4" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="20.528777154265864"/>
    <Float64 name="m_act_5" valueReference="108" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 5" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="18.949640450091568"/>
    <Float64 name="m_act_6" valueReference="109" description="Reflected actuator inertia as a mass on the leg length, J (2 pi / lead)^2, leg 6" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" max="1000" start="22.107913858440163"/>
    <Float64 name="g_x" valueReference="110" description="Gravity in the base frame, x" causality="parameter" variability="fixed" initial="exact" unit="m/s2" displayUnit="mm/s2" min="-100" max="100" start="0"/>
    <Float64 name="g_y" valueReference="111" description="Gravity in the base frame, y" causality="parameter" variability="fixed" initial="exact" unit="m/s2" displayUnit="mm/s2" min="-100" max="100" start="0"/>
    <Float64 name="g_z" valueReference="112" description="Gravity in the base frame, z" causality="parameter" variability="fixed" initial="exact" unit="m/s2" displayUnit="mm/s2" min="-100" max="100" start="-9.80665"/>
    <Float64 name="f_max_1" valueReference="113" description="Actuator force limit (saturation), leg 1" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="f_max_2" valueReference="114" description="Actuator force limit (saturation), leg 2" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="f_max_3" valueReference="115" description="Actuator force limit (saturation), leg 3" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="f_max_4" valueReference="116" description="Actuator force limit (saturation), leg 4" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="f_max_5" valueReference="117" description="Actuator force limit (saturation), leg 5" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="f_max_6" valueReference="118" description="Actuator force limit (saturation), leg 6" causality="parameter" variability="fixed" initial="exact" unit="N" min="0.001" max="1000000" start="2000"/>
    <Float64 name="Fc_1" valueReference="119" description="Coulomb friction level, leg 1" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="20"/>
    <Float64 name="Fc_2" valueReference="120" description="Coulomb friction level, leg 2" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="24"/>
    <Float64 name="Fc_3" valueReference="121" description="Coulomb friction level, leg 3" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="28"/>
    <Float64 name="Fc_4" valueReference="122" description="Coulomb friction level, leg 4" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="22"/>
    <Float64 name="Fc_5" valueReference="123" description="Coulomb friction level, leg 5" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="26"/>
    <Float64 name="Fc_6" valueReference="124" description="Coulomb friction level, leg 6" causality="parameter" variability="fixed" initial="exact" unit="N" min="0" max="100000" start="30"/>
    <Float64 name="b_1" valueReference="125" description="Viscous friction coefficient, leg 1" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="60"/>
    <Float64 name="b_2" valueReference="126" description="Viscous friction coefficient, leg 2" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="70"/>
    <Float64 name="b_3" valueReference="127" description="Viscous friction coefficient, leg 3" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="80"/>
    <Float64 name="b_4" valueReference="128" description="Viscous friction coefficient, leg 4" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="65"/>
    <Float64 name="b_5" valueReference="129" description="Viscous friction coefficient, leg 5" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="75"/>
    <Float64 name="b_6" valueReference="130" description="Viscous friction coefficient, leg 6" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0" max="1000000" start="85"/>
    <Float64 name="v_s" valueReference="131" description="Coulomb smoothing speed in Fc tanh(l' / v_s)" causality="parameter" variability="fixed" initial="exact" unit="m/s" displayUnit="mm/s" min="0.000001" max="1" start="0.001"/>
    <Float64 name="enc_res" valueReference="132" description="Encoder resolution per count (0 = exact measurement)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0" max="0.001" start="0.0000000762939453125"/>
    <Int32 name="vel_mode" valueReference="133" description="Measured velocity: 0 = true velocity, 1 = differenced encoder positions over the communication step" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1"/>
    <Boolean name="load_enabled" valueReference="134" description="Whether the load pulse acts" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="load_force_x" valueReference="135" description="Load force on the platform at its mass centre, base frame, x" causality="parameter" variability="fixed" initial="exact" unit="N" min="-1000000" max="1000000" start="0"/>
    <Float64 name="load_force_y" valueReference="136" description="Load force on the platform at its mass centre, base frame, y" causality="parameter" variability="fixed" initial="exact" unit="N" min="-1000000" max="1000000" start="0"/>
    <Float64 name="load_force_z" valueReference="137" description="Load force on the platform at its mass centre, base frame, z" causality="parameter" variability="fixed" initial="exact" unit="N" min="-1000000" max="1000000" start="-100"/>
    <Float64 name="load_torque_x" valueReference="138" description="Load torque on the platform, base frame, x" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="load_torque_y" valueReference="139" description="Load torque on the platform, base frame, y" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-1000000" max="1000000" start="5"/>
    <Float64 name="load_torque_z" valueReference="140" description="Load torque on the platform, base frame, z" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="load_start" valueReference="141" description="Load pulse start" causality="parameter" variability="fixed" initial="exact" unit="s" min="-1000000000" max="1000000000" start="0.5"/>
    <Float64 name="load_duration" valueReference="142" description="Load pulse duration (&lt;= 0: a step that never ends)" causality="parameter" variability="fixed" initial="exact" unit="s" min="-1000000000" max="1000000000" start="0.1"/>
    <Float64 name="p0_x" valueReference="143" description="Initial position of the platform's mass centre (at rest), x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="p0_y" valueReference="144" description="Initial position of the platform's mass centre (at rest), y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="p0_z" valueReference="145" description="Initial position of the platform's mass centre (at rest), z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.5953999665613556"/>
    <Float64 name="rot0_x" valueReference="146" description="Initial orientation (rotation vector: axis times angle, base frame)_x" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rot0_y" valueReference="147" description="Initial orientation (rotation vector: axis times angle, base frame)_y" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rot0_z" valueReference="148" description="Initial orientation (rotation vector: axis times angle, base frame)_z" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="h_int" valueReference="149" description="RK4 substep (communication steps are split into substeps)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.000001" max="0.01" start="0.0001"/>
    <Float64 name="der(quat_w)" valueReference="150" description="quaternion rate, scalar part (Model Exchange)" causality="local" variability="continuous" unit="1/s" derivative="8"/>
    <Float64 name="der(quat_x)" valueReference="151" description="quaternion rate, x part (Model Exchange)" causality="local" variability="continuous" unit="1/s" derivative="9"/>
    <Float64 name="der(quat_y)" valueReference="152" description="quaternion rate, y part (Model Exchange)" causality="local" variability="continuous" unit="1/s" derivative="10"/>
    <Float64 name="der(quat_z)" valueReference="153" description="quaternion rate, z part (Model Exchange)" causality="local" variability="continuous" unit="1/s" derivative="11"/>
    <Float64 name="der(vx)" valueReference="154" description="platform acceleration x (Model Exchange)" causality="local" variability="continuous" unit="m/s2" derivative="12"/>
    <Float64 name="der(vy)" valueReference="155" description="platform acceleration y (Model Exchange)" causality="local" variability="continuous" unit="m/s2" derivative="13"/>
    <Float64 name="der(vz)" valueReference="156" description="platform acceleration z (Model Exchange)" causality="local" variability="continuous" unit="m/s2" derivative="14"/>
    <Float64 name="der(wx)" valueReference="157" description="platform angular acceleration x (Model Exchange)" causality="local" variability="continuous" unit="rad/s2" derivative="15"/>
    <Float64 name="der(wy)" valueReference="158" description="platform angular acceleration y (Model Exchange)" causality="local" variability="continuous" unit="rad/s2" derivative="16"/>
    <Float64 name="der(wz)" valueReference="159" description="platform angular acceleration z (Model Exchange)" causality="local" variability="continuous" unit="rad/s2" derivative="17"/>
    <Float64 name="time" valueReference="160" description="simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <Output valueReference="3" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <Output valueReference="4" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <Output valueReference="5" dependencies="5"/>
    <Output valueReference="6" dependencies="6"/>
    <Output valueReference="7" dependencies="7"/>
    <Output valueReference="8" dependencies="8"/>
    <Output valueReference="9" dependencies="9"/>
    <Output valueReference="10" dependencies="10"/>
    <Output valueReference="11" dependencies="11"/>
    <Output valueReference="12" dependencies="12"/>
    <Output valueReference="13" dependencies="13"/>
    <Output valueReference="14" dependencies="14"/>
    <Output valueReference="15" dependencies="15"/>
    <Output valueReference="16" dependencies="16"/>
    <Output valueReference="17" dependencies="17"/>
    <Output valueReference="18" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <Output valueReference="19" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="12" dependencies="12"/>
    <ContinuousStateDerivative valueReference="13" dependencies="13"/>
    <ContinuousStateDerivative valueReference="14" dependencies="14"/>
    <ContinuousStateDerivative valueReference="150" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="151" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="152" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="153" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="154" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="155" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="156" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="157" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="158" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <ContinuousStateDerivative valueReference="159" dependencies="1 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
    <InitialUnknown valueReference="2" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="5" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="6" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="7" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="8" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="9" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="10" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="11" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="18" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="19" dependencies="20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="150" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="151" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="152" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="153" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="154" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="155" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="156" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="157" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="158" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
    <InitialUnknown valueReference="159" dependencies="1 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149"/>
  </ModelStructure>
</fmiModelDescription>
