<?xml version="1.0" encoding="UTF-8"?>
<!-- Test fixture: a minimal stand-in for the PrrPlant modelDescription (SSP validation tests). -->
<fmiModelDescription fmiVersion="2.0" modelName="PrrPlant" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="PrrPlant"/>
  <ModelVariables>
    <ScalarVariable name="tau_1" valueReference="0" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="1" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="2" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_1" valueReference="3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_2" valueReference="4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_3" valueReference="5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_1" valueReference="6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_2" valueReference="7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_3" valueReference="8" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="m_platform" valueReference="9" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="friction" valueReference="10" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="substeps" valueReference="11" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="energy" valueReference="12" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mass_total" valueReference="13" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="14" causality="parameter" variability="fixed" initial="exact">
      <String start="prr"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
