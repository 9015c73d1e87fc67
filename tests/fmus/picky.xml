<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: y' = u integrated exactly (u held over a step); doStep answers fmi2Discard for any
     step longer than h_max, so the master must restore and retry with smaller steps. -->
<fmiModelDescription fmiVersion="2.0" modelName="picky" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0013}"
    description="Integrator refusing steps longer than h_max (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_picky" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="h_max" valueReference="0" causality="parameter" variability="fixed" description="longest step accepted">
      <Real unit="s" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="rate">
      <Real start="1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated" description="integral of u">
      <Real/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="steps" valueReference="3" causality="output" variability="discrete" initial="calculated" description="steps completed">
      <Integer/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="discards" valueReference="4" causality="output" variability="discrete" initial="calculated" description="steps refused since the last restore (0 after a rollback)">
      <Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
