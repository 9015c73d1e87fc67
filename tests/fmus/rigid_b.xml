<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: a body of mass m2 rigidly attached to rigid_a's mass (same x, v, a), with a spring
     k2 and a damper c2 to ground. It has no state: the force it exerts on rigid_a is
     F = -(m2 a + c2 v + k2 x) (direct feedthrough). -->
<fmiModelDescription fmiVersion="2.0" modelName="rigid_b" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0012}"
    description="Rigidly attached mass: interface force from the acceleration (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_rigid_b" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="m2" valueReference="0" causality="parameter" variability="fixed" description="attached mass">
      <Real unit="kg" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="k2" valueReference="1" causality="parameter" variability="fixed" description="spring to ground">
      <Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="c2" valueReference="2" causality="parameter" variability="fixed" description="damper to ground">
      <Real unit="N.s/m" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x" valueReference="3" causality="input" variability="continuous" description="position of the attachment">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="v" valueReference="4" causality="input" variability="continuous" description="velocity">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="a" valueReference="5" causality="input" variability="continuous" description="acceleration">
      <Real unit="m/s2" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="F" valueReference="6" causality="output" variability="continuous" initial="calculated" description="force on the carrying body">
      <Real unit="N"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="4 5 6" dependenciesKind="constant constant constant"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7" dependencies="1 2 3 4 5 6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
