<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: massless spring-damper between two points on a line (no state, direct feedthrough).
     F1 = k (x2 - x1 - L0) + c (v2 - v1) acts on point 1, F2 = -F1 on point 2. -->
<fmiModelDescription fmiVersion="2.0" modelName="spring" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0002}"
    description="Spring-damper coupling two positions (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_spring" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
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
    <!-- 1 --><ScalarVariable name="k" valueReference="0" causality="parameter" variability="fixed" description="stiffness">
      <Real unit="N/m" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="c" valueReference="1" causality="parameter" variability="fixed" description="damping">
      <Real unit="N.s/m" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="L0" valueReference="2" causality="parameter" variability="fixed" description="unstretched length">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x1" valueReference="3" causality="input" variability="continuous" description="position of point 1">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="x2" valueReference="4" causality="input" variability="continuous" description="position of point 2">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="v1" valueReference="5" causality="input" variability="continuous" description="velocity of point 1">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="v2" valueReference="6" causality="input" variability="continuous" description="velocity of point 2">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="F1" valueReference="7" causality="output" variability="continuous" initial="calculated" description="force on point 1">
      <Real unit="N"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="F2" valueReference="8" causality="output" variability="continuous" initial="calculated" description="force on point 2">
      <Real unit="N"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="4 5 6 7" dependenciesKind="constant constant constant constant"/>
      <Unknown index="9" dependencies="4 5 6 7" dependenciesKind="constant constant constant constant"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
