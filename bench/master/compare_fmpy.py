#!/usr/bin/env python3
"""Times FMPy's simulate of one cheap FMU beside `flexflight run` of the same FMU: same
communication step, same stop time, same parameters, an output row after every step in both
(FMPy records x and v in memory, flexflight writes them to results.csv). Checks that both took
the same number of doSteps (rows - 1) and reached the same final values, then prints the best
of --repeat wall times of each. FMPy is not a project dependency: if it cannot be imported (set
PYTHONPATH=/work/tools/FMPy/src), the script says so and exits 0. It never installs anything.

The FMU is expected to be tests/fmus' `mass` (parameters k0, x0 exist: an undamped oscillator
x = cos t, so that the outputs are not trivially zero).

--format npy makes flexflight write results.npy (raw float64 rows, what FMPy's in-memory result
holds) instead of results.csv (every value formatted as text). --fmpy-csv adds FMPy's own
write_csv of its result to FMPy's time (both tools then end with a CSV file). flexflight's output
directory is removed before each of its runs (outside the timing): truncating the previous run's
file of tens of MB costs ~10 ms on this ext4 (mounted with discard), and FMPy overwrites nothing.

usage: compare_fmpy.py FLEXFLIGHT_BINARY MASS_FMU [--step 1e-3] [--stop 100] [--repeat 3] [--n-sub 1]
                       [--format csv|npy] [--fmpy-csv] [--keep DIR]
"""
import argparse, csv, os, shutil, subprocess, sys, tempfile, textwrap, time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("flexflight")
    ap.add_argument("fmu")
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--n-sub", type=int, default=1, help="RK4 sub-steps per doStep (1: a cheap FMU)")
    ap.add_argument("--format", choices=("csv", "npy"), default="csv", help="flexflight's result file format")
    ap.add_argument("--fmpy-csv", action="store_true", help="time FMPy's write_csv of its result too")
    ap.add_argument("--keep", help="write the scenario here and keep flexflight's output (for profiling)")
    a = ap.parse_args()
    try:
        from fmpy import simulate_fmu
        from fmpy.util import write_csv
    except Exception as e:  # absent or broken: skip cleanly
        print(f"FMPy not available ({e}); skipping the comparison")
        return 0
    fmu = os.path.abspath(a.fmu)
    name = os.path.splitext(os.path.basename(fmu))[0]
    params = {"k0": 1.0, "x0": 1.0, "n_sub": a.n_sub}
    n = round(a.stop / a.step)
    with tempfile.TemporaryDirectory() as tmp:
        d = a.keep or tmp
        os.makedirs(d, exist_ok=True)
        ssd = os.path.join(d, "one.ssd")
        pxml = "".join(f'<ssv:Parameter name="{k}"><ssv:{"Integer" if isinstance(v, int) else "Real"} value="{v!r}"/></ssv:Parameter>' for k, v in params.items())
        with open(ssd, "w") as f:
            f.write(textwrap.dedent(f"""\
                <?xml version="1.0" encoding="UTF-8"?>
                <ssd:SystemStructureDescription version="1.0" name="one"
                    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
                    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
                    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
                    xmlns:ff="http://flexflight.org/master">
                  <ssd:System name="one"><ssd:Elements>
                    <ssd:Component name="{name}" source="{fmu}">
                      <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
                        <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{pxml}</ssv:Parameters></ssv:ParameterSet>
                      </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
                    </ssd:Component>
                  </ssd:Elements></ssd:System>
                  <ssd:DefaultExperiment startTime="0" stopTime="{a.stop!r}">
                    <ssd:Annotations><ssc:Annotation type="org.flexflight.master">
                      <ff:Master stepSize="{a.step!r}" retryDiscard="false"/>
                    </ssc:Annotation></ssd:Annotations>
                  </ssd:DefaultExperiment>
                </ssd:SystemStructureDescription>
                """))
        out = os.path.join(d, "out")
        t_ff = []
        for _ in range(a.repeat):
            shutil.rmtree(out, ignore_errors=True)
            t0 = time.perf_counter()
            subprocess.run([a.flexflight, "run", ssd, "--out", out, "--no-plot", "--quiet", "--format", a.format], check=True,
                           stdout=subprocess.DEVNULL)
            t_ff.append(time.perf_counter() - t0)
        if a.format == "npy":
            import numpy as np  # FMPy needs numpy anyway
            res = np.load(os.path.join(out, "results.npy"))
            ff_rows, ff_last = len(res), [float(res[-1][c]) for c in ("time", f"{name}.x", f"{name}.v")]
        else:
            with open(os.path.join(out, "results.csv")) as f:
                rows = list(csv.reader(f))
            ff_rows, ff_last = len(rows) - 1, [float(c) for c in rows[-1]]
        t_py, counted = [], [0]

        def finished(_t, _rec):
            counted[0] += 1
            return True

        for k in range(a.repeat):
            t0 = time.perf_counter()
            # The step counter only on the first run: it adds a Python call per step.
            r = simulate_fmu(fmu, stop_time=a.stop, step_size=a.step, output_interval=a.step, fmi_type="CoSimulation",
                             start_values=params, step_finished=finished if k == 0 else None)
            if a.fmpy_csv:
                write_csv(os.path.join(d, "fmpy.csv"), r)
            if k > 0:
                t_py.append(time.perf_counter() - t0)
        py_rows, py_last = len(r), [float(r[-1][c]) for c in ("time", "x", "v")]
    print(f"{name}: {n} steps of {a.step} s, k0 = 1, x0 = 1 (x = cos t), n_sub = {a.n_sub}")
    print(f"  doSteps: flexflight {ff_rows - 1} (rows {ff_rows}), FMPy {counted[0]} (rows {py_rows})")
    print(f"  final (t, x, v): flexflight {ff_last}, FMPy {py_last}")
    if ff_rows != py_rows or counted[0] != n or ff_rows - 1 != n or max(abs(p - q) for p, q in zip(ff_last, py_last)) > 1e-9:
        print("  MISMATCH: the two runs did not do the same work")
        return 1
    best_ff, best_py = min(t_ff), min(t_py if t_py else [float("nan")])
    print(f"  flexflight run      {best_ff:8.3f} s  ({1e6 * best_ff / n:.3f} us/step, process start, unzip and {a.format} file included; "
          f"best of {len(t_ff)})")
    what = "simulate_fmu + write_csv" if a.fmpy_csv else "simulate_fmu, in memory"
    print(f"  fmpy                {best_py:8.3f} s  ({1e6 * best_py / n:.3f} us/step, {what}, interpreter start excluded; "
          f"best of {len(t_py)})")
    print(f"  ratio fmpy/flexflight: {best_py / best_ff:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
