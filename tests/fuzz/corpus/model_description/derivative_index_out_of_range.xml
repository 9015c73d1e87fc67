<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 7 | der(x) | derivative="9" is not a ModelVariables index | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2"><Real derivative="9"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Derivatives>
      <Unknown index="2"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
