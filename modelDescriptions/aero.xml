<?xml version="1.0" encoding="UTF-8"?>
<!-- FlexFlight aero FMU. Source of truth of the FMU's variables (the build generates the value-reference
     table from it). Authored with fmu_aero/tools/write_aero_xml.py; frames and signs: docs/conventions.md. -->
<fmiModelDescription fmiVersion="2.0" modelName="aero" guid="{2dec4350-3145-4fbd-8f73-c6c9c1661b36}"
  description="FlexFlight aerodynamics: third-order piston theory or finite-volume Euler CFD on the vehicle's wall, moving with the flight state and deforming with the structure's modes; loads in body axes about O_b and generalized forces"
  author="FlexFlight" version="0.1.0" generationTool="FlexFlight" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="aero" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="kPa" factor="0.001"/></Unit>
    <Unit name="K"><BaseUnit K="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="initialization, parameter summary"/>
    <Category name="logStatusWarning" description="warnings (e.g. piston theory below Mach 1.3)"/>
    <Category name="logStatusDiscard" description="steps discarded (divergence, inverted cell; the state before the step is kept)"/>
    <Category name="logStatusError" description="errors, naming the parameter, file or marker"/>
    <Category name="logStatusFatal" description="fatal errors"/>
    <Category name="logAll" description="everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="model" valueReference="1" causality="parameter" variability="fixed" description="aerodynamic model: piston (third-order piston theory on the wall, default) or euler (finite-volume Euler CFD, dual time stepping)">
      <String start="piston"/>
    </ScalarVariable>
    <ScalarVariable name="mesh_file" valueReference="2" causality="parameter" variability="fixed" description="Gmsh 4.1 volume mesh (geometry frame); a relative path is looked up in the FMU's resources folder, then the working directory">
      <String start="plate_wing.msh"/>
    </ScalarVariable>
    <ScalarVariable name="markers.wall" valueReference="3" causality="parameter" variability="fixed" description="comma-separated wall markers (physical surfaces): the surface that carries the loads, moves with the body, deforms with the modes">
      <String start="wall"/>
    </ScalarVariable>
    <ScalarVariable name="markers.farfield" valueReference="4" causality="parameter" variability="fixed" description="comma-separated far-field markers (euler: characteristic boundary)">
      <String start="farfield"/>
    </ScalarVariable>
    <ScalarVariable name="markers.symmetry" valueReference="5" causality="parameter" variability="fixed" description="comma-separated symmetry-plane markers (euler)">
      <String start="symmetry"/>
    </ScalarVariable>
    <ScalarVariable name="modal_file" valueReference="6" causality="parameter" variability="fixed" description="modal model file (docs/structure.md; the structure FMU's file); empty: rigid body, Q = 0">
      <String start="plate_wing.modal"/>
    </ScalarVariable>
    <ScalarVariable name="n_modes" valueReference="7" causality="parameter" variability="fixed" description="number of live modes (0..16, at most the file's; 0: rigid wall); Q[k] beyond are 0">
      <Integer min="0" max="16" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="transfer" valueReference="8" causality="parameter" variability="fixed" description="displacement/load transfer from the structural nodes to the wall: rigid_link (each wall node follows the nearest structural node's translation and rotation) or tps (thin-plate/radial spline; a beam model gets satellite points at +-c_ref/2)">
      <String start="rigid_link"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.origin.x" valueReference="9" causality="parameter" variability="fixed" description="O_b in the geometry frame of the mesh and modal file, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.origin.y" valueReference="10" causality="parameter" variability="fixed" description="O_b in the geometry frame of the mesh and modal file, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.origin.z" valueReference="11" causality="parameter" variability="fixed" description="O_b in the geometry frame of the mesh and modal file, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry.axes" valueReference="12" causality="parameter" variability="fixed" description="body x y z as signed geometry axes: '-x +y -z' (default) for a geometry frame x nose-&gt;tail, y right, z up, as the packaged wing's; '+x +y +z' if the geometry is in body axes (docs/conventions.md)">
      <String start="-x +y -z"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_source" valueReference="13" causality="parameter" variability="fixed" description="freestream: the air streams past at freestream.V (or Mach) from the direction alpha, beta, fixed in G; the motion inputs (u v w p q r, attitude) add to it (wind tunnel, flutter). inputs: the body moves through still air with the inputs u v w p q r (flight FMU in free or forced_pitch mode)">
      <String start="freestream"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.Mach" valueReference="14" causality="parameter" variability="fixed" description="free-stream Mach number (speed V = Mach a unless freestream.V &gt; 0)">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.altitude" valueReference="15" causality="parameter" variability="fixed" description="altitude of the ISA 1976 atmosphere (0-20 km) giving p, T">
      <Real unit="m" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.p" valueReference="16" causality="parameter" variability="fixed" description="static pressure; &gt; 0 together with freestream.T replaces the ISA values">
      <Real unit="Pa" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.T" valueReference="17" causality="parameter" variability="fixed" description="static temperature; &gt; 0 together with freestream.p replaces the ISA values">
      <Real unit="K" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.V" valueReference="18" causality="parameter" variability="fixed" description="free-stream speed; &gt; 0 replaces Mach a">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.alpha" valueReference="19" causality="parameter" variability="fixed" description="angle of attack of the stream (velocity_source = freestream)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="freestream.beta" valueReference="20" causality="parameter" variability="fixed" description="sideslip angle of the stream (velocity_source = freestream)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="S_ref" valueReference="21" causality="parameter" variability="fixed" description="reference area of the coefficients (&gt; 0; default: the packaged half wing's)">
      <Real unit="m2" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="c_ref" valueReference="22" causality="parameter" variability="fixed" description="reference length of C_m (&gt; 0); also the scale the mesh size is checked against">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="b_ref" valueReference="23" causality="parameter" variability="fixed" description="reference span of C_l and C_n (&gt; 0)">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ref_point.x" valueReference="24" causality="parameter" variability="fixed" description="moment reference point of C_l C_m C_n, body axes relative to O_b, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_point.y" valueReference="25" causality="parameter" variability="fixed" description="moment reference point of C_l C_m C_n, body axes relative to O_b, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ref_point.z" valueReference="26" causality="parameter" variability="fixed" description="moment reference point of C_l C_m C_n, body axes relative to O_b, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].marker" valueReference="27" causality="parameter" variability="fixed" description="wall marker of control surface 1 (empty: none); rotates by delta[1]">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="control[1].hinge.x" valueReference="28" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 1, geometry frame, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].hinge.y" valueReference="29" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 1, geometry frame, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].hinge.z" valueReference="30" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 1, geometry frame, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].axis.x" valueReference="31" causality="parameter" variability="fixed" description="hinge axis direction of control surface 1 (right-hand rule for positive delta), geometry frame, x">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].axis.y" valueReference="32" causality="parameter" variability="fixed" description="hinge axis direction of control surface 1 (right-hand rule for positive delta), geometry frame, y">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control[1].axis.z" valueReference="33" causality="parameter" variability="fixed" description="hinge axis direction of control surface 1 (right-hand rule for positive delta), geometry frame, z">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].marker" valueReference="34" causality="parameter" variability="fixed" description="wall marker of control surface 2 (empty: none); rotates by delta[2]">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="control[2].hinge.x" valueReference="35" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 2, geometry frame, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].hinge.y" valueReference="36" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 2, geometry frame, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].hinge.z" valueReference="37" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 2, geometry frame, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].axis.x" valueReference="38" causality="parameter" variability="fixed" description="hinge axis direction of control surface 2 (right-hand rule for positive delta), geometry frame, x">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].axis.y" valueReference="39" causality="parameter" variability="fixed" description="hinge axis direction of control surface 2 (right-hand rule for positive delta), geometry frame, y">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control[2].axis.z" valueReference="40" causality="parameter" variability="fixed" description="hinge axis direction of control surface 2 (right-hand rule for positive delta), geometry frame, z">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].marker" valueReference="41" causality="parameter" variability="fixed" description="wall marker of control surface 3 (empty: none); rotates by delta[3]">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="control[3].hinge.x" valueReference="42" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 3, geometry frame, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].hinge.y" valueReference="43" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 3, geometry frame, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].hinge.z" valueReference="44" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 3, geometry frame, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].axis.x" valueReference="45" causality="parameter" variability="fixed" description="hinge axis direction of control surface 3 (right-hand rule for positive delta), geometry frame, x">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].axis.y" valueReference="46" causality="parameter" variability="fixed" description="hinge axis direction of control surface 3 (right-hand rule for positive delta), geometry frame, y">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control[3].axis.z" valueReference="47" causality="parameter" variability="fixed" description="hinge axis direction of control surface 3 (right-hand rule for positive delta), geometry frame, z">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].marker" valueReference="48" causality="parameter" variability="fixed" description="wall marker of control surface 4 (empty: none); rotates by delta[4]">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="control[4].hinge.x" valueReference="49" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 4, geometry frame, x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].hinge.y" valueReference="50" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 4, geometry frame, y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].hinge.z" valueReference="51" causality="parameter" variability="fixed" description="a point of the hinge line of control surface 4, geometry frame, z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].axis.x" valueReference="52" causality="parameter" variability="fixed" description="hinge axis direction of control surface 4 (right-hand rule for positive delta), geometry frame, x">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].axis.y" valueReference="53" causality="parameter" variability="fixed" description="hinge axis direction of control surface 4 (right-hand rule for positive delta), geometry frame, y">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="control[4].axis.z" valueReference="54" causality="parameter" variability="fixed" description="hinge axis direction of control surface 4 (right-hand rule for positive delta), geometry frame, z">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="piston.order" valueReference="55" causality="parameter" variability="fixed" description="order of the piston-theory expansion in the normal-wash Mach number (1, 2, 3)">
      <Integer min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="piston.van_dyke" valueReference="56" causality="parameter" variability="fixed" description="multiply the linear term by M/sqrt(M^2-1) (Van Dyke), so that the steady linear lift is Ackeret's; false: classical Lighthill piston theory">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.flux" valueReference="57" causality="parameter" variability="fixed" description="convective flux: roe or ausm+up">
      <String start="roe"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.order" valueReference="58" causality="parameter" variability="fixed" description="spatial order: 1 or 2 (MUSCL, least squares, Venkatakrishnan)">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.cfl" valueReference="59" causality="parameter" variability="fixed" description="steady initialization: initial CFL (ramped to 200)">
      <Real start="5"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.cfl_inner" valueReference="60" causality="parameter" variability="fixed" description="pseudo-time CFL of the dual-time inner iterations">
      <Real start="100"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.max_inner_iterations" valueReference="61" causality="parameter" variability="fixed" description="inner iterations per physical step (limit)">
      <Integer min="1" start="30"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.residual_drop" valueReference="62" causality="parameter" variability="fixed" description="inner iterations stop when the residual has fallen by this many decades">
      <Real start="3"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.steady_iterations" valueReference="63" causality="parameter" variability="fixed" description="iterations of the steady initialization (limit)">
      <Integer min="0" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.steady_residual_drop" valueReference="64" causality="parameter" variability="fixed" description="decades of residual drop that end the steady initialization">
      <Real start="6"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.linear_solver" valueReference="65" causality="parameter" variability="fixed" description="implicit pseudo-time solver: lusgs (matrix-free LU-SGS) or implicit (first-order block Jacobian, ILU(0)-preconditioned FGMRES, adaptive CFL: 3 decades in a few inner iterations at a flutter time step, docs/aero.md)">
      <String start="lusgs"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.threads" valueReference="66" causality="parameter" variability="fixed" description="threads of the flow solver (results do not depend on it)">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.sharp_edge_angle" valueReference="67" causality="parameter" variability="fixed" description="euler: wall nodes where the wall turns by more than this angle (between adjacent faces; [0, pi)) are split, one control volume per side of the edge and one behind a knife edge, moving with the node (docs/aero.md, 'Drag at sharp edges'); 0: off">
      <Real unit="rad" displayUnit="deg" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="numerics.wall_pressure" valueReference="68" causality="parameter" variability="fixed" description="euler: pressure of the slip-wall flux and of the loads on each dual-face share: nodal (the node's) or reconstructed (the second-order reconstruction to the share)">
      <String start="nodal"/>
    </ScalarVariable>
    <ScalarVariable name="output.directory" valueReference="69" causality="parameter" variability="fixed" description="directory for VTU snapshots and the surface-pressure CSV (empty: none)">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="output.interval" valueReference="70" causality="parameter" variability="fixed" description="write every this many steps (0: only at initialization)">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="restart_file" valueReference="71" causality="parameter" variability="fixed" description="euler: flow state written by an earlier run (empty: converge the steady flow at initialization)">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="72" causality="input" variability="continuous" description="position of O_b in G, x (z down)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="73" causality="input" variability="continuous" description="position of O_b in G, y (z down)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="74" causality="input" variability="continuous" description="position of O_b in G, z (z down)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="75" causality="input" variability="continuous" description="roll angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="76" causality="input" variability="continuous" description="pitch angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="77" causality="input" variability="continuous" description="yaw angle (Euler 3-2-1)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="78" causality="input" variability="continuous" description="body velocity of O_b, x">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="79" causality="input" variability="continuous" description="body velocity of O_b, y">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="80" causality="input" variability="continuous" description="body velocity of O_b, z">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="81" causality="input" variability="continuous" description="body angular velocity, x">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="82" causality="input" variability="continuous" description="body angular velocity, y">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="83" causality="input" variability="continuous" description="body angular velocity, z">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[1]" valueReference="84" causality="input" variability="continuous" description="modal coordinate 1 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[2]" valueReference="85" causality="input" variability="continuous" description="modal coordinate 2 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[3]" valueReference="86" causality="input" variability="continuous" description="modal coordinate 3 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[4]" valueReference="87" causality="input" variability="continuous" description="modal coordinate 4 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[5]" valueReference="88" causality="input" variability="continuous" description="modal coordinate 5 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[6]" valueReference="89" causality="input" variability="continuous" description="modal coordinate 6 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[7]" valueReference="90" causality="input" variability="continuous" description="modal coordinate 7 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[8]" valueReference="91" causality="input" variability="continuous" description="modal coordinate 8 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[9]" valueReference="92" causality="input" variability="continuous" description="modal coordinate 9 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[10]" valueReference="93" causality="input" variability="continuous" description="modal coordinate 10 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[11]" valueReference="94" causality="input" variability="continuous" description="modal coordinate 11 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[12]" valueReference="95" causality="input" variability="continuous" description="modal coordinate 12 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[13]" valueReference="96" causality="input" variability="continuous" description="modal coordinate 13 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[14]" valueReference="97" causality="input" variability="continuous" description="modal coordinate 14 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[15]" valueReference="98" causality="input" variability="continuous" description="modal coordinate 15 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta[16]" valueReference="99" causality="input" variability="continuous" description="modal coordinate 16 (structure FMU)">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[1]" valueReference="100" causality="input" variability="continuous" description="modal velocity 1 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[2]" valueReference="101" causality="input" variability="continuous" description="modal velocity 2 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[3]" valueReference="102" causality="input" variability="continuous" description="modal velocity 3 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[4]" valueReference="103" causality="input" variability="continuous" description="modal velocity 4 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[5]" valueReference="104" causality="input" variability="continuous" description="modal velocity 5 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[6]" valueReference="105" causality="input" variability="continuous" description="modal velocity 6 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[7]" valueReference="106" causality="input" variability="continuous" description="modal velocity 7 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[8]" valueReference="107" causality="input" variability="continuous" description="modal velocity 8 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[9]" valueReference="108" causality="input" variability="continuous" description="modal velocity 9 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[10]" valueReference="109" causality="input" variability="continuous" description="modal velocity 10 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[11]" valueReference="110" causality="input" variability="continuous" description="modal velocity 11 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[12]" valueReference="111" causality="input" variability="continuous" description="modal velocity 12 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[13]" valueReference="112" causality="input" variability="continuous" description="modal velocity 13 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[14]" valueReference="113" causality="input" variability="continuous" description="modal velocity 14 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[15]" valueReference="114" causality="input" variability="continuous" description="modal velocity 15 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="eta_dot[16]" valueReference="115" causality="input" variability="continuous" description="modal velocity 16 (structure FMU)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[1]" valueReference="116" causality="input" variability="continuous" description="deflection of control surface 1 about its hinge axis">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[2]" valueReference="117" causality="input" variability="continuous" description="deflection of control surface 2 about its hinge axis">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[3]" valueReference="118" causality="input" variability="continuous" description="deflection of control surface 3 about its hinge axis">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delta[4]" valueReference="119" causality="input" variability="continuous" description="deflection of control surface 4 about its hinge axis">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero.x" valueReference="120" causality="output" variability="continuous" description="aerodynamic force on the vehicle, body axes, x">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero.y" valueReference="121" causality="output" variability="continuous" description="aerodynamic force on the vehicle, body axes, y">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_aero.z" valueReference="122" causality="output" variability="continuous" description="aerodynamic force on the vehicle, body axes, z">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M_aero.x" valueReference="123" causality="output" variability="continuous" description="aerodynamic moment about O_b, body axes, x">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_aero.y" valueReference="124" causality="output" variability="continuous" description="aerodynamic moment about O_b, body axes, y">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_aero.z" valueReference="125" causality="output" variability="continuous" description="aerodynamic moment about O_b, body axes, z">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="C_L" valueReference="126" causality="output" variability="continuous" description="lift coefficient (normal to the stream in the x-z plane of the stream axes)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="C_D" valueReference="127" causality="output" variability="continuous" description="drag coefficient (along the stream)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="C_Y" valueReference="128" causality="output" variability="continuous" description="side-force coefficient (body y)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="C_l" valueReference="129" causality="output" variability="continuous" description="rolling-moment coefficient about ref_point (body x, b_ref)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="C_m" valueReference="130" causality="output" variability="continuous" description="pitching-moment coefficient about ref_point (body y, c_ref)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="C_n" valueReference="131" causality="output" variability="continuous" description="yawing-moment coefficient about ref_point (body z, b_ref)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[1]" valueReference="132" causality="output" variability="continuous" description="generalized aerodynamic force of mode 1">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[2]" valueReference="133" causality="output" variability="continuous" description="generalized aerodynamic force of mode 2">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[3]" valueReference="134" causality="output" variability="continuous" description="generalized aerodynamic force of mode 3">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[4]" valueReference="135" causality="output" variability="continuous" description="generalized aerodynamic force of mode 4">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[5]" valueReference="136" causality="output" variability="continuous" description="generalized aerodynamic force of mode 5">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[6]" valueReference="137" causality="output" variability="continuous" description="generalized aerodynamic force of mode 6">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[7]" valueReference="138" causality="output" variability="continuous" description="generalized aerodynamic force of mode 7">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[8]" valueReference="139" causality="output" variability="continuous" description="generalized aerodynamic force of mode 8">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[9]" valueReference="140" causality="output" variability="continuous" description="generalized aerodynamic force of mode 9">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[10]" valueReference="141" causality="output" variability="continuous" description="generalized aerodynamic force of mode 10">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[11]" valueReference="142" causality="output" variability="continuous" description="generalized aerodynamic force of mode 11">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[12]" valueReference="143" causality="output" variability="continuous" description="generalized aerodynamic force of mode 12">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[13]" valueReference="144" causality="output" variability="continuous" description="generalized aerodynamic force of mode 13">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[14]" valueReference="145" causality="output" variability="continuous" description="generalized aerodynamic force of mode 14">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[15]" valueReference="146" causality="output" variability="continuous" description="generalized aerodynamic force of mode 15">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Q[16]" valueReference="147" causality="output" variability="continuous" description="generalized aerodynamic force of mode 16">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Mach" valueReference="148" causality="output" variability="continuous" description="Mach number of the air relative to O_b">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q_dyn" valueReference="149" causality="output" variability="continuous" description="dynamic pressure of the air relative to O_b">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="inner_iterations" valueReference="150" causality="output" variability="discrete" description="inner iterations of the last step (0 for piston)">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="residual_drop" valueReference="151" causality="output" variability="continuous" description="decades the residual fell in the last step's inner iterations (0 for piston)">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="min_cell_quality" valueReference="152" causality="output" variability="continuous" description="euler: (180 deg - largest cell dihedral angle) of the deformed grid over that of the initial mesh (1: as the initial mesh, 0: a flat cell); 1 for piston">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
