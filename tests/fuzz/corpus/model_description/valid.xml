<?xml version="1.0" encoding="UTF-8"?>
<!-- A hand-written, valid FMI 2.0 Co-Simulation model description (a forced oscillator) that
     exercises every part the importer reads. importer_tests asserts the parsed values. -->
<fmiModelDescription fmiVersion="2.0" modelName="oscillator" guid="{8c4e810f-3df3-4a00-8276-176fa3c9f0a1}"
    description="Forced mass-spring oscillator" author="FlexFlight" version="1.2" generationTool="hand"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
      canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
      providesDirectionalDerivative="false">
    <SourceFiles><File name="oscillator.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Position"><Real quantity="Length" unit="m" displayUnit="mm" min="-10" max="10"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="free" value="1"/><Item name="clamped" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous">
      <Real unit="s"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="x" valueReference="1" causality="output" initial="exact" description="position">
      <Real declaredType="Position" start="0.1"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="v" valueReference="2" causality="output" initial="exact">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="der(x)" valueReference="3">
      <Real unit="m/s" derivative="2"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="der(v)" valueReference="4">
      <Real unit="m/s2" derivative="3"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="m" valueReference="5" causality="parameter" variability="fixed">
      <Real unit="kg" start="2" min="0.001"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="k" valueReference="6" causality="parameter" variability="tunable">
      <Real unit="N/m" start="8"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="omega" valueReference="7" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="F" valueReference="8" causality="input">
      <Real unit="N" start="0"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="steps" valueReference="1" causality="output" variability="discrete">
      <Integer/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="verbose" valueReference="0" causality="parameter" variability="fixed">
      <Boolean start="false"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String start="osc"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="x_alias" valueReference="1" description="alias of x">
      <Real unit="m"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="g" valueReference="9" variability="constant">
      <Real unit="m/s2" start="9.81"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="11" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="4" dependencies="3"/>
      <Unknown index="5" dependencies="2 9" dependenciesKind="fixed dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4" dependencies="3"/>
      <Unknown index="5" dependencies="2 6 7 9"/>
      <Unknown index="8" dependencies="6 7"/>
      <Unknown index="11" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
