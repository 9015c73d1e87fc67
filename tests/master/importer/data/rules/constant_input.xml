<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | u | a constant cannot be a parameter or an input | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="constant"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
