#!/usr/bin/env python3
"""Checks that .fmu archives are well-formed and self-contained.

For each FMU: a plain zip with relative paths; modelDescription.xml at the root; the shared object
binaries/linux64/<modelIdentifier>.so; documentation/index.html; resources/. Unpacked into a
temporary directory, `ldd` of every .so there must resolve each dependency either inside that
directory or to the platform runtime an FMU may assume (glibc, libstdc++, libgcc_s, libgomp), and
the FMU's .so must export the fmi2 API and nothing else.
Usage: check_fmu_archive.py [--expect-failure] FMU...
"""
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

ALLOWED = re.compile(r"^(linux-vdso\.so|ld-linux-x86-64\.so|libc\.so|libm\.so|libdl\.so|libpthread\.so|"
                     r"librt\.so|libstdc\+\+\.so|libgcc_s\.so|libgomp\.so)")


def check(fmu):
    problems = []
    with zipfile.ZipFile(fmu) as z:
        names = z.namelist()
        for n in names:
            if n.startswith("/") or ".." in n.split("/") or "\\" in n:
                problems.append(f"{fmu}: entry '{n}' is not a plain relative path")
        if "modelDescription.xml" not in names:
            return [f"{fmu}: no modelDescription.xml at the archive root"]
        root = ET.fromstring(z.read("modelDescription.xml"))
        cs = root.find("CoSimulation")
        if cs is None:
            return [f"{fmu}: modelDescription.xml has no CoSimulation element"]
        mid = cs.get("modelIdentifier")
        so = f"binaries/linux64/{mid}.so"
        for required in (so, "documentation/index.html"):
            if required not in names:
                problems.append(f"{fmu}: missing {required}")
        if not any(n == "resources/" or n.startswith("resources/") for n in names):
            problems.append(f"{fmu}: missing resources/ folder")
        with tempfile.TemporaryDirectory() as tmp:
            z.extractall(tmp)
            bindir = os.path.realpath(os.path.join(tmp, "binaries", "linux64"))
            env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
            for f in sorted(os.listdir(bindir)) if os.path.isdir(bindir) else []:
                path = os.path.join(bindir, f)
                out = subprocess.run(["ldd", path], capture_output=True, text=True, env=env).stdout
                for line in out.splitlines():
                    line = line.strip()
                    m = re.match(r"(\S+)\s+=>\s+(not found|(\S+))", line)
                    if not m:
                        continue
                    lib, target = m.group(1), m.group(2)
                    if target == "not found":
                        problems.append(f"{fmu}: {f} needs {lib}, which is not found")
                    elif os.path.realpath(target).startswith(bindir + os.sep):
                        continue
                    elif not ALLOWED.match(lib):
                        problems.append(f"{fmu}: {f} needs {lib}, resolved outside the FMU at {target}")
            sopath = os.path.join(tmp, so)
            if os.path.exists(sopath):
                syms = subprocess.run(["nm", "-D", "--defined-only", sopath], capture_output=True,
                                      text=True).stdout.split("\n")
                exported = [s.split()[-1] for s in syms if s.strip()]
                extra = [s for s in exported if not s.startswith("fmi2")]
                if extra:
                    problems.append(f"{fmu}: exports non-FMI symbols, e.g. {extra[:3]}")
                if "fmi2DoStep" not in exported:
                    problems.append(f"{fmu}: does not export fmi2DoStep")
    return problems


def main():
    args = sys.argv[1:]
    expect_failure = "--expect-failure" in args
    fmus = [a for a in args if a != "--expect-failure"]
    if not fmus:
        sys.exit("usage: check_fmu_archive.py [--expect-failure] FMU...")
    problems = []
    for f in fmus:
        p = check(f)
        print(f"{'OK  ' if not p else 'FAIL'} {f}")
        problems += p
    for p in problems:
        print("  " + p)
    if expect_failure:
        sys.exit(0 if problems else "expected problems, found none")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
