#!/usr/bin/env python3
"""Check the FMUs and an exported scenario with OMSimulator, an independent SSP/FMI importer.

  test_omsimulator.py --omsimulator OMS fmu X.fmu [--stop-time T] [--step-size H]
      OMSimulator runs the FMU alone (co-simulation): exit 0, every result value finite.
  test_omsimulator.py --omsimulator OMS scenario --flexflight FF --fmu-dir DIR --work DIR
                      [--stop-time T] [--tolerance TOL] SCENARIO.ssd
      `flexflight export` writes SCENARIO as an .ssp; OMSimulator runs the archive; flexflight
      runs the same archive with its Jacobi master (OMSimulator's fixed-step master exchanges
      the same values: outputs of t_n feed the step t_n -> t_n+1). Every result column of
      flexflight must agree with OMSimulator's within TOL of its largest magnitude.
Exit code 0 = pass, 1 = a problem was found (printed), 2 = usage/setup error.
"""
import argparse
import csv
import math
import os
import subprocess
import sys


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def run(cmd, log):
    print("$ " + " ".join(cmd))
    with open(log, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)
    with open(log) as f:
        text = f.read()
    return rc, text


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        fail(f"{path}: no result rows")
    head = [h.strip().strip('"') for h in rows[0]]
    data = [[float(x) for x in r] for r in rows[1:] if r]
    return head, data


def check_fmu(a):
    work = a.work or "."
    name = os.path.splitext(os.path.basename(a.target))[0]
    result = os.path.join(work, f"oms_{name}.csv")
    rc, text = run([a.omsimulator, a.target, "--mode=cs", f"--stopTime={a.stop_time}", f"--stepSize={a.step_size}",
                    f"--resultFile={result}"], os.path.join(work, f"oms_{name}.log"))
    print(text)
    if rc != 0:
        fail(f"OMSimulator exited with {rc} on {a.target}")
    if "error:" in text:
        fail(f"OMSimulator reported errors for {a.target}")
    head, data = read_csv(result)
    if abs(data[-1][0] - a.stop_time) > 1e-9:
        fail(f"the run ended at t = {data[-1][0]}, not {a.stop_time}")
    for r in data:
        for h, x in zip(head, r):
            if not math.isfinite(x):
                fail(f"{h} = {x} at t = {r[0]}")
    print(f"OMSimulator ran {name} to t = {a.stop_time}: {len(head) - 1} signals, {len(data)} rows, all finite")


def check_scenario(a):
    os.makedirs(a.work, exist_ok=True)
    ssp = os.path.join(a.work, "scenario.ssp")
    rc, text = run([a.flexflight, "export", a.target, "-o", ssp, "--fmu-dir", a.fmu_dir],
                   os.path.join(a.work, "export.log"))
    if rc != 0:
        fail(f"flexflight export failed:\n{text}")
    oms_csv = os.path.join(a.work, "oms.csv")
    rc, text = run([a.omsimulator, ssp, f"--stopTime={a.stop_time}", f"--resultFile={oms_csv}"],
                   os.path.join(a.work, "oms.log"))
    print(text)
    if rc != 0:
        fail(f"OMSimulator exited with {rc} on {ssp}")
    rc, text = run([a.flexflight, "run", ssp, "--algorithm", "jacobi", "--stop-time", str(a.stop_time), "--out",
                    os.path.join(a.work, "ff"), "--no-plot", "--quiet"], os.path.join(a.work, "ff.log"))
    if rc != 0:
        fail(f"flexflight run failed:\n{text}")
    oh, od = read_csv(oms_csv)
    fh, fd = read_csv(os.path.join(a.work, "ff", "results.csv"))
    # OMSimulator names a signal <model>.<system>.<component>.<variable> and may write a time
    # twice (before and after an event iteration): the last row of a time is its value.
    oms_at = {}
    for r in od:
        oms_at[round(r[0], 9)] = r
    times = [t for t in (round(r[0], 9) for r in fd) if t in oms_at]
    if len(times) < len(fd) // 2:
        fail(f"only {len(times)} of {len(fd)} flexflight output times are in OMSimulator's result")
    worst = (0.0, "")
    compared = 0
    for k, name in enumerate(fh[1:], start=1):
        cols = [i for i, h in enumerate(oh) if h.endswith("." + name)]
        if not cols:
            fail(f"OMSimulator's result has no column for {name}")
        j = cols[0]
        ff = {round(r[0], 9): r[k] for r in fd}
        # Relative to the signal's largest magnitude; a signal that is zero up to round-off
        # (a constraint moment of a planar motion, 1e-15) is compared absolutely.
        scale = max(max(abs(ff[t]) for t in times), 1e-6)
        err = max(abs(oms_at[t][j] - ff[t]) for t in times) / scale
        compared += 1
        if err > worst[0]:
            worst = (err, name)
        if err > a.tolerance:
            fail(f"{name}: OMSimulator and flexflight (Jacobi) differ by {err:.3g} of max |{name}| "
                 f"(tolerance {a.tolerance:g})")
    print(f"{compared} columns at {len(times)} times agree; largest difference {worst[0]:.3g} ({worst[1]})")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--omsimulator", required=True)
    p.add_argument("--flexflight")
    p.add_argument("--fmu-dir")
    p.add_argument("--work")
    p.add_argument("--stop-time", type=float, default=1.0)
    p.add_argument("--step-size", type=float, default=1e-3)
    p.add_argument("--tolerance", type=float, default=1e-9)
    p.add_argument("mode", choices=["fmu", "scenario"])
    p.add_argument("target")
    a = p.parse_args()
    if not os.path.exists(a.omsimulator):
        print(f"setup: {a.omsimulator} does not exist")
        sys.exit(2)
    if a.mode == "fmu":
        check_fmu(a)
    else:
        if not (a.flexflight and a.fmu_dir and a.work):
            print("setup: scenario mode needs --flexflight, --fmu-dir and --work")
            sys.exit(2)
        check_scenario(a)


if __name__ == "__main__":
    main()
