#!/usr/bin/env python3
"""Geometrically nonlinear CalculiX references (issue 13): deck generator, runner, .dat parser.

Two cases, each a planar beam of B32 elements (quadratic beams, expanded by CalculiX into C3D20R
bricks), *DYNAMIC with NLGEOM, fixed increments (DIRECT), Hilber-Hughes-Taylor alpha = 0 (the
trapezoidal rule: no numerical damping; --alpha to change):

  pendulum  the flexible pendulum of Chen, He & Tian (2025) Sec. 3.1 (../shared/data/pendulum):
            L 1.8 m, A 2.5 cm^2, I 0.13 cm^4 (RECT section b x h with b h = A, b h^3/12 = I),
            E 68.95 GPa, nu 0 (beam theory has no anticlastic stiffening of the section), rho
            2766.67 kg/m^3, revolute hinge at A about y (translations and the rotations about x
            and z of the root node fixed), gravity 9.81 m/s^2 along +z (*DLOAD GRAV), released
            horizontal from rest, undeformed, 1.5 s.
  spinup    the spin-up beam (bending in x-y) of Kane, Ryan & Banerjee (1987): L 10 m, rhoA 1.2 kg/m, EI 14 000
            N m^2, EA 2.8e7 N (as tests/unit/structure/stiffening_tests.cpp), clamped to a hub of
            zero radius whose rotation about z is prescribed (*BOUNDARY on the root node's
            rotation 6 with an *AMPLITUDE of Omega_s/T_s (t - T_s/(2 pi) sin(2 pi t/T_s)), then
            Omega_s t - Omega_s T_s / 2), no gravity.

Output per increment (*NODE PRINT of the beam nodes to the .dat file) is reduced to the tip
deflection relative to the root tangent (the root tangent from the quadratic first element,
(-3 x1 + 4 x2 - x3) / l), the bar's angle and, for the pendulum, the horizontal position of the
centre of mass (Simpson weights of the quadratic elements), written as CSV with a provenance
header. The parser refuses any file it does not understand (ValueError naming file and line).

  python3 tests/calculix/ccx_reference.py pendulum --elements 40 --dt 5e-4 --work build/calculix \\
      --out tests/data/calculix/pendulum_tip.csv
  python3 tests/calculix/ccx_reference.py pendulum --work build/calculix --check tests/data/calculix/pendulum_tip.csv

(the second: the mesh and step convergence study, STUDIES below; ctest -L calculix)
"""
import argparse
import datetime
import math
import os
import re
import subprocess
import sys

# --- the cases -------------------------------------------------------------------------------


class Beam:
    """A straight planar beam along x from the origin, RECT section b (along y) x h (along z)."""

    def __init__(self, L, E, rho, A, I, nu=0.0):
        self.L, self.E, self.rho, self.nu = L, E, rho, nu
        self.h = math.sqrt(12.0 * I / A)
        self.b = A / self.h


PENDULUM = dict(beam=Beam(L=1.8, E=68.95e9, rho=2766.67, A=2.5e-4, I=0.13e-8), g=9.81, t_end=1.5)
# Kane et al.: EI 14 000 N m^2 and rhoA 1.2 kg/m with E 7e10, rho 3000: A 4e-4, I 2e-7.
SPINUP = dict(beam=Beam(L=10.0, E=7e10, rho=3000.0, A=4e-4, I=2e-7), omega_s=6.0, t_s=15.0, t_end=20.0)


def spin_angle(t, omega_s, t_s):
    """Hub angle of the spin-up profile Omega(t) = Omega_s/T_s (t - T_s/(2 pi) sin(2 pi t/T_s))."""
    if t <= t_s:
        return omega_s / t_s * (t * t / 2 + (t_s / (2 * math.pi)) ** 2 * (math.cos(2 * math.pi * t / t_s) - 1))
    return omega_s * (t - t_s / 2)


