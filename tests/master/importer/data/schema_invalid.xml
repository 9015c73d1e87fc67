<?xml version="1.0" encoding="UTF-8"?>
<!-- Well-formed but not valid against the FMI 2.0 schema: line 7 misses the required
     valueReference, line 9 has an unknown causality. -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000002}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="a"><Real/></ScalarVariable>
    <ScalarVariable name="b" valueReference="2"><Real/></ScalarVariable>
    <ScalarVariable name="c" valueReference="3" causality="sensor"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
