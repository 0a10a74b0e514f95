<?xml version="1.0" encoding="UTF-8"?>
<!-- The master's FMI 3.0 test double (gain3.c): y = k u on arrays of size n. -->
<fmiModelDescription fmiVersion="3.0" modelName="Gain3" instantiationToken="{6c1c7e0e-3f0b-4d39-9a57-0f3b1d3c0003}"
  description="FMI 3.0 test FMU of the cosim master: y[n] = k u[n], x += h sum(u); ends, fails or returns early on request">
  <CoSimulation modelIdentifier="Gain3" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <!-- max 16 declared, but the FMU itself refuses n > 8: the test of the FMU's own message. -->
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2" min="1" max="16"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="tunable" start="2"/>
    <Float64 name="u" valueReference="3" causality="input" start="1 2"><Dimension valueReference="1"/></Float64>
    <Float64 name="y" valueReference="4" causality="output"><Dimension valueReference="1"/></Float64>
    <Float64 name="x" valueReference="5" causality="output" variability="continuous" initial="exact" start="0"/>
    <Float64 name="stop_at" valueReference="6" causality="parameter" variability="fixed" start="1e300"/>
    <Boolean name="early" valueReference="7" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="steps" valueReference="8" causality="output" variability="discrete" initial="exact" start="0"/>
    <Float64 name="fail_at" valueReference="9" causality="parameter" variability="fixed" start="1e300"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="3 2"/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
