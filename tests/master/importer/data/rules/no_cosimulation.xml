<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 3 | fmiModelDescription | no <CoSimulation> element | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <ModelExchange modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
