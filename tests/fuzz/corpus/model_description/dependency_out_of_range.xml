<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 11 | ModelStructure/Outputs | dependency 9 is out of range | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="y" valueReference="1" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="u" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="2 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
