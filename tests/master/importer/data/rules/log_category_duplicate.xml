<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 7 | LogCategories/Category 'logAll' | duplicate log category | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logAll"/>
  </LogCategories>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
