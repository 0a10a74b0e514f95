<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HexapodTrajectory" guid="{3740bebd-d326-5f9e-3503-f5f5cc985c1d}" description="A circle with heave, tilt and yaw of the Stewart-Gough platform (smooth start and stop, continuous acceleration) as the six leg references q_ref = l(X), v_ref = J t, a_ref = l'' (analytic); holds the start pose at rest before and after the motion" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2 (Rust) 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HexapodTrajectory" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="HexapodTrajectory" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="Hz">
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
    <ScalarVariable name="q_ref_1" valueReference="0" description="desired length of leg 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_2" valueReference="1" description="desired length of leg 2" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_3" valueReference="2" description="desired length of leg 3" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_4" valueReference="3" description="desired length of leg 4" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_5" valueReference="4" description="desired length of leg 5" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_6" valueReference="5" description="desired length of leg 6" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_1" valueReference="6" description="desired velocity of leg 1" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_2" valueReference="7" description="desired velocity of leg 2" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_3" valueReference="8" description="desired velocity of leg 3" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_4" valueReference="9" description="desired velocity of leg 4" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_5" valueReference="10" description="desired velocity of leg 5" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_6" valueReference="11" description="desired velocity of leg 6" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_1" valueReference="12" description="desired acceleration of leg 1" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_2" valueReference="13" description="desired acceleration of leg 2" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_3" valueReference="14" description="desired acceleration of leg 3" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_4" valueReference="15" description="desired acceleration of leg 4" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_5" valueReference="16" description="desired acceleration of leg 5" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_6" valueReference="17" description="desired acceleration of leg 6" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref" valueReference="18" description="desired platform position x, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="y_ref" valueReference="19" description="desired platform position y, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="20" description="desired platform position z, base frame" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="quat_w_ref" valueReference="21" description="desired platform orientation, unit quaternion, scalar part" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quat_x_ref" valueReference="22" description="desired platform orientation, unit quaternion, x part" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quat_y_ref" valueReference="23" description="desired platform orientation, unit quaternion, y part" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="quat_z_ref" valueReference="24" description="desired platform orientation, unit quaternion, z part" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="a_1_x" valueReference="25" description="Universal-joint centre a_i in the base frame, leg 1, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.30540010175542026"/>
    </ScalarVariable>
    <ScalarVariable name="a_1_y" valueReference="26" description="Universal-joint centre a_i in the base frame, leg 1, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11115654658084234"/>
    </ScalarVariable>
    <ScalarVariable name="a_1_z" valueReference="27" description="Universal-joint centre a_i in the base frame, leg 1, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_x" valueReference="28" description="Universal-joint centre a_i in the base frame, leg 2, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.30540010175542026"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_y" valueReference="29" description="Universal-joint centre a_i in the base frame, leg 2, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.11115654658084234"/>
    </ScalarVariable>
    <ScalarVariable name="a_2_z" valueReference="30" description="Universal-joint centre a_i in the base frame, leg 2, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_x" valueReference="31" description="Universal-joint centre a_i in the base frame, leg 3, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.05643565774175235"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_y" valueReference="32" description="Universal-joint centre a_i in the base frame, leg 3, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.3200625197289676"/>
    </ScalarVariable>
    <ScalarVariable name="a_3_z" valueReference="33" description="Universal-joint centre a_i in the base frame, leg 3, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_x" valueReference="34" description="Universal-joint centre a_i in the base frame, leg 4, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.24896444401366782"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_y" valueReference="35" description="Universal-joint centre a_i in the base frame, leg 4, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.20890597314812534"/>
    </ScalarVariable>
    <ScalarVariable name="a_4_z" valueReference="36" description="Universal-joint centre a_i in the base frame, leg 4, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_x" valueReference="37" description="Universal-joint centre a_i in the base frame, leg 5, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.24896444401366785"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_y" valueReference="38" description="Universal-joint centre a_i in the base frame, leg 5, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.20890597314812526"/>
    </ScalarVariable>
    <ScalarVariable name="a_5_z" valueReference="39" description="Universal-joint centre a_i in the base frame, leg 5, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_x" valueReference="40" description="Universal-joint centre a_i in the base frame, leg 6, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.05643565774175236"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_y" valueReference="41" description="Universal-joint centre a_i in the base frame, leg 6, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.3200625197289676"/>
    </ScalarVariable>
    <ScalarVariable name="a_6_z" valueReference="42" description="Universal-joint centre a_i in the base frame, leg 6, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_x" valueReference="43" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0921596671012655"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_y" valueReference="44" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.08444877595195753"/>
    </ScalarVariable>
    <ScalarVariable name="b_1_z" valueReference="45" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_x" valueReference="46" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0921596671012655"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_y" valueReference="47" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.08444877595195753"/>
    </ScalarVariable>
    <ScalarVariable name="b_2_z" valueReference="48" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_x" valueReference="49" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.027054951742262863"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_y" valueReference="50" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.12203700088999167"/>
    </ScalarVariable>
    <ScalarVariable name="b_3_z" valueReference="51" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_x" valueReference="52" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11921461884352835"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_y" valueReference="53" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.03758822493803417"/>
    </ScalarVariable>
    <ScalarVariable name="b_4_z" valueReference="54" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_x" valueReference="55" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.11921461884352837"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_y" valueReference="56" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03758822493803413"/>
    </ScalarVariable>
    <ScalarVariable name="b_5_z" valueReference="57" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_x" valueReference="58" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.027054951742262807"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_y" valueReference="59" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.12203700088999168"/>
    </ScalarVariable>
    <ScalarVariable name="b_6_z" valueReference="60" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="-0.03"/>
    </ScalarVariable>
    <ScalarVariable name="l_min" valueReference="61" description="Shortest leg length (joint centre to joint centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="20.0" start="0.48"/>
    </ScalarVariable>
    <ScalarVariable name="l_max" valueReference="62" description="Longest leg length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="20.0" start="0.72"/>
    </ScalarVariable>
    <ScalarVariable name="max_tilt" valueReference="63" description="Workspace: largest tilt of the platform normal from the base normal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="1.5" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="max_yaw" valueReference="64" description="Workspace: largest rotation about the platform normal (swing-twist)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="3.141592653589793" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="max_condition" valueReference="65" description="Workspace: largest condition number of the leg Jacobian, angular columns divided by the platform radius" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0_x" valueReference="66" description="Start (and end) position of the platform's mass centre, x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0_y" valueReference="67" description="Start (and end) position of the platform's mass centre, y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p0_z" valueReference="68" description="Start (and end) position of the platform's mass centre, z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="0.5953999665613556"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_x" valueReference="69" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_y" valueReference="70" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rot0_z" valueReference="71" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="72" description="Circle radius r: x = r (cos theta - 1), y = r sin theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="heave" valueReference="73" description="Heave amplitude h: z = h sin 2 theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="tilt" valueReference="74" description="Tilt amplitude tau: roll = tau sin theta, pitch = tau (cos theta - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.0" max="1.0" start="0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="75" description="Yaw amplitude psi: yaw = psi sin theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.0" max="1.0" start="0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="frequency" valueReference="76" description="Turns per second at cruise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="10.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="turns" valueReference="77" description="Number of full turns" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ramp" valueReference="78" description="Duration of the smooth start and of the smooth stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1000.0" start="0.25"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="2" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="3" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="4" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="5" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="6" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="7" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="8" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="9" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="10" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="11" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="12" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="13" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="14" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="15" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="16" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="17" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="18" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="19" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="20" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="21" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="22" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="23" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="24" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
      <Unknown index="25" dependencies="26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
