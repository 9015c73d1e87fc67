<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 7 | y | aliases a constant | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="c" valueReference="1" variability="constant"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
