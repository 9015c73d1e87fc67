<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="structure" guid="{3b0c6f2a-9d47-4e2b-8a51-5f6c2d9e7a13}"
  description="FlexFlight structure: modal dynamics with rigid-flexible inertial coupling (up to 16 modes)"
  generationTool="FlexFlight" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="structure" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents"/>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
    <Category name="logStatusFatal"/>
    <Category name="logAll"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="model_file" valueReference="1" causality="parameter" variability="fixed" description="modal model file (docs/structure.md); a relative path is looked up in the FMU's resources folder, then the working directory"><String start="pendulum.modal"/></ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="2" causality="parameter" variability="fixed" description="number of live modes (1..16, at most the file's)"><Integer start="4"/></ScalarVariable>
    <ScalarVariable name="stiffness_scale" valueReference="3" causality="parameter" variability="fixed" description="multiplies the modal stiffnesses (frequencies scale by its square root)"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="4" causality="parameter" variability="fixed" description="modal damping ratio of every mode; 0 keeps the file's ratios; must be >= 0"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="coupling" valueReference="5" causality="parameter" variability="fixed" description="include the rigid-flexible inertial coupling terms (needs node masses in the file)"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="integrator" valueReference="6" causality="parameter" variability="fixed" description="rk4 (classical RK4, fixed sub-steps) or bdf (CVODE, for stiff modal sets)"><String start="rk4"/></ScalarVariable>
    <ScalarVariable name="n_substeps" valueReference="7" causality="parameter" variability="fixed" description="RK4 sub-steps per doStep"><Integer start="10"/></ScalarVariable>
    <ScalarVariable name="rtol" valueReference="8" causality="parameter" variability="fixed" description="BDF relative tolerance"><Real start="1e-8"/></ScalarVariable>
    <ScalarVariable name="atol" valueReference="9" causality="parameter" variability="fixed" description="BDF absolute tolerance on eta and eta_dot"><Real start="1e-12"/></ScalarVariable>
    <ScalarVariable name="geometry.origin.x" valueReference="10" causality="parameter" variability="fixed" description="O_b in the model file's geometry frame (x); docs/conventions.md"><Real start="0" unit="m"/></ScalarVariable>
    <ScalarVariable name="geometry.origin.y" valueReference="11" causality="parameter" variability="fixed" description="O_b in the model file's geometry frame (y); docs/conventions.md"><Real start="0" unit="m"/></ScalarVariable>
    <ScalarVariable name="geometry.origin.z" valueReference="12" causality="parameter" variability="fixed" description="O_b in the model file's geometry frame (z); docs/conventions.md"><Real start="0" unit="m"/></ScalarVariable>
    <ScalarVariable name="eta0[1]" valueReference="13" causality="parameter" variability="fixed" description="initial eta of mode 1"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[2]" valueReference="14" causality="parameter" variability="fixed" description="initial eta of mode 2"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[3]" valueReference="15" causality="parameter" variability="fixed" description="initial eta of mode 3"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[4]" valueReference="16" causality="parameter" variability="fixed" description="initial eta of mode 4"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[5]" valueReference="17" causality="parameter" variability="fixed" description="initial eta of mode 5"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[6]" valueReference="18" causality="parameter" variability="fixed" description="initial eta of mode 6"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[7]" valueReference="19" causality="parameter" variability="fixed" description="initial eta of mode 7"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[8]" valueReference="20" causality="parameter" variability="fixed" description="initial eta of mode 8"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[9]" valueReference="21" causality="parameter" variability="fixed" description="initial eta of mode 9"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[10]" valueReference="22" causality="parameter" variability="fixed" description="initial eta of mode 10"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[11]" valueReference="23" causality="parameter" variability="fixed" description="initial eta of mode 11"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[12]" valueReference="24" causality="parameter" variability="fixed" description="initial eta of mode 12"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[13]" valueReference="25" causality="parameter" variability="fixed" description="initial eta of mode 13"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[14]" valueReference="26" causality="parameter" variability="fixed" description="initial eta of mode 14"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[15]" valueReference="27" causality="parameter" variability="fixed" description="initial eta of mode 15"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta0[16]" valueReference="28" causality="parameter" variability="fixed" description="initial eta of mode 16"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[1]" valueReference="29" causality="parameter" variability="fixed" description="initial eta_dot of mode 1"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[2]" valueReference="30" causality="parameter" variability="fixed" description="initial eta_dot of mode 2"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[3]" valueReference="31" causality="parameter" variability="fixed" description="initial eta_dot of mode 3"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[4]" valueReference="32" causality="parameter" variability="fixed" description="initial eta_dot of mode 4"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[5]" valueReference="33" causality="parameter" variability="fixed" description="initial eta_dot of mode 5"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[6]" valueReference="34" causality="parameter" variability="fixed" description="initial eta_dot of mode 6"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[7]" valueReference="35" causality="parameter" variability="fixed" description="initial eta_dot of mode 7"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[8]" valueReference="36" causality="parameter" variability="fixed" description="initial eta_dot of mode 8"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[9]" valueReference="37" causality="parameter" variability="fixed" description="initial eta_dot of mode 9"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[10]" valueReference="38" causality="parameter" variability="fixed" description="initial eta_dot of mode 10"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[11]" valueReference="39" causality="parameter" variability="fixed" description="initial eta_dot of mode 11"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[12]" valueReference="40" causality="parameter" variability="fixed" description="initial eta_dot of mode 12"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[13]" valueReference="41" causality="parameter" variability="fixed" description="initial eta_dot of mode 13"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[14]" valueReference="42" causality="parameter" variability="fixed" description="initial eta_dot of mode 14"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[15]" valueReference="43" causality="parameter" variability="fixed" description="initial eta_dot of mode 15"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot0[16]" valueReference="44" causality="parameter" variability="fixed" description="initial eta_dot of mode 16"><Real start="0" unit="1/s"/></ScalarVariable>
    <ScalarVariable name="monitor_node[1]" valueReference="45" causality="parameter" variability="fixed" description="node id of monitored node 1 (0: none)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="monitor_node[2]" valueReference="46" causality="parameter" variability="fixed" description="node id of monitored node 2 (0: none)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="monitor_node[3]" valueReference="47" causality="parameter" variability="fixed" description="node id of monitored node 3 (0: none)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="monitor_node[4]" valueReference="48" causality="parameter" variability="fixed" description="node id of monitored node 4 (0: none)"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="Q[1]" valueReference="49" causality="input" variability="continuous" description="generalized aerodynamic force of mode 1"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[2]" valueReference="50" causality="input" variability="continuous" description="generalized aerodynamic force of mode 2"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[3]" valueReference="51" causality="input" variability="continuous" description="generalized aerodynamic force of mode 3"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[4]" valueReference="52" causality="input" variability="continuous" description="generalized aerodynamic force of mode 4"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[5]" valueReference="53" causality="input" variability="continuous" description="generalized aerodynamic force of mode 5"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[6]" valueReference="54" causality="input" variability="continuous" description="generalized aerodynamic force of mode 6"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[7]" valueReference="55" causality="input" variability="continuous" description="generalized aerodynamic force of mode 7"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[8]" valueReference="56" causality="input" variability="continuous" description="generalized aerodynamic force of mode 8"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[9]" valueReference="57" causality="input" variability="continuous" description="generalized aerodynamic force of mode 9"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[10]" valueReference="58" causality="input" variability="continuous" description="generalized aerodynamic force of mode 10"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[11]" valueReference="59" causality="input" variability="continuous" description="generalized aerodynamic force of mode 11"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[12]" valueReference="60" causality="input" variability="continuous" description="generalized aerodynamic force of mode 12"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[13]" valueReference="61" causality="input" variability="continuous" description="generalized aerodynamic force of mode 13"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[14]" valueReference="62" causality="input" variability="continuous" description="generalized aerodynamic force of mode 14"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[15]" valueReference="63" causality="input" variability="continuous" description="generalized aerodynamic force of mode 15"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="Q[16]" valueReference="64" causality="input" variability="continuous" description="generalized aerodynamic force of mode 16"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="u" valueReference="65" causality="input" variability="continuous" description="body velocity x"><Real start="0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="66" causality="input" variability="continuous" description="body velocity y"><Real start="0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="w" valueReference="67" causality="input" variability="continuous" description="body velocity z"><Real start="0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="p" valueReference="68" causality="input" variability="continuous" description="roll rate"><Real start="0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="q" valueReference="69" causality="input" variability="continuous" description="pitch rate"><Real start="0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="r" valueReference="70" causality="input" variability="continuous" description="yaw rate"><Real start="0" unit="rad/s"/></ScalarVariable>
    <ScalarVariable name="u_dot" valueReference="71" causality="input" variability="continuous" description="du/dt (body frame)"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="v_dot" valueReference="72" causality="input" variability="continuous" description="dv/dt"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="w_dot" valueReference="73" causality="input" variability="continuous" description="dw/dt"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="p_dot" valueReference="74" causality="input" variability="continuous" description="dp/dt"><Real start="0" unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="q_dot" valueReference="75" causality="input" variability="continuous" description="dq/dt"><Real start="0" unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="r_dot" valueReference="76" causality="input" variability="continuous" description="dr/dt"><Real start="0" unit="rad/s2"/></ScalarVariable>
    <ScalarVariable name="g_body.x" valueReference="77" causality="input" variability="continuous" description="gravity in body axes x"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="g_body.y" valueReference="78" causality="input" variability="continuous" description="gravity in body axes y"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="g_body.z" valueReference="79" causality="input" variability="continuous" description="gravity in body axes z"><Real start="0" unit="m/s2"/></ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="80" causality="output" variability="continuous" description="modal coordinate 1"><Real/></ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="81" causality="output" variability="continuous" description="modal coordinate 2"><Real/></ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="82" causality="output" variability="continuous" description="modal coordinate 3"><Real/></ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="83" causality="output" variability="continuous" description="modal coordinate 4"><Real/></ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="84" causality="output" variability="continuous" description="modal coordinate 5"><Real/></ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="85" causality="output" variability="continuous" description="modal coordinate 6"><Real/></ScalarVariable>
    <ScalarVariable name="eta[7]" valueReference="86" causality="output" variability="continuous" description="modal coordinate 7"><Real/></ScalarVariable>
    <ScalarVariable name="eta[8]" valueReference="87" causality="output" variability="continuous" description="modal coordinate 8"><Real/></ScalarVariable>
    <ScalarVariable name="eta[9]" valueReference="88" causality="output" variability="continuous" description="modal coordinate 9"><Real/></ScalarVariable>
    <ScalarVariable name="eta[10]" valueReference="89" causality="output" variability="continuous" description="modal coordinate 10"><Real/></ScalarVariable>
    <ScalarVariable name="eta[11]" valueReference="90" causality="output" variability="continuous" description="modal coordinate 11"><Real/></ScalarVariable>
    <ScalarVariable name="eta[12]" valueReference="91" causality="output" variability="continuous" description="modal coordinate 12"><Real/></ScalarVariable>
    <ScalarVariable name="eta[13]" valueReference="92" causality="output" variability="continuous" description="modal coordinate 13"><Real/></ScalarVariable>
    <ScalarVariable name="eta[14]" valueReference="93" causality="output" variability="continuous" description="modal coordinate 14"><Real/></ScalarVariable>
    <ScalarVariable name="eta[15]" valueReference="94" causality="output" variability="continuous" description="modal coordinate 15"><Real/></ScalarVariable>
    <ScalarVariable name="eta[16]" valueReference="95" causality="output" variability="continuous" description="modal coordinate 16"><Real/></ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="96" causality="output" variability="continuous" description="modal velocity 1"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="97" causality="output" variability="continuous" description="modal velocity 2"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="98" causality="output" variability="continuous" description="modal velocity 3"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[4]" valueReference="99" causality="output" variability="continuous" description="modal velocity 4"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[5]" valueReference="100" causality="output" variability="continuous" description="modal velocity 5"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[6]" valueReference="101" causality="output" variability="continuous" description="modal velocity 6"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[7]" valueReference="102" causality="output" variability="continuous" description="modal velocity 7"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[8]" valueReference="103" causality="output" variability="continuous" description="modal velocity 8"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[9]" valueReference="104" causality="output" variability="continuous" description="modal velocity 9"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[10]" valueReference="105" causality="output" variability="continuous" description="modal velocity 10"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[11]" valueReference="106" causality="output" variability="continuous" description="modal velocity 11"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[12]" valueReference="107" causality="output" variability="continuous" description="modal velocity 12"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[13]" valueReference="108" causality="output" variability="continuous" description="modal velocity 13"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[14]" valueReference="109" causality="output" variability="continuous" description="modal velocity 14"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[15]" valueReference="110" causality="output" variability="continuous" description="modal velocity 15"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_dot[16]" valueReference="111" causality="output" variability="continuous" description="modal velocity 16"><Real unit="1/s"/></ScalarVariable>
    <ScalarVariable name="eta_ddot[1]" valueReference="112" causality="output" variability="continuous" description="modal acceleration 1 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[2]" valueReference="113" causality="output" variability="continuous" description="modal acceleration 2 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[3]" valueReference="114" causality="output" variability="continuous" description="modal acceleration 3 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[4]" valueReference="115" causality="output" variability="continuous" description="modal acceleration 4 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[5]" valueReference="116" causality="output" variability="continuous" description="modal acceleration 5 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[6]" valueReference="117" causality="output" variability="continuous" description="modal acceleration 6 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[7]" valueReference="118" causality="output" variability="continuous" description="modal acceleration 7 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[8]" valueReference="119" causality="output" variability="continuous" description="modal acceleration 8 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[9]" valueReference="120" causality="output" variability="continuous" description="modal acceleration 9 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[10]" valueReference="121" causality="output" variability="continuous" description="modal acceleration 10 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[11]" valueReference="122" causality="output" variability="continuous" description="modal acceleration 11 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[12]" valueReference="123" causality="output" variability="continuous" description="modal acceleration 12 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[13]" valueReference="124" causality="output" variability="continuous" description="modal acceleration 13 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[14]" valueReference="125" causality="output" variability="continuous" description="modal acceleration 14 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[15]" valueReference="126" causality="output" variability="continuous" description="modal acceleration 15 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="eta_ddot[16]" valueReference="127" causality="output" variability="continuous" description="modal acceleration 16 (from the current inputs)"><Real/></ScalarVariable>
    <ScalarVariable name="F_el.x" valueReference="128" causality="output" variability="continuous" description="elastic inertial load on the rigid body (body axes)"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="F_el.y" valueReference="129" causality="output" variability="continuous" description="elastic inertial load on the rigid body (body axes)"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="F_el.z" valueReference="130" causality="output" variability="continuous" description="elastic inertial load on the rigid body (body axes)"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="M_el.x" valueReference="131" causality="output" variability="continuous" description="elastic inertial and gravity moment about O_b (body axes)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="M_el.y" valueReference="132" causality="output" variability="continuous" description="elastic inertial and gravity moment about O_b (body axes)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="M_el.z" valueReference="133" causality="output" variability="continuous" description="elastic inertial and gravity moment about O_b (body axes)"><Real unit="N.m"/></ScalarVariable>
    <ScalarVariable name="strain_energy" valueReference="134" causality="output" variability="continuous" description="1/2 eta^T K eta"><Real unit="J"/></ScalarVariable>
    <ScalarVariable name="kinetic_energy" valueReference="135" causality="output" variability="continuous" description="1/2 eta_dot^T M eta_dot (elastic motion)"><Real unit="J"/></ScalarVariable>
    <ScalarVariable name="monitor[1].dx" valueReference="136" causality="output" variability="continuous" description="displacement of monitored node 1, x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[1].dy" valueReference="137" causality="output" variability="continuous" description="displacement of monitored node 1, y"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[1].dz" valueReference="138" causality="output" variability="continuous" description="displacement of monitored node 1, z"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[2].dx" valueReference="139" causality="output" variability="continuous" description="displacement of monitored node 2, x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[2].dy" valueReference="140" causality="output" variability="continuous" description="displacement of monitored node 2, y"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[2].dz" valueReference="141" causality="output" variability="continuous" description="displacement of monitored node 2, z"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[3].dx" valueReference="142" causality="output" variability="continuous" description="displacement of monitored node 3, x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[3].dy" valueReference="143" causality="output" variability="continuous" description="displacement of monitored node 3, y"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[3].dz" valueReference="144" causality="output" variability="continuous" description="displacement of monitored node 3, z"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[4].dx" valueReference="145" causality="output" variability="continuous" description="displacement of monitored node 4, x"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[4].dy" valueReference="146" causality="output" variability="continuous" description="displacement of monitored node 4, y"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="monitor[4].dz" valueReference="147" causality="output" variability="continuous" description="displacement of monitored node 4, z"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="frequency[1]" valueReference="148" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 1 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[2]" valueReference="149" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 2 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[3]" valueReference="150" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 3 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[4]" valueReference="151" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 4 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[5]" valueReference="152" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 5 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[6]" valueReference="153" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 6 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[7]" valueReference="154" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 7 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[8]" valueReference="155" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 8 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[9]" valueReference="156" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 9 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[10]" valueReference="157" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 10 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[11]" valueReference="158" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 11 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[12]" valueReference="159" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 12 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[13]" valueReference="160" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 13 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[14]" valueReference="161" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 14 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[15]" valueReference="162" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 15 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="frequency[16]" valueReference="163" causality="calculatedParameter" variability="fixed" initial="calculated" description="natural frequency of mode 16 (after stiffness_scale; 0 if not live)"><Real unit="Hz"/></ScalarVariable>
    <ScalarVariable name="geometry.axes" valueReference="164" causality="parameter" variability="fixed" description="body x, y, z in terms of the model file's geometry axes, a signed permutation such as '-x +y -z' (docs/conventions.md)"><String start="+x +y +z"/></ScalarVariable>
    <ScalarVariable name="geometric_stiffening" valueReference="165" causality="parameter" variability="fixed" description="geometric (stress) stiffening by the inertial and gravity loads from the model file's geometric stiffness (format 2); false: the paper's linear modal model"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="coupling_energy" valueReference="166" causality="output" variability="continuous" description="rigid-elastic cross terms of the kinetic energy: flight.kinetic_energy + kinetic_energy + coupling_energy is the vehicle's"><Real unit="J"/></ScalarVariable>
    <ScalarVariable name="gravity_energy" valueReference="167" causality="output" variability="continuous" description="elastic part of the gravity potential -g_body.(s(eta) - s0): flight.potential_energy + gravity_energy is the vehicle's"><Real unit="J"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="166"/>
      <Unknown index="167"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
