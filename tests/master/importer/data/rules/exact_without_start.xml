<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | z | start value required (initial=exact) | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="z" valueReference="1" initial="exact"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
