<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 13 | n | is a Real type but the variable is Integer | valid -->
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{00000000-0000-0000-0000-000000000001}">
  <CoSimulation modelIdentifier="t"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="free" value="1"/><Item name="clamped" value="2"/></Enumeration></SimpleType>
    <SimpleType name="Length"><Real unit="m"/></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="n" valueReference="1"><Integer declaredType="Length"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
