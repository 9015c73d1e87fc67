<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 6 | x | declaredType 'Position' is not defined | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real declaredType="Position"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
