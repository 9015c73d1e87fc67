#!/usr/bin/env python3
"""Mutation check of the rigid-flexible coupling terms (issue 12, docs/validation.md).

Copies the source tree into a scratch directory (the checkout itself is never touched), builds
the structure unit tests there once unmutated (all must pass), then for each mutation below
replaces one expression in the copy, rebuilds, runs the dynamics tests and restores the file.
A mutation is caught when at least one test fails. Prints a Markdown table; exit status 1 if a
mutation survives, the baseline fails, or a mutation's target text is not found exactly once
(the core changed: update the table below).

  python3 tests/mutation/run_coupling_mutations.py --source . --work build/mutation [--jobs 2]

or `cmake --build build --target mutation_check`; with -DFLEXFLIGHT_MUTATION_TESTS=ON also the
ctest `coupling_mutations` (label mutation). About a minute per mutation on two cores.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

ORACLE = "fmu_structure/core/src/rigid_flexible.cpp"
FMU = "fmu_structure/core/src/elastic_dynamics.cpp"
INTEGRALS = "fmu_structure/core/src/modal_integrals.cpp"

# (term, where, file, text, replacement)
MUTATIONS = [
    ("G(w) eta_dot (gyroscopic, of dT/deta) dropped", "monolithic", ORACLE,
     "- I_.Ncf(w) * eta - I_.G(w) * ed;", "- I_.Ncf(w) * eta;"),
    ("X2(eta_dot)^T w (of dM_G/dt q) dropped", "monolithic", ORACLE,
     "Vec Mdote = I_.G(w) * ed;", "Vec Mdote = Vec::Zero(n);"),
    ("c(w) sign flipped", "monolithic", ORACLE,
     "w.cross(V) - I_.ccf(w) -", "w.cross(V) + I_.ccf(w) -"),
    ("J_dot w dropped", "monolithic", ORACLE,
     "s1d.cross(V) + I_.dJdot(eta, ed) * w;", "s1d.cross(V);"),
    ("N(w) eta dropped", "monolithic", ORACLE,
     "- I_.ccf(w) - I_.Ncf(w) * eta", "- I_.ccf(w)"),
    ("elastic gravity moment (S1 eta) x g_b dropped", "monolithic", ORACLE,
     "M = sv.cross(gb);", "M = I_.s0.cross(gb);"),
    ("one of the two G(w) eta_dot (X2(eta_dot)^T w) dropped", "FMU elastic rows", FMU,
     "Eigen::MatrixXd Ad = 2.0 * I_.G(m.w);", "Eigen::MatrixXd Ad = 1.0 * I_.G(m.w);"),
    ("X2(eta)^T w_dot = G(w_dot) eta dropped", "FMU elastic rows", FMU,
     "Eigen::MatrixXd Ae = I_.G(m.w_dot) + I_.Ncf(m.w);", "Eigen::MatrixXd Ae = I_.Ncf(m.w);"),
    ("c(w) sign flipped", "FMU elastic rows", FMU,
     "I_.S2.transpose() * m.w_dot - I_.ccf(m.w);", "I_.S2.transpose() * m.w_dot + I_.ccf(m.w);"),
    ("N(w) eta dropped", "FMU elastic rows", FMU,
     "Eigen::MatrixXd Ae = I_.G(m.w_dot) + I_.Ncf(m.w);", "Eigen::MatrixXd Ae = I_.G(m.w_dot);"),
    ("J_dot w dropped", "FMU elastic loads M_el", FMU,
     "I_.dJdot(eta, eta_dot) * m.w + ", ""),
    ("X2(eta) eta_dot dropped from h_el", "FMU elastic loads M_el", FMU,
     "dJ * m.w + S2X2 * eta_dot;", "dJ * m.w + I_.S2 * eta_dot;"),
    ("elastic gravity moment (S1 eta) x g_b dropped", "FMU elastic loads M_el", FMU,
     "+ d.cross(m.g);", ";"),
    ("G(w) sign flipped (both paths)", "shared integrals", INTEGRALS,
     "return w.x() * H[0] + w.y() * H[1] + w.z() * H[2];", "return -(w.x() * H[0] + w.y() * H[1] + w.z() * H[2]);"),
    ("c(w) sign flipped (both paths)", "shared integrals", INTEGRALS,
     "if (w(a) * w(b) != 0.0) r += w(a) * w(b) * P[3 * a + b];\n  return r;",
     "if (w(a) * w(b) != 0.0) r += w(a) * w(b) * P[3 * a + b];\n  return -r;"),
]

# The dynamics tests of structure_unit_tests (the FE and file-format tests cannot see these terms).
GTEST_FILTER = "ModalIntegrals.*:ElasticDynamics.*:RigidFlexible.*:FlexiblePendulum.*:Coupling3D.*"
TARGET = "structure_unit_tests"
# Tests that existed before the three-dimensional cases (issue 12), to show what they missed.
NEW_SUITE = "Coupling3D."


def run(cmd, cwd=None, log=None):
    r = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if log:
        with open(log, "a") as f:
            f.write("$ " + " ".join(cmd) + "\n" + r.stdout + "\n")
    return r


def copy_source(src, dst):
    ignore = shutil.ignore_patterns(".git", "build", "build-*", "build_*", "*.pyc", "__pycache__")
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst, ignore=ignore)


def failing_tests(binary, log):
    r = run([binary, "--gtest_filter=" + GTEST_FILTER, "--gtest_brief=1"], log=log)
    failed = sorted(set(re.findall(r"^\[  FAILED  \] ([\w./]+)", r.stdout, re.M)))
    if r.returncode != 0 and not failed:
        failed = ["(crashed: exit %d)" % r.returncode]
    return failed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", required=True, help="the FlexFlight checkout (copied, never modified)")
    ap.add_argument("--work", required=True, help="scratch directory (source copy and build)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--shared-data", help="reference data (default: SOURCE/../shared/data)")
    ap.add_argument("--only", help="run only mutations whose term contains this text")
    a = ap.parse_args()
    source = os.path.abspath(a.source)
    work = os.path.abspath(a.work)
    src, bld, log = os.path.join(work, "src"), os.path.join(work, "build"), os.path.join(work, "mutation.log")
    os.makedirs(work, exist_ok=True)
    open(log, "w").close()
    shared = a.shared_data or os.path.join(os.path.dirname(source), "shared", "data")

    muts = [m for m in MUTATIONS if not a.only or a.only in m[0]]
    copy_source(source, src)
    for term, where, path, text, _ in muts:
        n = open(os.path.join(src, path)).read().count(text)
        if n != 1:
            print("mutation site not found exactly once (%d times) in %s: %r\n(%s, %s): update %s" %
                  (n, path, text, term, where, __file__))
            return 1
    launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"] if shutil.which("ccache") else []
    r = run(["cmake", "-S", src, "-B", bld, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release", "-DFLEXFLIGHT_BUILD_BENCH=OFF",
             "-DFLEXFLIGHT_SHARED_DATA=" + shared] + launcher, log=log)
    if r.returncode != 0:
        print("configure failed, see " + log)
        return 1
    binary = None

    def build():
        nonlocal binary
        r = run(["cmake", "--build", bld, "-j", str(a.jobs), "--target", TARGET], log=log)
        if r.returncode != 0:
            return False
        for root, _, files in os.walk(bld):
            if TARGET in files:
                binary = os.path.join(root, TARGET)
        return binary is not None

    t0 = time.time()
    if not build():
        print("baseline build failed, see " + log)
        return 1
    base = failing_tests(binary, log)
    if base:
        print("baseline (unmutated) fails: " + ", ".join(base))
        return 1
    print("baseline: all dynamics tests pass (%.0f s)" % (time.time() - t0))
    rows, survivors = [], 0
    for term, where, path, text, repl in muts:
        t1 = time.time()
        f = os.path.join(src, path)
        original = open(f).read()
        open(f, "w").write(original.replace(text, repl))
        try:
            ok = build()
            failed = failing_tests(binary, log) if ok else ["(does not compile)"]
        finally:
            open(f, "w").write(original)
        old = [t for t in failed if not t.startswith(NEW_SUITE)]
        if not failed:
            survivors += 1
        rows.append((term, where, failed, old))
        print("%-55s %-24s %s (%.0f s)" % (term, where, "CAUGHT by %d" % len(failed) if failed else "SURVIVED",
                                           time.time() - t1), flush=True)
    build()  # leave the scratch build unmutated
    print("\n| term | mutated in | failing tests | of which tests older than Coupling3D |")
    print("|---|---|---|---|")
    for term, where, failed, old in rows:
        print("| %s | %s | %s | %s |" % (term, where, ", ".join(failed) if failed else "**none (survived)**",
                                         len(old)))
    print("\n%d mutations, %d caught, %d survived (%.0f s)" % (len(rows), len(rows) - survivors, survivors,
                                                            time.time() - t0))
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
