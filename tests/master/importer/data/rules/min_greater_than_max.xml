<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | y | min=3 is greater than max=1 | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="1"><Real min="3" max="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
