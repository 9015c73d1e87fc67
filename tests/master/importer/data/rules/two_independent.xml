<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 7 | t2 | only one is allowed | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="t1" valueReference="1" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="t2" valueReference="2" causality="independent"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
