<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="IntegratorNoDeps"
  guid="{5a0c2f7e-9d41-4c61-b3f2-1e7d0a9c4b58}"
  description="Integrator.fmu as a third-party tool may export it: the same binary (Passthrough's C source with -DINTEGRATOR), but its ModelStructure declares no dependencies and no InitialUnknowns (FMI 2.0: every output may depend on every input)"
  generationTool="hand-written C (tests/c-fmu)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Integrator"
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
    <ScalarVariable name="y_1" valueReference="3" description="x_1, the integral of gain * u_1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="y_2" valueReference="4" description="x_2, the integral of gain * u_2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="y_3" valueReference="5" description="x_3, the integral of gain * u_3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gain" valueReference="6" description="gain from u_i to y_i" causality="parameter" variability="tunable" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
