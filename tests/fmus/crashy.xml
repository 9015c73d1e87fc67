<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: counts time until t_fail, then crashes in doStep: raises SIGSEGV, or SIGFPE if
     discard = true (the parameter name is shared with faulty). For the master crash report. -->
<fmiModelDescription fmiVersion="2.0" modelName="crashy" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0014}"
    description="FMU crashing (SIGSEGV) at a given time (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_crashy" canHandleVariableCommunicationStepSize="true"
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
    <!-- 1 --><ScalarVariable name="t_fail" valueReference="0" causality="parameter" variability="fixed" description="doStep crashes once a step would pass this time">
      <Real unit="s" start="0.5"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="discard" valueReference="1" causality="parameter" variability="fixed" description="true: SIGFPE instead of SIGSEGV">
      <Boolean start="false"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="u" valueReference="2" causality="input" variability="continuous" description="any input (unused)">
      <Real start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="t_reached" valueReference="3" causality="output" variability="continuous" initial="calculated" description="time reached by the last good step">
      <Real unit="s"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="steps" valueReference="4" causality="output" variability="discrete" initial="calculated" description="good steps taken">
      <Integer/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
