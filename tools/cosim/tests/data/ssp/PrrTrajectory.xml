<?xml version="1.0" encoding="UTF-8"?>
<!-- Test fixture: a minimal stand-in for the PrrTrajectory modelDescription (SSP validation tests). -->
<fmiModelDescription fmiVersion="2.0" modelName="PrrTrajectory" guid="{00000000-0000-0000-0000-000000000002}">
  <CoSimulation modelIdentifier="PrrTrajectory"/>
  <ModelVariables>
    <ScalarVariable name="q_ref_1" valueReference="0" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_2" valueReference="1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_ref_3" valueReference="2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_1" valueReference="3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_2" valueReference="4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_ref_3" valueReference="5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_1" valueReference="6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_2" valueReference="7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_ref_3" valueReference="8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="period" valueReference="9" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.1" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="cycles" valueReference="10" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="segment" valueReference="11" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="ready" valueReference="12" causality="output" variability="discrete">
      <Boolean/>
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
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
