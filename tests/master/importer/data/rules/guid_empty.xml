<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 3 | fmiModelDescription | guid is empty | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
