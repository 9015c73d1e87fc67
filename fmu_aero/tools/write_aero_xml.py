#!/usr/bin/env python3
"""Authoring aid for modelDescriptions/aero.xml (the XML is the source of truth the build reads).

Variables are listed once here; the script numbers them (valueReference = index, 1-based) and
writes ModelStructure (every output in <Outputs> and <InitialUnknowns>, no dependency lists: the
piston model's loads depend directly on the motion inputs, the CFD model's on its flow state, so
"all knowns" is the only declaration true for both). Names match flight.xml and structure.xml so
that scenarios connect by name. After editing, run
  python3 fmu_aero/tools/write_aero_xml.py modelDescriptions/aero.xml
and review the diff (`flexflight check build/fmus/aero.fmu` validates the schema and the rules).
"""
import os
import sys

N_MODES = 16     # fixed maximum, as in structure.xml
N_CONTROLS = 4   # control surfaces
DEG = "57.29577951308232"
UNITS = [
    ("m", 'm="1"', None), ("m2", 'm="2"', None), ("rad", 'rad="1"', ("deg", DEG)),
    ("m/s", 'm="1" s="-1"', None), ("rad/s", 'rad="1" s="-1"', ("deg/s", DEG)),
    ("1/s", 's="-1"', None), ("N", 'kg="1" m="1" s="-2"', None), ("N.m", 'kg="1" m="2" s="-2"', None),
    ("Pa", 'kg="1" m="-1" s="-2"', ("kPa", "0.001")), ("K", 'K="1"', None),
]
DISPLAY = {"rad": "deg", "rad/s": "deg/s"}

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "fmi2", "tools"))
from model_description import Variables, write  # noqa: E402  (the writer shared by the FMUs)

VARS = Variables()
par, inp, out = VARS.par, VARS.inp, VARS.out


# --- parameters: model and files ---
par("model", "piston", None, "aerodynamic model: piston (third-order piston theory on the wall, default) or euler "
    "(finite-volume Euler CFD, dual time stepping)", typ="String")
par("mesh_file", "plate_wing.msh", None, "Gmsh 4.1 volume mesh (geometry frame); a relative path is looked up in "
    "the FMU's resources folder, then the working directory", typ="String")
par("markers.wall", "wall", None, "comma-separated wall markers (physical surfaces): the surface that carries the "
    "loads, moves with the body, deforms with the modes", typ="String")
par("markers.farfield", "farfield", None, "comma-separated far-field markers (euler: characteristic boundary)",
    typ="String")
par("markers.symmetry", "symmetry", None, "comma-separated symmetry-plane markers (euler)", typ="String")
par("modal_file", "plate_wing.modal", None, "modal model file (docs/structure.md; the structure FMU's file); "
    "empty: rigid body, Q = 0", typ="String")
par("n_modes", "4", None, "number of live modes (0..16, at most the file's; 0: rigid wall); Q[k] beyond are 0",
    typ="Integer", extra='min="0" max="16"')
par("transfer", "rigid_link", None, "displacement/load transfer from the structural nodes to the wall: rigid_link "
    "(each wall node follows the nearest structural node's translation and rotation) or tps (thin-plate/radial "
    "spline; a beam model gets satellite points at +-c_ref/2)", typ="String")
for c in "xyz":
    par(f"geometry.origin.{c}", "0", "m", f"O_b in the geometry frame of the mesh and modal file, {c}")
par("geometry.axes", "-x +y -z", None, "body x y z as signed geometry axes: '-x +y -z' (default) for a geometry "
    "frame x nose->tail, y right, z up, as the packaged wing's; '+x +y +z' if the geometry is in body axes "
    "(docs/conventions.md)", typ="String")
# --- free stream ---
par("velocity_source", "freestream", None, "freestream: the air streams past at freestream.V (or Mach) from the "
    "direction alpha, beta, fixed in G; the motion inputs (u v w p q r, attitude) add to it (wind tunnel, "
    "flutter). inputs: the body moves through still air with the inputs u v w p q r (flight FMU in free or "
    "forced_pitch mode)", typ="String")
