<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | n | start="1.5" is not a valid Integer | invalid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="n" valueReference="1" causality="parameter" variability="fixed"><Integer start="1.5"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
