#!/usr/bin/env python3
"""Check a packaged FMU with FMPy, an independent importer (not our master).

  test_fmpy.py [--validate-only] [--stop-time T] [--step-size H] X.fmu

1. fmpy.validation.validate_fmu: schema + the standard's prose rules; any problem fails.
2. Co-simulation from 0 to T (default 1 s) with communication step H: every output is
   recorded, the run reaches T, every recorded value is finite and no FMU log message has
   status error or fatal.
3. If the FMU declares canGetAndSetFMUstate (and canSerializeFMUstate): save the state at
   T/2, step to T, restore (also from the serialized bytes) and step again; the outputs
   must be bitwise identical, as the FMI standard promises a restored state is the state.
Exit code 0 = pass, 1 = a problem was found (printed), 2 = usage/setup error.
"""
import argparse
import math
import sys


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


def validate(fmu):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(fmu)
    if problems:
        print(f"FMPy validation found {len(problems)} problem(s) in {fmu}:")
        for p in problems:
            print(f"  - {p}")
        sys.exit(1)
    print(f"FMPy validation: no problems in {fmu}")


class LogCollector:
    """FMI logger callback: prints every message and remembers the worst status."""
    names = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"]

    def __init__(self):
        self.worst = 0
        self.errors = []

    def __call__(self, env, instance, status, category, message):
        text = message.decode("utf-8", "replace") if message else ""
        cat = category.decode("utf-8", "replace") if category else ""
        label = self.names[status] if 0 <= status < len(self.names) else str(status)
        print(f"  [FMU {label}] [{cat}] {text}")
        self.worst = max(self.worst, status)
        if status in (3, 4):  # fmi2Error, fmi2Fatal
            self.errors.append(text)


def make_callbacks(log):
    from ctypes import byref
    from fmpy import calloc, free
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, \
        fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    try:  # native proxy formats the variadic message (ctypes cannot)
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(byref(cb))
    except Exception as e:
        print(f"note: FMPy's logging proxy is unavailable ({e}); messages are unformatted")
    return cb


def simulate(fmu, md, stop_time, step_size):
    import numpy as np
    from fmpy import simulate_fmu

    declared = [v for v in md.modelVariables if v.causality == "output"]
    if not declared:
        fail(f"{fmu} declares no output variables; nothing an importer could connect")
    # FMPy records numeric outputs only; String outputs are not checked here.
    outputs = [v.name for v in declared if v.type in ("Real", "Integer", "Boolean", "Enumeration")]
    skipped = [v.name for v in declared if v.name not in outputs]
    if skipped:
        print(f"note: outputs FMPy does not record (not checked): {skipped}")
    log = LogCollector()
    result = simulate_fmu(fmu, validate=True, start_time=0.0, stop_time=stop_time,
                          step_size=step_size, output_interval=step_size,
                          fmi_type="CoSimulation", output=outputs, logger=log)
    if log.errors:
        fail(f"the FMU logged {len(log.errors)} error(s) during co-simulation, first: {log.errors[0]}")

    names = result.dtype.names
    missing = [o for o in outputs if o not in names]
    if missing:
        fail(f"result lacks outputs {missing}")
    t = result["time"]
    n_expected = int(round(stop_time / step_size)) + 1
    if len(t) != n_expected or abs(t[-1] - stop_time) > 1e-9 * max(1.0, stop_time):
        fail(f"expected {n_expected} samples ending at t = {stop_time}, got {len(t)} ending at {t[-1]}")
    for o in outputs:
        col = np.asarray(result[o], dtype=float)
        bad = ~np.isfinite(col)
        if bad.any():
            i = int(np.argmax(bad))
            fail(f"output {o} is {col[i]} at t = {t[i]}")
    print(f"FMPy co-simulation: {len(outputs)} outputs, {len(t)} samples to t = {t[-1]}, all finite")
    for o in outputs[:8]:
        print(f"  {o}: {result[o][0]!r} -> {result[o][-1]!r}")
    return outputs


