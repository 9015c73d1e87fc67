<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 5 | DefaultExperiment | is not after startTime | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <DefaultExperiment startTime="2" stopTime="1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
