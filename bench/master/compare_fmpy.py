#!/usr/bin/env python3
"""Times FMPy's simulate of one cheap FMU beside `flexflight run` of the same FMU (same step,
same stop time). FMPy is not a project dependency: if it cannot be imported (set
PYTHONPATH=/work/tools/FMPy/src), the script says so and exits 0. It never installs anything.

usage: compare_fmpy.py FLEXFLIGHT_BINARY FMU [--step 1e-4] [--stop 10]
"""
import argparse, os, subprocess, sys, tempfile, textwrap, time

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("flexflight")
    ap.add_argument("fmu")
    ap.add_argument("--step", type=float, default=1e-4)
    ap.add_argument("--stop", type=float, default=10.0)
    a = ap.parse_args()
    try:
        import fmpy  # noqa: F401
        from fmpy import simulate_fmu
    except Exception as e:  # absent or broken: skip cleanly
        print(f"FMPy not available ({e}); skipping the comparison")
        return 0
    fmu = os.path.abspath(a.fmu)
    name = os.path.splitext(os.path.basename(fmu))[0]
    with tempfile.TemporaryDirectory() as d:
        ssd = os.path.join(d, "one.ssd")
        with open(ssd, "w") as f:
            f.write(textwrap.dedent(f"""\
                <?xml version="1.0" encoding="UTF-8"?>
                <ssd:SystemStructureDescription version="1.0" name="one"
                    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
                    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
                    xmlns:ff="http://flexflight.org/master">
                  <ssd:System name="one"><ssd:Elements>
                    <ssd:Component name="{name}" source="{fmu}"/>
                  </ssd:Elements></ssd:System>
                  <ssd:DefaultExperiment startTime="0" stopTime="{a.stop}">
                    <ssd:Annotations><ssc:Annotation type="org.flexflight.master">
                      <ff:Master stepSize="{a.step}" retryDiscard="false"/>
                    </ssc:Annotation></ssd:Annotations>
                  </ssd:DefaultExperiment>
                </ssd:SystemStructureDescription>
                """))
        t0 = time.perf_counter()
        subprocess.run([a.flexflight, "run", ssd, "--out", os.path.join(d, "out"), "--no-plot", "--quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        t_ff = time.perf_counter() - t0
        t0 = time.perf_counter()
        simulate_fmu(fmu, stop_time=a.stop, step_size=a.step, output_interval=a.step, fmi_type="CoSimulation")
        t_py = time.perf_counter() - t0
    n = round(a.stop / a.step)
    print(f"{name}: {n} steps of {a.step} s")
    print(f"  flexflight run      {t_ff:8.3f} s  ({1e6 * t_ff / n:.2f} us/step, process start and CSV included)")
    print(f"  fmpy simulate_fmu   {t_py:8.3f} s  ({1e6 * t_py / n:.2f} us/step)")
    print(f"  ratio fmpy/flexflight: {t_py / t_ff:.1f}x")
    return 0

if __name__ == "__main__":
    sys.exit(main())