def check_state_restore(fmu, md, stop_time, step_size, outputs):
    """Save at T/2, run to T, restore, run to T again: outputs must match bitwise."""
    cs = md.coSimulation
    if not cs.canGetAndSetFMUstate:
        print("FMU does not declare canGetAndSetFMUstate; state round trip skipped")
        return
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    import shutil

    refs = [v.valueReference for v in md.modelVariables
            if v.causality == "output" and v.type == "Real"]
    unzipdir = extract(fmu)
    log = LogCollector()
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=cs.modelIdentifier, instanceName="state_check")
    # Keep a reference to the ctypes callback so it outlives the instance.
    callbacks = make_callbacks(log)
    try:
        slave.instantiate(callbacks=callbacks)
        slave.setupExperiment(startTime=0.0, stopTime=stop_time)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        n = int(round(stop_time / step_size))
        half = n // 2

        def run(k0, k1):
            vals = []
            for k in range(k0, k1):
                slave.doStep(currentCommunicationPoint=k * step_size, communicationStepSize=step_size)
                vals.append(slave.getReal(refs))
            return vals

        run(0, half)
        state = slave.getFMUstate()
        first = run(half, n)
        slave.setFMUstate(state)
        second = run(half, n)
        if first != second:
            k = next(i for i in range(len(first)) if first[i] != second[i])
            fail(f"after fmi2SetFMUstate the outputs differ at step {half + k}: {first[k]} vs {second[k]} "
                 "(FlexFlight promises a bitwise-exact restore)")
        msg = "get/set FMU state"
        if cs.canSerializeFMUstate:
            blob = slave.serializeFMUstate(state)
            state2 = slave.deSerializeFMUstate(blob)
            slave.setFMUstate(state2)
            third = run(half, n)
            if first != third:
                fail("after fmi2DeSerializeFMUstate + fmi2SetFMUstate the outputs differ from the first run")
            slave.freeFMUstate(state2)
            msg += f" and serialize ({len(blob)} bytes)"
        slave.freeFMUstate(state)
        slave.terminate()
        if log.errors:
            fail(f"the FMU logged {len(log.errors)} error(s) in the state round trip, first: {log.errors[0]}")
        print(f"FMPy state round trip: {msg} reproduce {len(first)} steps of {len(refs)} real outputs bitwise")
    finally:
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("fmu")
    ap.add_argument("--validate-only", action="store_true")
    ap.add_argument("--stop-time", type=float, default=1.0)
    ap.add_argument("--step-size", type=float, default=0.01)
    args = ap.parse_args()
    try:
        import fmpy
        from fmpy import read_model_description
    except ImportError as e:
        print(f"cannot import fmpy ({e}); set PYTHONPATH to FMPy's src/ directory")
        return 2
    print(f"FMPy {fmpy.__version__} from {fmpy.__file__}")

    validate(args.fmu)
    if args.validate_only:
        return 0
    md = read_model_description(args.fmu, validate=False)
    if md.coSimulation is None:
        fail(f"{args.fmu} has no CoSimulation interface")
    if not md.coSimulation.canHandleVariableCommunicationStepSize and md.defaultExperiment \
            and md.defaultExperiment.stepSize and not math.isclose(float(md.defaultExperiment.stepSize), args.step_size):
        print(f"note: FMU has a fixed step {md.defaultExperiment.stepSize}; using it")
        args.step_size = float(md.defaultExperiment.stepSize)
    try:
        outputs = simulate(args.fmu, md, args.stop_time, args.step_size)
    except Exception as e:  # FMICallException: an fmi2 call returned error/fatal
        fail(f"co-simulation aborted: {e}")
    try:
        check_state_restore(args.fmu, md, args.stop_time, args.step_size, outputs)
    except Exception as e:
        fail(f"state round trip aborted: {e}")
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