par("freestream.Mach", "2", None, "free-stream Mach number (speed V = Mach a unless freestream.V > 0)")
par("freestream.altitude", "10000", "m", "altitude of the ISA 1976 atmosphere (0-20 km) giving p, T")
par("freestream.p", "0", "Pa", "static pressure; > 0 together with freestream.T replaces the ISA values")
par("freestream.T", "0", "K", "static temperature; > 0 together with freestream.p replaces the ISA values")
par("freestream.V", "0", "m/s", "free-stream speed; > 0 replaces Mach a")
par("freestream.alpha", "0", "rad", "angle of attack of the stream (velocity_source = freestream)")
par("freestream.beta", "0", "rad", "sideslip angle of the stream (velocity_source = freestream)")
# --- reference values of the coefficients ---
par("S_ref", "0.3", "m2", "reference area of the coefficients (> 0; default: the packaged half wing's)")
par("c_ref", "0.3", "m", "reference length of C_m (> 0); also the scale the mesh size is checked against")
par("b_ref", "1", "m", "reference span of C_l and C_n (> 0)")
for c in "xyz":
    par(f"ref_point.{c}", "0", "m", f"moment reference point of C_l C_m C_n, body axes relative to O_b, {c}")
# --- control surfaces ---
for k in range(1, N_CONTROLS + 1):
    par(f"control[{k}].marker", "", None, f"wall marker of control surface {k} (empty: none); rotates by delta[{k}]",
        typ="String")
    for c in "xyz":
        par(f"control[{k}].hinge.{c}", "0", "m", f"a point of the hinge line of control surface {k}, geometry frame, {c}")
    for c in "xyz":
        par(f"control[{k}].axis.{c}", "1" if c == "y" else "0", None,
            f"hinge axis direction of control surface {k} (right-hand rule for positive delta), geometry frame, {c}")
# --- piston theory ---
par("piston.order", "3", None, "order of the piston-theory expansion in the normal-wash Mach number (1, 2, 3)",
    typ="Integer", extra='min="1" max="3"')
par("piston.van_dyke", "true", None, "multiply the linear term by M/sqrt(M^2-1) (Van Dyke), so that the steady "
    "linear lift is Ackeret's; false: classical Lighthill piston theory", typ="Boolean")
# --- CFD numerics ---
par("numerics.flux", "roe", None, "convective flux: roe or ausm+up", typ="String")
par("numerics.order", "2", None, "spatial order: 1 or 2 (MUSCL, least squares, Venkatakrishnan)", typ="Integer",
    extra='min="1" max="2"')
par("numerics.cfl", "5", None, "steady initialization: initial CFL (ramped to 200)")
par("numerics.cfl_inner", "100", None, "pseudo-time CFL of the dual-time inner iterations")
par("numerics.max_inner_iterations", "30", None, "inner iterations per physical step (limit)", typ="Integer",
    extra='min="1"')
par("numerics.residual_drop", "3", None, "inner iterations stop when the residual has fallen by this many decades")
par("numerics.steady_iterations", "2000", None, "iterations of the steady initialization (limit)", typ="Integer",
    extra='min="0"')
par("numerics.steady_residual_drop", "6", None, "decades of residual drop that end the steady initialization")
par("numerics.linear_solver", "lusgs", None, "implicit pseudo-time solver: lusgs (matrix-free LU-SGS) or implicit "
    "(first-order block Jacobian, ILU(0)-preconditioned FGMRES, adaptive CFL: 3 decades in a few inner iterations "
    "at a flutter time step, docs/aero.md)", typ="String")
par("numerics.threads", "1", None, "threads of the flow solver (results do not depend on it)", typ="Integer",
    extra='min="1"')
par("numerics.sharp_edge_angle", "0", "rad", "euler: wall nodes where the wall turns by more than this angle "
    "(between adjacent faces; [0, pi)) are split, one control volume per side of the edge and one behind a knife "
    "edge, moving with the node (docs/aero.md, 'Drag at sharp edges'); 0: off", extra='min="0"')
par("numerics.wall_pressure", "nodal", None, "euler: pressure of the slip-wall flux and of the loads on each "
    "dual-face share: nodal (the node's) or reconstructed (the second-order reconstruction to the share)",
    typ="String")
par("output.directory", "", None, "directory for VTU snapshots and the surface-pressure CSV (empty: none)",
    typ="String")
par("output.interval", "0", None, "write every this many steps (0: only at initialization)", typ="Integer",
    extra='min="0"')
