<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | time | independent variable must not have a start | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="1" causality="independent"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
