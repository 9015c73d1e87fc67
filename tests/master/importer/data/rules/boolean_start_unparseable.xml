<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | flag | not a Boolean | invalid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="flag" valueReference="1" causality="parameter" variability="fixed"><Boolean start="yes"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