par("restart_file", "", None, "euler: flow state written by an earlier run (empty: converge the steady flow at "
    "initialization)", typ="String")
# --- inputs (names of the flight and structure outputs) ---
for c in "xyz":
    inp(c, "m", f"position of O_b in G, {c} (z down)")
inp("phi", "rad", "roll angle (Euler 3-2-1)")
inp("theta", "rad", "pitch angle (Euler 3-2-1)")
inp("psi", "rad", "yaw angle (Euler 3-2-1)")
for n, d in (("u", "x"), ("v", "y"), ("w", "z")):
    inp(n, "m/s", f"body velocity of O_b, {d}")
for n, d in (("p", "x"), ("q", "y"), ("r", "z")):
    inp(n, "rad/s", f"body angular velocity, {d}")
for k in range(1, N_MODES + 1):
    inp(f"eta[{k}]", None, f"modal coordinate {k} (structure FMU)")
for k in range(1, N_MODES + 1):
    inp(f"eta_dot[{k}]", "1/s", f"modal velocity {k} (structure FMU)")
for k in range(1, N_CONTROLS + 1):
    inp(f"delta[{k}]", "rad", f"deflection of control surface {k} about its hinge axis")
# --- outputs ---
for c in "xyz":
    out(f"F_aero.{c}", "N", f"aerodynamic force on the vehicle, body axes, {c}")
for c in "xyz":
    out(f"M_aero.{c}", "N.m", f"aerodynamic moment about O_b, body axes, {c}")
out("C_L", None, "lift coefficient (normal to the stream in the x-z plane of the stream axes)")
out("C_D", None, "drag coefficient (along the stream)")
out("C_Y", None, "side-force coefficient (body y)")
out("C_l", None, "rolling-moment coefficient about ref_point (body x, b_ref)")
out("C_m", None, "pitching-moment coefficient about ref_point (body y, c_ref)")
out("C_n", None, "yawing-moment coefficient about ref_point (body z, b_ref)")
for k in range(1, N_MODES + 1):
    out(f"Q[{k}]", None, f"generalized aerodynamic force of mode {k}")
out("Mach", None, "Mach number of the air relative to O_b")
out("q_dyn", "Pa", "dynamic pressure of the air relative to O_b")
out("inner_iterations", None, "inner iterations of the last step (0 for piston)", typ="Integer", variability="discrete")
out("residual_drop", None, "decades the residual fell in the last step's inner iterations (0 for piston)")
out("min_cell_quality", None, "euler: (180 deg - largest cell dihedral angle) of the deformed grid over that of the initial mesh (1: as the initial mesh, 0: a flat cell); 1 for piston")


HEADER = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    '<!-- FlexFlight aero FMU. Source of truth of the FMU\'s variables (the build generates the value-reference',
    '     table from it). Authored with fmu_aero/tools/write_aero_xml.py; frames and signs: docs/conventions.md. -->',
    '<fmiModelDescription fmiVersion="2.0" modelName="aero" guid="{2dec4350-3145-4fbd-8f73-c6c9c1661b36}"',
    '  description="FlexFlight aerodynamics: third-order piston theory or finite-volume Euler CFD on the vehicle\'s '
    'wall, moving with the flight state and deforming with the structure\'s modes; loads in body axes about O_b '
    'and generalized forces"',
    '  author="FlexFlight" version="0.1.0" generationTool="FlexFlight" variableNamingConvention="structured"'
    ' numberOfEventIndicators="0">',
    '  <CoSimulation modelIdentifier="aero" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"',
    '    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"'
    ' canBeInstantiatedOnlyOncePerProcess="false"',
    '    canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"'
    ' providesDirectionalDerivative="false"/>',
]


def main(path):
    write(path, VARS, header=HEADER,
          units=UNITS, display=DISPLAY,
          log_categories=(("logEvents", "initialization, parameter summary"),
                          ("logStatusWarning", "warnings (e.g. piston theory below Mach 1.3)"),
                          ("logStatusDiscard", "steps discarded (divergence, inverted cell; the state before the step is kept)"),
                          ("logStatusError", "errors, naming the parameter, file or marker"),
                          ("logStatusFatal", "fatal errors"), ("logAll", "everything")),
          default_experiment='startTime="0" stopTime="1" stepSize="0.001"')


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "modelDescriptions/aero.xml")