def deck(case, elements, dt, alpha, every, t_end=None):
    """The CalculiX input deck (a string) of a case."""
    p = PENDULUM if case == "pendulum" else SPINUP
    beam = p["beam"]
    t_end = t_end or p["t_end"]
    n_nodes = 2 * elements + 1
    out = ["*HEADING", f"FlexFlight issue 13 reference: {case}, {elements} B32, dt {dt:g}, alpha {alpha:g}", "*NODE"]
    for i in range(n_nodes):
        out.append(f"{i + 1},{beam.L * i / (n_nodes - 1):.15g},0,0")
    out.append("*ELEMENT,TYPE=B32,ELSET=EBEAM")
    for e in range(elements):
        out.append(f"{e + 1},{2 * e + 1},{2 * e + 2},{2 * e + 3}")
    out.append("*NSET,NSET=NBEAM")
    out.extend(",".join(str(k) for k in range(i, min(i + 16, n_nodes + 1))) for i in range(1, n_nodes + 1, 16))
    out += ["*MATERIAL,NAME=MAT", "*ELASTIC", f"{beam.E:.15g},{beam.nu:g}", "*DENSITY", f"{beam.rho:.15g}",
            "*BEAM SECTION,ELSET=EBEAM,MATERIAL=MAT,SECTION=RECT", f"{beam.b:.15g},{beam.h:.15g}",
            # section 1-axis (width b): y for the pendulum (bending in x-z), z for the spin-up beam
            # (bending in x-y: the depth h along the section's 2-axis x x 1 = -y)
            "0,1,0" if case == "pendulum" else "0,0,1"]
    if case == "pendulum":
        # Revolute hinge about y at A: a rotational SPC makes the root a knot (rigid section).
        out += ["*BOUNDARY", "1,1,3", "1,4,4", "1,6,6"]
    else:
        # Planar: out-of-plane translation everywhere fixed; root clamped except the driven spin.
        samples = 400
        out.append("*AMPLITUDE,NAME=SPIN")
        pts = [(t_end * k / samples, spin_angle(t_end * k / samples, p["omega_s"], p["t_s"])) for k in
               range(samples + 1)]
        out.extend(f"{t:.10g},{a:.15g}" for t, a in pts)
        out += ["*BOUNDARY", "NBEAM,3,3", "1,1,5"]
    out += [f"*STEP,NLGEOM,INC={int(round(t_end / dt)) + 10}", f"*DYNAMIC,DIRECT,ALPHA={alpha:g}",
            f"{dt:.10g},{t_end:.10g}"]
    if case == "pendulum":
        out += ["*DLOAD", f"EBEAM,GRAV,{p['g']:.10g},0.,0.,1."]
    else:
        out += ["*BOUNDARY,AMPLITUDE=SPIN", "1,6,6,1."]
    out += [f"*NODE PRINT,NSET=NBEAM,FREQUENCY={every}", "U", "*END STEP"]
    return "\n".join(out) + "\n", n_nodes


# --- the .dat parser -------------------------------------------------------------------------

_HEADER = re.compile(r"^\s*displacements \(vx,vy,vz\) for set (\S+) and time\s+(\S+)\s*$")


def parse_dat(path, n_nodes):
    """Displacement blocks of a CalculiX .dat file: a list of (time, {node: (ux, uy, uz)}).

    Every block must hold exactly the nodes 1..n_nodes; anything else in the file (a line that is
    neither blank, a block header nor a 'node ux uy uz' row inside a block) is an error."""
    blocks = []
    current = None
    with open(path) as f:
        for lineno, line in enumerate(f, 1):
            where = f"{path}:{lineno}"
            if not line.strip():
                continue
            m = _HEADER.match(line)
            if m:
                if current is not None:
                    _check_block(current, n_nodes, where)
                try:
                    t = float(m.group(2))
                except ValueError:
                    raise ValueError(f"{where}: time '{m.group(2)}' is not a number") from None
                if blocks and t <= blocks[-1][0]:
                    raise ValueError(f"{where}: time {t} does not increase (previous {blocks[-1][0]})")
                current = (t, {})
                blocks.append(current)
                continue
            if current is None:
                raise ValueError(f"{where}: expected a 'displacements ... for set ... and time' header, got '{line.strip()}'")
            cols = line.split()
            if len(cols) != 4:
                raise ValueError(f"{where}: expected 'node ux uy uz', got '{line.strip()}'")
            try:
                node = int(cols[0])
                u = tuple(float(c) for c in cols[1:])
            except ValueError:
                raise ValueError(f"{where}: expected 'node ux uy uz', got '{line.strip()}'") from None
            if not all(math.isfinite(c) for c in u):
                raise ValueError(f"{where}: non-finite displacement of node {node}")
            if node in current[1]:
                raise ValueError(f"{where}: node {node} twice in the block of time {current[0]}")
            current[1][node] = u
    if not blocks:
        raise ValueError(f"{path}: no displacement block (did CalculiX run to the end?)")
    _check_block(blocks[-1], n_nodes, f"{path}: end of file")
    return blocks


