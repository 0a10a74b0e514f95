<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Passthrough"
  guid="{8c4e810f-3df3-4a00-8276-176fa3c9f003}"
  description="y_i = gain * u_i (direct feedthrough); a hand-written C FMU for the master's import tests"
  generationTool="hand-written C (tests/c-fmu)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Passthrough"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents" description="Events: initialization, steps"/>
    <Category name="logStatusDiscard" description="Functions that return fmi2Discard"/>
    <Category name="logStatusError" description="Functions that return fmi2Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u_1" valueReference="0" description="input 1" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u_2" valueReference="1" description="input 2" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u_3" valueReference="2" description="input 3" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="y_1" valueReference="3" description="gain * u_1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="y_2" valueReference="4" description="gain * u_2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="y_3" valueReference="5" description="gain * u_3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gain" valueReference="6" description="gain from u_i to y_i" causality="parameter" variability="tunable" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="3" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="1 7" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies="2 7" dependenciesKind="dependent dependent"/>
      <Unknown index="6" dependencies="3 7" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
