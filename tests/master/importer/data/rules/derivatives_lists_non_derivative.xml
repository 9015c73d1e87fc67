<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 11 | ModelStructure/Derivatives | has no derivative attribute | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="l" valueReference="2"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Derivatives>
      <Unknown index="2"/>
    </Derivatives>
  </ModelStructure>
</fmiModelDescription>
