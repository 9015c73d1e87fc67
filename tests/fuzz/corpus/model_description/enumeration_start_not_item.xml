<?xml version="1.0" encoding="UTF-8"?>
<!-- expect: 13 | mode | start=7 is not an Item value of 'Mode' | valid -->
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
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="7"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
  </ModelStructure>
</fmiModelDescription>
