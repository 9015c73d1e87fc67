<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU: two-degree-of-freedom typical section (plunge h, pitch alpha) in incompressible
     quasi-steady flow (Theodorsen with C(k) = 1, apparent-mass terms dropped). Lift acts at the
     quarter chord with the three-quarter-chord angle alpha + h_dot/V + b (1/2 - a) alpha_dot / V;
     the moment about the elastic axis adds the non-circulatory pitch damping
     -pi rho b^3 V (1/2 - a) alpha_dot. Integrated with classical RK4, n_sub sub-steps per
     communication step. Flutter speed: where the 4x4 state matrix first has an eigenvalue with
     positive real part (see docs/flutter.md). -->
<fmiModelDescription fmiVersion="2.0" modelName="typical_section" guid="{9d3f2a61-4b7e-4c0a-8e15-7a2c5f1b0e51}"
    description="2-DOF typical section, quasi-steady aerodynamics (FlexFlight flutter test FMU)" generationTool="FlexFlight"
    variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ff_test_typical_section" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="4" stepSize="0.002"/>
  <ModelVariables>
    <!-- 1 --><ScalarVariable name="b" valueReference="0" causality="parameter" variability="fixed" description="semichord b_s">
      <Real unit="m" start="1"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="mu" valueReference="1" causality="parameter" variability="fixed" description="mass ratio m / (pi rho b^2)">
      <Real start="20"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="x_alpha" valueReference="2" causality="parameter" variability="fixed" description="centre of mass aft of the elastic axis, in semichords">
      <Real start="0.2"/></ScalarVariable>
    <!-- 4 --><ScalarVariable name="r_alpha" valueReference="3" causality="parameter" variability="fixed" description="radius of gyration about the elastic axis, in semichords">
      <Real start="0.5"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="omega_h" valueReference="4" causality="parameter" variability="fixed" description="uncoupled plunge frequency">
      <Real unit="rad/s" start="8"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="omega_alpha" valueReference="5" causality="parameter" variability="fixed" description="uncoupled pitch frequency">
      <Real unit="rad/s" start="20"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="a" valueReference="6" causality="parameter" variability="fixed" description="elastic axis aft of mid-chord, in semichords">
      <Real start="-0.4"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="rho" valueReference="7" causality="parameter" variability="fixed" description="air density">
      <Real unit="kg/m3" start="1.225"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="V" valueReference="8" causality="parameter" variability="fixed" description="flow speed">
      <Real unit="m/s" start="30"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="h0" valueReference="9" causality="parameter" variability="fixed" description="initial plunge (positive down)">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 11 --><ScalarVariable name="alpha0" valueReference="10" causality="parameter" variability="fixed" description="initial pitch (nose up)">
      <Real unit="rad" start="0"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="h_dot0" valueReference="11" causality="parameter" variability="fixed" description="initial plunge rate">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 13 --><ScalarVariable name="alpha_dot0" valueReference="12" causality="parameter" variability="fixed" description="initial pitch rate (the excitation)">
      <Real unit="rad/s" start="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="n_sub" valueReference="13" causality="parameter" variability="fixed" description="RK4 sub-steps per communication step">
      <Integer start="10"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="h" valueReference="14" causality="output" variability="continuous" initial="calculated" description="plunge (positive down)">
      <Real unit="m"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="alpha" valueReference="15" causality="output" variability="continuous" initial="calculated" description="pitch (nose up)">
      <Real unit="rad"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="h_dot" valueReference="16" causality="output" variability="continuous" initial="calculated" description="plunge rate">
      <Real unit="m/s"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="alpha_dot" valueReference="17" causality="output" variability="continuous" initial="calculated" description="pitch rate">
      <Real unit="rad/s"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="L" valueReference="18" causality="output" variability="continuous" initial="calculated" description="quasi-steady lift per unit span">
      <Real unit="N/m"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="M_ea" valueReference="19" causality="output" variability="continuous" initial="calculated" description="quasi-steady moment about the elastic axis per unit span">
      <Real unit="N"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
