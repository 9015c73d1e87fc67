<?xml version="1.0" encoding="UTF-8"?>
<!-- FlexFlight flight FMU. Source of truth of the FMU's variables (the build generates the value-reference
     table from it). Authored with fmu_flight/tools/write_flight_xml.py; frames and signs: docs/conventions.md. -->
<fmiModelDescription fmiVersion="2.0" modelName="flight" guid="{5f0c2a7e-9b3d-4e1a-8c6f-f11e0a2b3c4d}"
  description="FlexFlight flight mechanics: rigid-body 6-DOF in quasi-coordinates (body axes) with centre-of-mass offset, elastic inertial loads, ISA 1976 atmosphere, constrained dof modes; ARKODE ERK integration"
  author="FlexFlight" version="0.1.0" generationTool="FlexFlight" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="flight" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="kPa" factor="0.001"/></Unit>
    <Unit name="K"><BaseUnit K="1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, parameter summary, requested ends"/>
    <Category name="logStatusWarning" description="warnings (e.g. altitude outside the ISA range)"/>
    <Category name="logStatusDiscard" description="steps discarded"/>
    <Category name="logStatusError" description="errors, naming the variable or call"/>
    <Category name="logStatusFatal" description="fatal errors"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mass" valueReference="1" causality="parameter" variability="fixed" description="total mass m (&gt; 0)">
      <Real unit="kg" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="I_xx" valueReference="2" causality="parameter" variability="fixed" description="moment of inertia I_xx about O_b, body axes">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="I_yy" valueReference="3" causality="parameter" variability="fixed" description="moment of inertia I_yy about O_b, body axes">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="I_zz" valueReference="4" causality="parameter" variability="fixed" description="moment of inertia I_zz about O_b, body axes">
      <Real unit="kg.m2" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="I_xy" valueReference="5" causality="parameter" variability="fixed" description="product of inertia I_xy = int x y dm about O_b (the tensor carries -I_xy)">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="I_xz" valueReference="6" causality="parameter" variability="fixed" description="product of inertia I_xz = int x z dm about O_b (the tensor carries -I_xz)">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="I_yz" valueReference="7" causality="parameter" variability="fixed" description="product of inertia I_yz = int y z dm about O_b (the tensor carries -I_yz)">
      <Real unit="kg.m2" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="r_cg.x" valueReference="8" causality="parameter" variability="fixed" description="centre of mass relative to O_b, body x (e.g. L/2 for a bar hinged at O_b)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="r_cg.y" valueReference="9" causality="parameter" variability="fixed" description="centre of mass relative to O_b, body y (e.g. L/2 for a bar hinged at O_b)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="r_cg.z" valueReference="10" causality="parameter" variability="fixed" description="centre of mass relative to O_b, body z (e.g. L/2 for a bar hinged at O_b)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="dof_mode" valueReference="11" causality="parameter" variability="fixed" description="0 free (6-DOF), 1 longitudinal (x, z, pitch), 2 pitch_only (about body y, centre of mass fixed), 3 forced_pitch (theta = alpha0 + alpha_m sin(omega_f t)), 4 hinge (revolute joint: rotation about hinge_axis through fixed O_b), 5 clamped (no rigid motion), 6 ball (ball joint: 3 rotations about fixed O_b)">
      <Integer min="0" max="6" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="init.x" valueReference="12" causality="parameter" variability="fixed" description="initial position of O_b in G, x (north/forward)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="init.y" valueReference="13" causality="parameter" variability="fixed" description="initial position of O_b in G, y (east/right)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="init.z" valueReference="14" causality="parameter" variability="fixed" description="initial position of O_b in G, z (down: altitude = -z)">
      <Real unit="m" start="-1000"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="init.phi" valueReference="15" causality="parameter" variability="fixed" description="initial roll angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="init.theta" valueReference="16" causality="parameter" variability="fixed" description="initial pitch angle (Euler 3-2-1; ignored in forced_pitch)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="init.psi" valueReference="17" causality="parameter" variability="fixed" description="initial yaw angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="init.u" valueReference="18" causality="parameter" variability="fixed" description="initial body velocity of O_b, x (in forced_pitch its magnitude with v, w is the level-flight speed)">
      <Real unit="m/s" start="100"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="init.v" valueReference="19" causality="parameter" variability="fixed" description="initial body velocity of O_b, y">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="init.w" valueReference="20" causality="parameter" variability="fixed" description="initial body velocity of O_b, z">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="init.p" valueReference="21" causality="parameter" variability="fixed" description="initial roll rate (body x)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="init.q" valueReference="22" causality="parameter" variability="fixed" description="initial pitch rate (body y)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="init.r" valueReference="23" causality="parameter" variability="fixed" description="initial yaw rate (body z)">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="alpha0" valueReference="24" causality="parameter" variability="fixed" description="forced_pitch: mean angle of attack">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="alpha_m" valueReference="25" causality="parameter" variability="fixed" description="forced_pitch: amplitude of the angle of attack">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="omega_f" valueReference="26" causality="parameter" variability="fixed" description="forced_pitch: circular frequency, alpha(t) = alpha0 + alpha_m sin(omega_f t), t absolute">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="gravity" valueReference="27" causality="parameter" variability="fixed" description="gravity on (true) or off">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="g" valueReference="28" causality="parameter" variability="fixed" description="gravitational acceleration along +z of G">
      <Real unit="m/s2" start="9.80665"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="integrator" valueReference="29" causality="parameter" variability="fixed" description="0 classical RK4 with n_substeps fixed sub-steps per communication step, 1 adaptive ERK (ARKODE default order 4) with rtol/atol">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="n_substeps" valueReference="30" causality="parameter" variability="fixed" description="RK4 sub-steps per communication step (&gt;= 1)">
      <Integer min="1" start="10"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="rtol" valueReference="31" causality="parameter" variability="fixed" description="adaptive integrator: relative tolerance (&gt; 0)">
      <Real start="1e-8"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="atol" valueReference="32" causality="parameter" variability="fixed" description="adaptive integrator: absolute tolerance (&gt; 0, SI units of each state)">
      <Real start="1e-10"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="F_aero.x" valueReference="33" causality="input" variability="continuous" description="aerodynamic force at O_b, body x">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="F_aero.y" valueReference="34" causality="input" variability="continuous" description="aerodynamic force at O_b, body y">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="F_aero.z" valueReference="35" causality="input" variability="continuous" description="aerodynamic force at O_b, body z">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="M_aero.x" valueReference="36" causality="input" variability="continuous" description="aerodynamic moment about O_b, body x">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="M_aero.y" valueReference="37" causality="input" variability="continuous" description="aerodynamic moment about O_b, body y">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="M_aero.z" valueReference="38" causality="input" variability="continuous" description="aerodynamic moment about O_b, body z">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="F_el.x" valueReference="39" causality="input" variability="continuous" description="elastic inertial force from the structure (eta terms of dp/dt, moved to the right-hand side), body x">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="F_el.y" valueReference="40" causality="input" variability="continuous" description="elastic inertial force from the structure (eta terms of dp/dt, moved to the right-hand side), body y">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="F_el.z" valueReference="41" causality="input" variability="continuous" description="elastic inertial force from the structure (eta terms of dp/dt, moved to the right-hand side), body z">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="M_el.x" valueReference="42" causality="input" variability="continuous" description="elastic inertial moment about O_b from the structure (eta terms of dh/dt), body x">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="M_el.y" valueReference="43" causality="input" variability="continuous" description="elastic inertial moment about O_b from the structure (eta terms of dh/dt), body y">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="M_el.z" valueReference="44" causality="input" variability="continuous" description="elastic inertial moment about O_b from the structure (eta terms of dh/dt), body z">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="delta_e" valueReference="45" causality="input" variability="continuous" description="elevator (pitch control) command, passed through to control.delta_e">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="delta_a" valueReference="46" causality="input" variability="continuous" description="aileron (roll control) command, passed through to control.delta_a">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="delta_r" valueReference="47" causality="input" variability="continuous" description="rudder (yaw control) command, passed through to control.delta_r">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="x" valueReference="48" causality="output" variability="continuous" description="position of O_b in G, x (z down)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="y" valueReference="49" causality="output" variability="continuous" description="position of O_b in G, y (z down)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="z" valueReference="50" causality="output" variability="continuous" description="position of O_b in G, z (z down)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="phi" valueReference="51" causality="output" variability="continuous" description="roll angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="theta" valueReference="52" causality="output" variability="continuous" description="pitch angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="psi" valueReference="53" causality="output" variability="continuous" description="yaw angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="quat.w" valueReference="54" causality="output" variability="continuous" description="attitude quaternion body -&gt; G, scalar part">
      <Real/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="quat.x" valueReference="55" causality="output" variability="continuous" description="attitude quaternion body -&gt; G, x">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="quat.y" valueReference="56" causality="output" variability="continuous" description="attitude quaternion body -&gt; G, y">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="quat.z" valueReference="57" causality="output" variability="continuous" description="attitude quaternion body -&gt; G, z">
      <Real/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="u" valueReference="58" causality="output" variability="continuous" description="body velocity of O_b, x">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="v" valueReference="59" causality="output" variability="continuous" description="body velocity of O_b, y">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="w" valueReference="60" causality="output" variability="continuous" description="body velocity of O_b, z">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="p" valueReference="61" causality="output" variability="continuous" description="body angular velocity, x">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="q" valueReference="62" causality="output" variability="continuous" description="body angular velocity, y">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="r" valueReference="63" causality="output" variability="continuous" description="body angular velocity, z">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="u_dot" valueReference="64" causality="output" variability="continuous" description="time derivative of the body component u">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="v_dot" valueReference="65" causality="output" variability="continuous" description="time derivative of the body component v">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="w_dot" valueReference="66" causality="output" variability="continuous" description="time derivative of the body component w">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="p_dot" valueReference="67" causality="output" variability="continuous" description="time derivative of the body component p">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="q_dot" valueReference="68" causality="output" variability="continuous" description="time derivative of the body component q">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="r_dot" valueReference="69" causality="output" variability="continuous" description="time derivative of the body component r">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="alpha" valueReference="70" causality="output" variability="continuous" description="angle of attack atan2(w, u)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="beta" valueReference="71" causality="output" variability="continuous" description="sideslip angle asin(v/|V|)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="V" valueReference="72" causality="output" variability="continuous" description="airspeed |V_c| (no wind)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="Mach" valueReference="73" causality="output" variability="continuous" description="Mach number |V_c| / a_sound">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="q_dyn" valueReference="74" causality="output" variability="continuous" description="dynamic pressure rho |V_c|^2 / 2">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="altitude" valueReference="75" causality="output" variability="continuous" description="geometric altitude -z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="rho" valueReference="76" causality="output" variability="continuous" description="ISA 1976 air density at the altitude">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="T" valueReference="77" causality="output" variability="continuous" description="ISA 1976 temperature at the altitude">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="p_atm" valueReference="78" causality="output" variability="continuous" description="ISA 1976 static pressure at the altitude">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="a_sound" valueReference="79" causality="output" variability="continuous" description="ISA 1976 speed of sound at the altitude">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="atmosphere_in_range" valueReference="80" causality="output" variability="discrete" description="false when the altitude is outside 0-20 km (atmosphere clamped to the limit)">
      <Boolean/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="g_body.x" valueReference="81" causality="output" variability="continuous" description="gravity in body axes, x">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="g_body.y" valueReference="82" causality="output" variability="continuous" description="gravity in body axes, y">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="g_body.z" valueReference="83" causality="output" variability="continuous" description="gravity in body axes, z">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="F_constraint.x" valueReference="84" causality="output" variability="continuous" description="force the dof-mode constraints apply at O_b, body x (0 in free)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="F_constraint.y" valueReference="85" causality="output" variability="continuous" description="force the dof-mode constraints apply at O_b, body y (0 in free)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="F_constraint.z" valueReference="86" causality="output" variability="continuous" description="force the dof-mode constraints apply at O_b, body z (0 in free)">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="M_constraint.x" valueReference="87" causality="output" variability="continuous" description="moment about O_b the dof-mode constraints apply, body x (0 in free)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="M_constraint.y" valueReference="88" causality="output" variability="continuous" description="moment about O_b the dof-mode constraints apply, body y (0 in free)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="M_constraint.z" valueReference="89" causality="output" variability="continuous" description="moment about O_b the dof-mode constraints apply, body z (0 in free)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="M_drive" valueReference="90" causality="output" variability="continuous" description="driving pitch moment of forced_pitch, = M_constraint.y (I_yy theta_ddot - M_aero.y for r_cg = 0 and no elastic loads)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="kinetic_energy" valueReference="91" causality="output" variability="continuous" description="rigid-body kinetic energy 1/2 [V_c; omega]^T M6 [V_c; omega]">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="potential_energy" valueReference="92" causality="output" variability="continuous" description="potential of gravity -m g z_cg (0 with gravity off)">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="R_cg.x" valueReference="93" causality="output" variability="continuous" description="centre of mass in G, x">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="R_cg.y" valueReference="94" causality="output" variability="continuous" description="centre of mass in G, y">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="R_cg.z" valueReference="95" causality="output" variability="continuous" description="centre of mass in G, z">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="control.delta_e" valueReference="96" causality="output" variability="continuous" description="pass-through of the input delta_e (for the aero FMU)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="control.delta_a" valueReference="97" causality="output" variability="continuous" description="pass-through of the input delta_a (for the aero FMU)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="control.delta_r" valueReference="98" causality="output" variability="continuous" description="pass-through of the input delta_r (for the aero FMU)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="hinge_axis.x" valueReference="99" causality="parameter" variability="fixed" description="dof_mode 4 (hinge): joint axis through O_b, body x component (any nonzero length; init.p/q/r must be along it)">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="hinge_axis.y" valueReference="100" causality="parameter" variability="fixed" description="dof_mode 4 (hinge): joint axis through O_b, body y component (any nonzero length; init.p/q/r must be along it)">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="hinge_axis.z" valueReference="101" causality="parameter" variability="fixed" description="dof_mode 4 (hinge): joint axis through O_b, body z component (any nonzero length; init.p/q/r must be along it)">
      <Real start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="65" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="66" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="67" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="68" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="69" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="85" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="86" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="87" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="88" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="89" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="90" dependencies="33 34 35 36 37 38 39 40 41 42 43 44"/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies="45"/>
      <Unknown index="97" dependencies="46"/>
      <Unknown index="98" dependencies="47"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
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
      <Unknown index="96" dependencies="45"/>
      <Unknown index="97" dependencies="46"/>
      <Unknown index="98" dependencies="47"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
