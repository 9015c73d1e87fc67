<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 7 | b | only one variable of an alias set may have start | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="1" initial="exact"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1" initial="exact"><Real start="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
