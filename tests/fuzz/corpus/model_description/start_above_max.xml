<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | p | start=5 is above max=2 | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="p" valueReference="1" causality="parameter" variability="fixed"><Real start="5" max="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
