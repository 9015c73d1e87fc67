#!/usr/bin/env python3
"""Authoring aid for modelDescriptions/flight.xml (the XML is the source of truth the build reads).

Variables are listed once here; the script numbers them (valueReference = index, 1-based), and
writes ModelStructure consistently (every output in <Outputs> and <InitialUnknowns>, ascending
index, direct-feedthrough dependencies on the inputs). After editing, run
  python3 fmu_flight/tools/write_flight_xml.py modelDescriptions/flight.xml
and review the diff; then validate with xmllint against the FMI 2.0 schema.
"""
import os
import sys

DEG = "57.29577951308232"
UNITS = [
    ("m", 'm="1"', None), ("s", 's="1"', None), ("kg", 'kg="1"', None),
    ("rad", 'rad="1"', ("deg", DEG)), ("m/s", 'm="1" s="-1"', ("km/h", "3.6")),
    ("m/s2", 'm="1" s="-2"', None), ("rad/s", 'rad="1" s="-1"', ("deg/s", DEG)),
    ("rad/s2", 'rad="1" s="-2"', ("deg/s2", DEG)), ("N", 'kg="1" m="1" s="-2"', None),
    ("N.m", 'kg="1" m="2" s="-2"', None), ("J", 'kg="1" m="2" s="-2"', None),
    ("Pa", 'kg="1" m="-1" s="-2"', ("kPa", "0.001")), ("K", 'K="1"', None),
    ("kg/m3", 'kg="1" m="-3"', None), ("kg.m2", 'kg="1" m="2"', None),
]
DISPLAY = {"rad": "deg", "rad/s": "deg/s", "rad/s2": "deg/s2"}

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "fmi2", "tools"))
from model_description import Variables, write  # noqa: E402  (the writer shared by the FMUs)

VARS = Variables()
par, inp, out = VARS.par, VARS.inp, VARS.out


# --- parameters ---
par("mass", "1", "kg", "total mass m (> 0)", extra='min="0"')
for ax, s in (("xx", "1"), ("yy", "1"), ("zz", "1")):
    par(f"I_{ax}", s, "kg.m2", f"moment of inertia I_{ax} about O_b, body axes")
for ax in ("xy", "xz", "yz"):
    par(f"I_{ax}", "0", "kg.m2",
        f"product of inertia I_{ax} = int {ax[0]} {ax[1]} dm about O_b (the tensor carries -I_{ax})")
for c in "xyz":
    par(f"r_cg.{c}", "0", "m", f"centre of mass relative to O_b, body {c} (e.g. L/2 for a bar hinged at O_b)")
par("dof_mode", "0", None, "0 free (6-DOF), 1 longitudinal (x, z, pitch), 2 pitch_only (about body y, centre of "
    "mass fixed), 3 forced_pitch (theta = alpha0 + alpha_m sin(omega_f t)), 4 hinge (revolute joint: rotation "
    "about hinge_axis through fixed O_b), 5 clamped (no rigid motion), 6 ball (ball joint: 3 rotations about fixed O_b)",
    typ="Integer", extra='min="0" max="6"')
