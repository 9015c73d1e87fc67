<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | c | start value required (a constant) | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="c" valueReference="1" causality="output" variability="constant"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
