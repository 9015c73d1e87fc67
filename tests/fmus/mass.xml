<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: point mass m on a line, external force F, optional spring k0 and damper c0 to
     ground. Integrated with RK4 (n_sub sub-steps per communication step), F held constant. -->
<fmiModelDescription fmiVersion="2.0" modelName="mass" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0001}"
    description="Point mass with force input (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_mass" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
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
    <!-- 1 --><ScalarVariable name="m" valueReference="0" causality="parameter" variability="fixed" description="mass">
      <Real unit="kg" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="k0" valueReference="1" causality="parameter" variability="fixed" description="stiffness of the spring to ground">
      <Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="c0" valueReference="2" causality="parameter" variability="fixed" description="damping to ground">
      <Real unit="N.s/m" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="x0" valueReference="3" causality="parameter" variability="fixed" description="initial position">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="v0" valueReference="4" causality="parameter" variability="fixed" description="initial velocity">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="n_sub" valueReference="5" causality="parameter" variability="fixed" description="RK4 sub-steps per communication step">
      <Integer start="20"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="F" valueReference="6" causality="input" variability="continuous" description="external force">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="x" valueReference="7" causality="output" variability="continuous" initial="calculated" description="position">
      <Real unit="m"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="v" valueReference="8" causality="output" variability="continuous" initial="calculated" description="velocity">
      <Real unit="m/s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="4"/>
      <Unknown index="9" dependencies="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
