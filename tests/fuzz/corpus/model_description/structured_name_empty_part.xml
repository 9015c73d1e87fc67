<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | a..b | not a structured name | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="a..b" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
