<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="probe" guid="{7d1c3f4e-4a1b-4c61-9f6e-2b2f0c9a1e01}"
  description="Test FMU exercising the FlexFlight slave framework: x_dot = gain * u, y = 2 x + u"
  generationTool="FlexFlight" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="probe" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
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
    <ScalarVariable name="k" valueReference="1" causality="parameter" variability="fixed" description="a fixed parameter"><Real start="2" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="2" causality="parameter" variability="tunable" description="rate of x per unit u"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="3" causality="input" description="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="4" causality="output" description="integral of gain*u"><Real/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="5" causality="parameter" variability="fixed" description="initial x"><Real start="0.5"/></ScalarVariable>
    <ScalarVariable name="pi" valueReference="6" causality="output" variability="constant" initial="exact" description="a constant"><Real start="3.14159"/></ScalarVariable>
    <ScalarVariable name="n_steps" valueReference="7" causality="output" variability="discrete" description="completed doStep calls"><Integer/></ScalarVariable>
    <ScalarVariable name="label" valueReference="8" causality="parameter" variability="fixed" description="a string parameter"><String start="probe"/></ScalarVariable>
    <ScalarVariable name="active" valueReference="9" causality="parameter" variability="fixed" description="integrate when true"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="t_terminate" valueReference="10" causality="parameter" variability="fixed" description="request the end of the simulation at this time"><Real start="1e9" unit="s"/></ScalarVariable>
    <ScalarVariable name="t_fail" valueReference="11" causality="parameter" variability="fixed" description="throw an error in doStep at this time"><Real start="1e9" unit="s"/></ScalarVariable>
    <ScalarVariable name="h_max" valueReference="12" causality="parameter" variability="fixed" description="discard steps larger than this"><Real start="1e9" unit="s"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="13" causality="output" description="2 x + u (direct feedthrough)"><Real/></ScalarVariable>
    <ScalarVariable name="elapsed" valueReference="14" causality="output" description="sum of step sizes, from internal state"><Real unit="s"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="13" dependencies="3"/>
      <Unknown index="14" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="5"/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="13" dependencies="3 5"/>
      <Unknown index="14" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