par("init.x", "0", "m", "initial position of O_b in G, x (north/forward)")
par("init.y", "0", "m", "initial position of O_b in G, y (east/right)")
par("init.z", "-1000", "m", "initial position of O_b in G, z (down: altitude = -z)")
par("init.phi", "0", "rad", "initial roll angle (Euler 3-2-1)")
par("init.theta", "0", "rad", "initial pitch angle (Euler 3-2-1; ignored in forced_pitch)")
par("init.psi", "0", "rad", "initial yaw angle (Euler 3-2-1)")
par("init.u", "100", "m/s", "initial body velocity of O_b, x (in forced_pitch its magnitude with v, w is the level-flight speed)")
par("init.v", "0", "m/s", "initial body velocity of O_b, y")
par("init.w", "0", "m/s", "initial body velocity of O_b, z")
par("init.p", "0", "rad/s", "initial roll rate (body x)")
par("init.q", "0", "rad/s", "initial pitch rate (body y)")
par("init.r", "0", "rad/s", "initial yaw rate (body z)")
par("alpha0", "0", "rad", "forced_pitch: mean angle of attack")
par("alpha_m", "0", "rad", "forced_pitch: amplitude of the angle of attack")
par("omega_f", "0", "rad/s", "forced_pitch: circular frequency, alpha(t) = alpha0 + alpha_m sin(omega_f t), t absolute")
par("gravity", "true", None, "gravity on (true) or off", typ="Boolean")
par("g", "9.80665", "m/s2", "gravitational acceleration along +z of G")
par("integrator", "0", None, "0 classical RK4 with n_substeps fixed sub-steps per communication step, "
    "1 adaptive ERK (ARKODE default order 4) with rtol/atol", typ="Integer", extra='min="0" max="1"')
par("n_substeps", "10", None, "RK4 sub-steps per communication step (>= 1)", typ="Integer", extra='min="1"')
par("rtol", "1e-8", None, "adaptive integrator: relative tolerance (> 0)")
par("atol", "1e-10", None, "adaptive integrator: absolute tolerance (> 0, SI units of each state)")
# --- inputs ---
for c in "xyz":
    inp(f"F_aero.{c}", "N", f"aerodynamic force at O_b, body {c}")
for c in "xyz":
    inp(f"M_aero.{c}", "N.m", f"aerodynamic moment about O_b, body {c}")
for c in "xyz":
    inp(f"F_el.{c}", "N", f"elastic inertial force from the structure (eta terms of dp/dt, moved to the right-hand side), body {c}")
for c in "xyz":
    inp(f"M_el.{c}", "N.m", f"elastic inertial moment about O_b from the structure (eta terms of dh/dt), body {c}")
inp("delta_e", "rad", "elevator (pitch control) command, passed through to control.delta_e")
inp("delta_a", "rad", "aileron (roll control) command, passed through to control.delta_a")
inp("delta_r", "rad", "rudder (yaw control) command, passed through to control.delta_r")
LOADS = [f"{n}.{c}" for n in ("F_aero", "M_aero", "F_el", "M_el") for c in "xyz"]
# --- outputs ---
for c in "xyz":
    out(c, "m", f"position of O_b in G, {c} (z down)")
out("phi", "rad", "roll angle (Euler 3-2-1)")
out("theta", "rad", "pitch angle (Euler 3-2-1)")
out("psi", "rad", "yaw angle (Euler 3-2-1)")
for c, d in (("w", "scalar part"), ("x", "x"), ("y", "y"), ("z", "z")):
    out(f"quat.{c}", None, f"attitude quaternion body -> G, {d}")
for n, d in (("u", "x"), ("v", "y"), ("w", "z")):
    out(n, "m/s", f"body velocity of O_b, {d}")
for n, d in (("p", "x"), ("q", "y"), ("r", "z")):
    out(n, "rad/s", f"body angular velocity, {d}")
for n, d in (("u_dot", "u"), ("v_dot", "v"), ("w_dot", "w")):
    out(n, "m/s2", f"time derivative of the body component {d}", deps=LOADS)
for n, d in (("p_dot", "p"), ("q_dot", "q"), ("r_dot", "r")):
    out(n, "rad/s2", f"time derivative of the body component {d}", deps=LOADS)
out("alpha", "rad", "angle of attack atan2(w, u)")
out("beta", "rad", "sideslip angle asin(v/|V|)")
out("V", "m/s", "airspeed |V_c| (no wind)")
out("Mach", None, "Mach number |V_c| / a_sound")
out("q_dyn", "Pa", "dynamic pressure rho |V_c|^2 / 2")
out("altitude", "m", "geometric altitude -z")
out("rho", "kg/m3", "ISA 1976 air density at the altitude")
out("T", "K", "ISA 1976 temperature at the altitude")
out("p_atm", "Pa", "ISA 1976 static pressure at the altitude")
out("a_sound", "m/s", "ISA 1976 speed of sound at the altitude")
out("atmosphere_in_range", None, "false when the altitude is outside 0-20 km (atmosphere clamped to the limit)",
    typ="Boolean", variability="discrete")
