<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexapodTrajectory" instantiationToken="{54fa78e0-4171-a41f-748a-41fead3bca20}" description="A circle with heave, tilt and yaw of the Stewart-Gough platform (smooth start and stop, continuous acceleration) as the six leg references q_ref = l(X), v_ref = J t, a_ref = l'' (analytic); holds the start pose at rest before and after the motion" author="syncfmu developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi3 (Rust) 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HexapodTrajectory" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HexapodTrajectory" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" hasEventMode="false" canReturnEarlyAfterIntermediateUpdate="false" providesIntermediateUpdate="false"/>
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
    <Unit name="Hz">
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
    <Float64 name="q_ref" valueReference="1" description="desired length of leg i" causality="output" variability="continuous" unit="m" displayUnit="mm">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="v_ref" valueReference="2" description="desired velocity of leg i" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="a_ref" valueReference="3" description="desired acceleration of leg i" causality="output" variability="continuous" unit="m/s2">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="x_ref" valueReference="4" description="desired platform position x, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="y_ref" valueReference="5" description="desired platform position y, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="z_ref" valueReference="6" description="desired platform position z, base frame" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="quat_w_ref" valueReference="7" description="desired platform orientation, unit quaternion, scalar part" causality="output" variability="continuous"/>
    <Float64 name="quat_x_ref" valueReference="8" description="desired platform orientation, unit quaternion, x part" causality="output" variability="continuous"/>
    <Float64 name="quat_y_ref" valueReference="9" description="desired platform orientation, unit quaternion, y part" causality="output" variability="continuous"/>
    <Float64 name="quat_z_ref" valueReference="10" description="desired platform orientation, unit quaternion, z part" causality="output" variability="continuous"/>
    <Float64 name="a_1_x" valueReference="11" description="Universal-joint centre a_i in the base frame, leg 1, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.30540010175542026"/>
    <Float64 name="a_1_y" valueReference="12" description="Universal-joint centre a_i in the base frame, leg 1, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11115654658084234"/>
    <Float64 name="a_1_z" valueReference="13" description="Universal-joint centre a_i in the base frame, leg 1, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_2_x" valueReference="14" description="Universal-joint centre a_i in the base frame, leg 2, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.30540010175542026"/>
    <Float64 name="a_2_y" valueReference="15" description="Universal-joint centre a_i in the base frame, leg 2, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.11115654658084234"/>
    <Float64 name="a_2_z" valueReference="16" description="Universal-joint centre a_i in the base frame, leg 2, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_3_x" valueReference="17" description="Universal-joint centre a_i in the base frame, leg 3, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.05643565774175235"/>
    <Float64 name="a_3_y" valueReference="18" description="Universal-joint centre a_i in the base frame, leg 3, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.3200625197289676"/>
    <Float64 name="a_3_z" valueReference="19" description="Universal-joint centre a_i in the base frame, leg 3, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_4_x" valueReference="20" description="Universal-joint centre a_i in the base frame, leg 4, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.24896444401366782"/>
    <Float64 name="a_4_y" valueReference="21" description="Universal-joint centre a_i in the base frame, leg 4, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.20890597314812534"/>
    <Float64 name="a_4_z" valueReference="22" description="Universal-joint centre a_i in the base frame, leg 4, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_5_x" valueReference="23" description="Universal-joint centre a_i in the base frame, leg 5, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.24896444401366785"/>
    <Float64 name="a_5_y" valueReference="24" description="Universal-joint centre a_i in the base frame, leg 5, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.20890597314812526"/>
    <Float64 name="a_5_z" valueReference="25" description="Universal-joint centre a_i in the base frame, leg 5, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="a_6_x" valueReference="26" description="Universal-joint centre a_i in the base frame, leg 6, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.05643565774175236"/>
    <Float64 name="a_6_y" valueReference="27" description="Universal-joint centre a_i in the base frame, leg 6, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.3200625197289676"/>
    <Float64 name="a_6_z" valueReference="28" description="Universal-joint centre a_i in the base frame, leg 6, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="b_1_x" valueReference="29" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.0921596671012655"/>
    <Float64 name="b_1_y" valueReference="30" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.08444877595195753"/>
    <Float64 name="b_1_z" valueReference="31" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 1, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_2_x" valueReference="32" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.0921596671012655"/>
    <Float64 name="b_2_y" valueReference="33" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.08444877595195753"/>
    <Float64 name="b_2_z" valueReference="34" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 2, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_3_x" valueReference="35" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.027054951742262863"/>
    <Float64 name="b_3_y" valueReference="36" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.12203700088999167"/>
    <Float64 name="b_3_z" valueReference="37" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 3, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_4_x" valueReference="38" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11921461884352835"/>
    <Float64 name="b_4_y" valueReference="39" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.03758822493803417"/>
    <Float64 name="b_4_z" valueReference="40" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 4, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_5_x" valueReference="41" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.11921461884352837"/>
    <Float64 name="b_5_y" valueReference="42" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03758822493803413"/>
    <Float64 name="b_5_z" valueReference="43" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 5, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="b_6_x" valueReference="44" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.027054951742262807"/>
    <Float64 name="b_6_y" valueReference="45" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.12203700088999168"/>
    <Float64 name="b_6_z" valueReference="46" description="Spherical-joint centre b_i in the platform frame (origin at the platform's mass centre), leg 6, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="-0.03"/>
    <Float64 name="l_min" valueReference="47" description="Shortest leg length (joint centre to joint centre)" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0.001" max="20" start="0.48"/>
    <Float64 name="l_max" valueReference="48" description="Longest leg length" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="0.001" max="20" start="0.72"/>
    <Float64 name="max_tilt" valueReference="49" description="Workspace: largest tilt of the platform normal from the base normal" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="1.5" start="0.3490658503988659"/>
    <Float64 name="max_yaw" valueReference="50" description="Workspace: largest rotation about the platform normal (swing-twist)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="3.141592653589793" start="0.5235987755982988"/>
    <Float64 name="max_condition" valueReference="51" description="Workspace: largest condition number of the leg Jacobian, angular columns divided by the platform radius" causality="parameter" variability="fixed" initial="exact" min="1" max="1000000" start="20"/>
    <Float64 name="p0_x" valueReference="52" description="Start (and end) position of the platform's mass centre, x" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="p0_y" valueReference="53" description="Start (and end) position of the platform's mass centre, y" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0"/>
    <Float64 name="p0_z" valueReference="54" description="Start (and end) position of the platform's mass centre, z" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-10" max="10" start="0.5953999665613556"/>
    <Float64 name="rot0_x" valueReference="55" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_x" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rot0_y" valueReference="56" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_y" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="rot0_z" valueReference="57" description="Start (and end) orientation (rotation vector: axis times angle, base frame)_z" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    <Float64 name="radius" valueReference="58" description="Circle radius r: x = r (cos theta - 1), y = r sin theta" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-1" max="1" start="0.05"/>
    <Float64 name="heave" valueReference="59" description="Heave amplitude h: z = h sin 2 theta" causality="parameter" variability="fixed" initial="exact" unit="m" displayUnit="mm" min="-1" max="1" start="0.02"/>
    <Float64 name="tilt" valueReference="60" description="Tilt amplitude tau: roll = tau sin theta, pitch = tau (cos theta - 1)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1" max="1" start="0.06981317007977318"/>
    <Float64 name="yaw" valueReference="61" description="Yaw amplitude psi: yaw = psi sin theta" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="-1" max="1" start="0.08726646259971647"/>
    <Float64 name="frequency" valueReference="62" description="Turns per second at cruise" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.001" max="10" start="1"/>
    <Int32 name="turns" valueReference="63" description="Number of full turns" causality="parameter" variability="fixed" initial="exact" min="1" max="1000" start="1"/>
    <Float64 name="ramp" valueReference="64" description="Duration of the smooth start and of the smooth stop" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.001" max="1000" start="0.25"/>
    <Float64 name="time" valueReference="65" description="simulation time" causality="independent" variability="continuous" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="2" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="3" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="4" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="5" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="6" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="7" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="8" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="9" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
    <InitialUnknown valueReference="10" dependencies="11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
  </ModelStructure>
</fmiModelDescription>
