<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: mass m1 on a spring k1 to ground, external force F0 cos(w t) and the interface
     force F of a rigidly attached body (rigid_b). Outputs position, velocity and acceleration
     (a = (F0 cos(w t) - k1 x + F) / m1 depends directly on F: an algebraic loop with rigid_b).
     F may be interpolated linearly over a step (canInterpolateInputs). -->
<fmiModelDescription fmiVersion="2.0" modelName="rigid_a" guid="{5b0f4d2e-7c1a-4f3e-9a61-0d7e3c1a0011}"
    description="Mass with interface force input and acceleration output (FlexFlight master test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_rigid_a" canHandleVariableCommunicationStepSize="true"
      canInterpolateInputs="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1"/></Unit>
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
    <!-- 1 --><ScalarVariable name="m1" valueReference="0" causality="parameter" variability="fixed" description="mass">
      <Real unit="kg" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="k1" valueReference="1" causality="parameter" variability="fixed" description="spring to ground">
      <Real unit="N/m" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="F0" valueReference="2" causality="parameter" variability="fixed" description="amplitude of the external force">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="w" valueReference="3" causality="parameter" variability="fixed" description="circular frequency of the external force">
      <Real unit="rad/s" start="0"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed" description="initial position">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="v0" valueReference="5" causality="parameter" variability="fixed" description="initial velocity">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="n_sub" valueReference="6" causality="parameter" variability="fixed" description="RK4 sub-steps per communication step">
      <Integer start="20"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="F" valueReference="7" causality="input" variability="continuous" description="interface force">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="x" valueReference="8" causality="output" variability="continuous" initial="calculated" description="position">
      <Real unit="m"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="v" valueReference="9" causality="output" variability="continuous" initial="calculated" description="velocity">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="a" valueReference="10" causality="output" variability="continuous" initial="calculated" description="acceleration">
      <Real unit="m/s2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies="8" dependenciesKind="constant"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="5"/>
      <Unknown index="10" dependencies="6"/>
      <Unknown index="11" dependencies="1 2 3 5 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