for c in "xyz":
    out(f"g_body.{c}", "m/s2", f"gravity in body axes, {c}")
for c in "xyz":
    out(f"F_constraint.{c}", "N", f"force the dof-mode constraints apply at O_b, body {c} (0 in free)", deps=LOADS)
for c in "xyz":
    out(f"M_constraint.{c}", "N.m", f"moment about O_b the dof-mode constraints apply, body {c} (0 in free)", deps=LOADS)
out("M_drive", "N.m", "driving pitch moment of forced_pitch, = M_constraint.y (I_yy theta_ddot - M_aero.y for "
    "r_cg = 0 and no elastic loads)", deps=LOADS)
out("kinetic_energy", "J", "rigid-body kinetic energy 1/2 [V_c; omega]^T M6 [V_c; omega]")
out("potential_energy", "J", "potential of gravity -m g z_cg (0 with gravity off)")
for c in "xyz":
    out(f"R_cg.{c}", "m", f"centre of mass in G, {c}")
for n in ("delta_e", "delta_a", "delta_r"):
    out(f"control.{n}", "rad", f"pass-through of the input {n} (for the aero FMU)", deps=[n])
# Appended after the first release's variables so that their value references stay the same.
for c, start in (("x", "0"), ("y", "1"), ("z", "0")):
    par(f"hinge_axis.{c}", start, None, f"dof_mode 4 (hinge): joint axis through O_b, body {c} component "
        "(any nonzero length; init.p/q/r must be along it)")


HEADER = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    '<!-- FlexFlight flight FMU. Source of truth of the FMU\'s variables (the build generates the value-reference',
    '     table from it). Authored with fmu_flight/tools/write_flight_xml.py; frames and signs: docs/conventions.md. -->',
    '<fmiModelDescription fmiVersion="2.0" modelName="flight" guid="{5f0c2a7e-9b3d-4e1a-8c6f-f11e0a2b3c4d}"',
    '  description="FlexFlight flight mechanics: rigid-body 6-DOF in quasi-coordinates (body axes) with centre-of-mass '
    'offset, elastic inertial loads, ISA 1976 atmosphere, constrained dof modes; ARKODE ERK integration"',
    '  author="FlexFlight" version="0.1.0" generationTool="FlexFlight" variableNamingConvention="structured"'
    ' numberOfEventIndicators="0">',
    '  <CoSimulation modelIdentifier="flight" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"',
    '    canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"'
    ' canBeInstantiatedOnlyOncePerProcess="false"',
    '    canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"'
    ' providesDirectionalDerivative="false"/>',
]


def main(path):
    INDEX = VARS.index()
    write(path, VARS, header=HEADER,
          units=UNITS, display=DISPLAY,
          log_categories=(("logEvents", "initialization, parameter summary, requested ends"),
                          ("logStatusWarning", "warnings (e.g. altitude outside the ISA range)"),
                          ("logStatusDiscard", "steps discarded"), ("logStatusError", "errors, naming the variable or call"),
                          ("logStatusFatal", "fatal errors"), ("logAll", "everything")),
          default_experiment='startTime="0" stopTime="10" stepSize="0.01"',
          index_comments=True, quote_start=False,
          output_dependencies=lambda i, v: " ".join(str(INDEX[d]) for d in v[7]) if isinstance(v[7], list) else "",
          # Initial values depend on the parameters (and dof_mode); only the pass-throughs have a
          # dependency set that is exactly known. No attribute = depends on all knowns.
          initial_dependencies=lambda i, v: str(INDEX[v[7][0]]) if v[0].startswith("control.") else None)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "modelDescriptions/flight.xml")
