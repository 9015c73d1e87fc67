#!/usr/bin/env python3
"""Cost of the flexible-wing example (examples/flexible_wing/wing.ssd: structure, flight and the
piston-theory aero FMU in a closed loop) per coupled macro step and per second of simulated time,
for each coupling algorithm.

The cost is CPU time (user + system of the flexflight process, getrusage), so that it means
something on a shared machine: the difference between a full run (2 s, 4000 steps) and a short
one (20 steps) divided by the step difference: process start, unzipping, initialization and the
plot drop out; the FMU calls, the coupling and the result rows stay in. Best of REPEATS. The
run's own wall-clock figures (summary.json) are printed beside it. Results go to
docs/benchmarks.md by hand.

Usage: python3 bench/master/wing_step.py [BUILD_DIR] [REPEATS]
"""
import json, os, resource, subprocess, sys, tempfile

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build")
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
ssd = os.path.join(root, "examples", "flexible_wing", "wing.ssd")
exe = os.path.join(build, "bin", "flexflight")


def run(alg, stop, out):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([exe, "run", ssd, "--algorithm", alg, "--stop-time", str(stop), "--no-plot", "--quiet",
                    "--out", out], check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    s = json.load(open(os.path.join(out, "summary.json")))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, s


with tempfile.TemporaryDirectory() as tmp:
    print(f"load average {os.getloadavg()[0]:.1f}; {exe}")
    for alg in ("gauss-seidel", "jacobi", "implicit"):
        best = None
        for i in range(repeats):
            cpu_full, full = run(alg, 2.0, os.path.join(tmp, f"{alg}-full-{i}"))
            cpu_short, short = run(alg, 0.01, os.path.join(tmp, f"{alg}-short-{i}"))
            steps = full["result"]["steps"] - short["result"]["steps"]
            per_step = (cpu_full - cpu_short) / steps
            if best is None or per_step < best[0]:
                best = (per_step, full)
        per_step, full = best
        r, c = full["result"], full["convergence"]
        h = full["settings"]["stepSize"]
        comps = ", ".join(f"{x['name']} {x['wallSeconds'] / r['steps'] * 1e6:.0f}" for x in full["components"])
        print(f"{alg:13s} CPU {per_step * 1e6:7.1f} us per macro step of {h} s ({c['iterationsPerStep']:.2f} "
              f"iterations), {per_step / h:.3f} s per simulated second; wall clock of the 2 s run "
              f"{r['wallSeconds']:.2f} s (per step: {comps} us)")