def _check_block(block, n_nodes, where):
    if sorted(block[1]) != list(range(1, n_nodes + 1)):
        raise ValueError(f"{where}: the block of time {block[0]} has {len(block[1])} nodes, expected 1..{n_nodes}")


# --- reduction to the compared quantities ----------------------------------------------------


def reduce_block(u, L, n_nodes, pendulum):
    """(tip deflection relative to the root tangent, root tangent angle, x of the centre of mass).

    In the bar's plane: x-z for the pendulum (deflection towards the turned +z), x-y for the
    spin-up beam (towards the turned +y)."""
    dx = L / (n_nodes - 1)
    c = 2 if pendulum else 1
    pos = [(dx * (k - 1) + u[k][0], u[k][c]) for k in range(1, n_nodes + 1)]  # (x, z) or (x, y)
    # Root tangent of the quadratic first element (nodes 1, 2, 3 at s = 0, dx, 2 dx).
    tx = (-3 * pos[0][0] + 4 * pos[1][0] - pos[2][0]) / (2 * dx)
    tz = (-3 * pos[0][1] + 4 * pos[1][1] - pos[2][1]) / (2 * dx)
    norm = math.hypot(tx, tz)
    tx, tz = tx / norm, tz / norm
    nx, nz = -tz, tx  # the root tangent turned by +90 deg in the plane: e_x -> e_z (e_y)
    rx, rz = pos[-1][0] - pos[0][0], pos[-1][1] - pos[0][1]
    w = rx * nx + rz * nz
    angle = math.atan2(tz, tx)  # positive: the bar turned towards +z (the pendulum falls)
    xcm = None
    if pendulum:  # Simpson weights 1/6, 4/6, 1/6 per quadratic element of length 2 dx
        s = 0.0
        for e in range((n_nodes - 1) // 2):
            a, b, c = pos[2 * e][0], pos[2 * e + 1][0], pos[2 * e + 2][0]
            s += (a + 4 * b + c) / 6 * 2 * dx
        xcm = s / L
    return w, angle, xcm


# --- running ---------------------------------------------------------------------------------


def ccx_version(ccx):
    r = subprocess.run([ccx, "-v"], capture_output=True, text=True)
    m = re.search(r"Version\s+(\S+)", r.stdout + r.stderr)
    if not m:
        raise RuntimeError(f"'{ccx} -v' printed no version: {r.stdout!r} {r.stderr!r}")
    return m.group(1)


def simulate(args, elements, dt):
    """Writes and runs the deck of (case, elements, dt); returns (rows, CalculiX command, job, every)."""
    os.makedirs(args.work, exist_ok=True)
    every = max(1, int(round(args.output_dt / dt)))
    text, n_nodes = deck(args.case, elements, dt, args.alpha, every, args.t_end)
    job = f"{args.case}_e{elements}_dt{dt:g}_a{args.alpha:g}".replace("-", "m")
    inp = os.path.join(args.work, job + ".inp")
    with open(inp, "w") as f:
        f.write(text)
    dat = os.path.join(args.work, job + ".dat")
    cmd = ["nice", "-n", str(args.nice), args.ccx, "-i", job]
    if not args.reuse or not os.path.exists(dat):
        with open(os.path.join(args.work, job + ".log"), "w") as log:
            r = subprocess.run(cmd, cwd=args.work, stdout=log, stderr=subprocess.STDOUT)
        if r.returncode != 0:
            raise RuntimeError(f"CalculiX failed ({r.returncode}); see {os.path.join(args.work, job + '.log')}")
        with open(os.path.join(args.work, job + ".log")) as log:
            if "*ERROR" in log.read():
                raise RuntimeError(f"CalculiX reported an error; see {os.path.join(args.work, job + '.log')}")
    p = PENDULUM if args.case == "pendulum" else SPINUP
    blocks = parse_dat(dat, n_nodes)
    t_end = args.t_end or p["t_end"]
    if abs(blocks[-1][0] - t_end) > 1e-6 * t_end:
        raise ValueError(f"{dat}: the last block is at t = {blocks[-1][0]}, not {t_end}: CalculiX stopped early")
    rows = [(0.0, 0.0, 0.0, p["beam"].L / 2 if args.case == "pendulum" else None)]
    for t, u in blocks:
        rows.append((t,) + reduce_block(u, p["beam"].L, n_nodes, args.case == "pendulum"))
    return rows, cmd, job, every


def write_csv(args, rows, cmd, job, every):
    p = PENDULUM if args.case == "pendulum" else SPINUP
    n_nodes = 2 * args.elements + 1
    version = ccx_version(args.ccx)
    with open(args.out, "w") as f:
        f.write(f"# CalculiX {version} geometrically nonlinear reference (issue 13), case {args.case}\n")
        f.write(f"# generated by: python3 tests/calculix/ccx_reference.py {args.case} --elements {args.elements} "
                f"--dt {args.dt:g} --alpha {args.alpha:g} --output-dt {args.output_dt:g}\n")
        f.write(f"# CalculiX command: {' '.join(cmd)} (deck {job}.inp written by the script)\n")
        f.write(f"# mesh: {args.elements} B32 elements ({n_nodes} nodes) along the bar; *DYNAMIC,DIRECT,ALPHA="
                f"{args.alpha:g}, NLGEOM, fixed increment {args.dt:g} s; output every {every} increment(s)\n")
        b = p["beam"]
        f.write(f"# beam: L {b.L:g} m, E {b.E:g} Pa, nu {b.nu:g}, rho {b.rho:g} kg/m^3, RECT b {b.b:.6g} m x h {b.h:.6g} m\n")
        f.write(f"# date: {datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}\n")
        f.write("# w_tip: tip deflection relative to the root tangent (m, towards the rotated +z); angle: root "
                "tangent angle (rad, positive towards +z)" + ("; x_cm: horizontal position of the centre of mass (m)"
                                                               if args.case == "pendulum" else "") + "\n")
        if args.case == "pendulum":
            f.write("t,w_tip,angle,x_cm\n")
            f.writelines(f"{t:.10g},{w:.10e},{a:.10e},{x:.10e}\n" for t, w, a, x in rows)
        else:
            f.write("t,w_tip,angle\n")
            f.writelines(f"{t:.10g},{w:.10e},{a:.10e}\n" for t, w, a, _ in rows)
    print(f"{args.out}: {len(rows)} rows, max |w_tip| {max(abs(r[1]) for r in rows):.6e} m")


def first_peak(rows):
    """(time, value) of the first extremum of w_tip, refined by the parabola through 3 samples."""
    for k in range(1, len(rows) - 1):
        a, b, c = rows[k - 1][1], rows[k][1], rows[k + 1][1]
        if abs(b) >= abs(a) and abs(b) > abs(c):
            s = 0.5 * (a - c) / (a - 2 * b + c)
            return rows[k][0] + s * (rows[k + 1][0] - rows[k][0]), b - 0.25 * (a - c) * s
    raise ValueError("w_tip has no extremum")


def difference(rows, ref):
    """(RMS of the w_tip difference, max |w_tip| ratio - 1, max |dw|), relative to max |w_tip| of ref."""
    if len(rows) != len(ref) or any(abs(r[0] - q[0]) > 1e-9 for r, q in zip(rows, ref)):
        raise ValueError("the histories have different time grids (use the same --output-dt)")
    peak = max(abs(q[1]) for q in ref)
    rms = math.sqrt(sum((r[1] - q[1]) ** 2 for r, q in zip(rows, ref)) / len(ref))
    return rms / peak, max(abs(r[1]) for r in rows) / peak - 1, max(abs(r[1] - q[1]) for r, q in zip(rows, ref)) / peak


def read_csv(path):
    rows = []
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    if not lines or not lines[0].startswith("t,w_tip,angle"):
        raise ValueError(f"{path}: no 't,w_tip,angle...' header")
    for k, l in enumerate(lines[1:], 2):
        try:
            rows.append(tuple(float(c) for c in l.split(",")))
        except ValueError:
            raise ValueError(f"{path}: data row {k}: '{l.strip()}' is not numbers") from None
    return rows


# The convergence study of each case: the committed reference (elements, dt) and two refinement
# pairs (coarse, fine) that differ in the mesh only and in the step only. The opt-in ctest reruns
# them, checks that each refinement changes the result by less than `tolerance` (RMS of the w_tip
# difference and max |w_tip|, both relative to max |w_tip|) and that the committed CSV is the
# result of the committed configuration.
STUDIES = {
    # measured: mesh 1.87 %, step 1.15 % (RMS), so the committed 40 elements at 0.5 ms is within
    # about 0.5 % of the converged history (second order in both)
    "pendulum": dict(reference=(40, 5e-4), mesh=((20, 1e-3), (40, 1e-3)), step=((40, 1e-3), (40, 5e-4)),
                     tolerance=0.025, alpha=0.0, output_dt=1e-3),
    # alpha = 0 diverges (Newton) at t = 11.3 s at the full rate; -0.05 is ccx's default, the least
    # numerical damping that runs through.
    # measured: mesh 0.22 %, step 0.24 % (RMS)
    "spinup": dict(reference=(20, 1e-2), mesh=((10, 1e-2), (20, 1e-2)), step=((10, 2e-2), (10, 1e-2)),
                   tolerance=0.01, alpha=-0.05, output_dt=2e-2),
}


def check(args):
    study = STUDIES[args.case]
    args.alpha, args.output_dt = study["alpha"], study["output_dt"]
    runs = {}

    def rows_of(config):
        if config not in runs:
            runs[config] = simulate(args, *config)[0]
        return runs[config]

    committed = read_csv(args.check)
    _, _, dmax = difference(committed, rows_of(study["reference"]))
    print(f"committed {args.check} against the rerun of {study['reference']}: max |dw| {dmax:.2e} of max |w_tip|")
    ok = dmax < 1e-6
    print("| refinement | coarse (elements, dt) | fine | RMS of the w_tip difference | max abs(w_tip) difference | max abs(w_tip difference) |")
    print("|---|---|---|---|---|---|")
    for name in ("mesh", "step"):
        coarse, fine = study[name]
        rms, peak, dmax = difference(rows_of(coarse), rows_of(fine))
        print(f"| {name} | {coarse} | {fine} | {100 * rms:.3f} % | {100 * peak:+.3f} % | {100 * dmax:.3f} % |")
        ok = ok and rms < study["tolerance"] and abs(peak) < study["tolerance"]
    if not ok:
        print(f"FAILED: not converged to {study['tolerance']} or the committed CSV differs")
        return 1
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", choices=["pendulum", "spinup"])
    ap.add_argument("--elements", type=int, default=40)
    ap.add_argument("--dt", type=float, default=1e-3)
    ap.add_argument("--alpha", type=float, default=0.0, help="HHT alpha of *DYNAMIC (0: no numerical damping)")
    ap.add_argument("--output-dt", type=float, default=1e-3)
    ap.add_argument("--t-end", type=float, default=None, help="shorter run (tests of the tooling)")
    ap.add_argument("--work", default="build/calculix")
    ap.add_argument("--out", help="write the CSV of this run (with its provenance)")
    ap.add_argument("--check", metavar="CSV", help="rerun the convergence study of the case against a committed CSV")
    ap.add_argument("--ccx", default="ccx")
    ap.add_argument("--nice", type=int, default=5)
    ap.add_argument("--reuse", action="store_true", help="parse an existing .dat of the same job")
    args = ap.parse_args()
    if args.check:
        return check(args)
    if not args.out:
        ap.error("give --out CSV or --check CSV")
    write_csv(args, *simulate(args, args.elements, args.dt))
    return 0


if __name__ == "__main__":
    sys.exit(main())
