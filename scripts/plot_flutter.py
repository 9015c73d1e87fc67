#!/usr/bin/env python3
"""Plots the result of `flexflight flutter` into a PNG.

Usage: plot_flutter.py OUTDIR OUT.png

Reads OUTDIR/flutter.csv (one row per run), OUTDIR/flutter_result.txt (flutter point, fitted
signals) and the runs' results.csv. Left: damping ratio of the selected mode against the speed
index V* (scan points, refinement points, the flutter point). Right: time histories of every
fitted signal at the lowest scanned speed, the run nearest the flutter point and the highest
scanned speed (sub-critical, critical, super-critical).
Exit status: 0 written, 2 usage/input error, 3 matplotlib missing (install python3-matplotlib).
"""
import csv
import os
import sys


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header, body = rows[0], rows[1:]
    return [dict(zip(header, r)) for r in body], header


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float("nan")


def main(argv):
    if len(argv) != 3 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out_dir, png = argv[1], argv[2]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_flutter.py: matplotlib is not installed (apt-get install python3-matplotlib)", file=sys.stderr)
        return 3
    try:
        runs, _ = read_csv(os.path.join(out_dir, "flutter.csv"))
        result = {}
        with open(os.path.join(out_dir, "flutter_result.txt")) as f:
            for line in f:
                if "=" in line:
                    k, v = line.split("=", 1)
                    result[k.strip()] = v.strip()
    except (OSError, ValueError) as e:
        print(f"plot_flutter.py: {e}", file=sys.stderr)
        return 2
    ok = [r for r in runs if r.get("ok") == "1"]
    if not ok:
        print("plot_flutter.py: no successful run to plot", file=sys.stderr)
        return 2
    signals = [s for s in result.get("signals", "").split(",") if s]

    scan = sorted((r for r in ok if r["phase"] == "scan"), key=lambda r: num(r["V_star"]))
    refine = [r for r in ok if r["phase"] == "refine"]
    found = result.get("found") == "1"
    vf = num(result.get("V_star"))
    shown = []
    if scan:
        shown.append(("sub-critical", scan[0]))
    near = min(ok, key=lambda r: abs(num(r["zeta"])))
    shown.append(("near flutter", near))
    if scan and scan[-1] is not scan[0]:
        shown.append(("super-critical", scan[-1]))

    rows = max(1, len(signals))
    fig = plt.figure(figsize=(12, max(4.5, 2.6 * rows)))
    grid = fig.add_gridspec(rows, 2, width_ratios=[1.0, 1.4])
    ax = fig.add_subplot(grid[:, 0])
    ax.plot([num(r["V_star"]) for r in scan], [num(r["zeta"]) for r in scan], "o-", label="scan")
    if refine:
        ax.plot([num(r["V_star"]) for r in refine], [num(r["zeta"]) for r in refine], "x", ms=8, label="refinement")
    ax.axhline(0.0, color="0.5", lw=0.8)
    if found:
        ax.axvline(vf, color="C3", ls="--", lw=1.0,
                   label=f"flutter V* = {vf:.5g}, omega/omega_a = {num(result.get('omega_ratio')):.4g}")
    ax.set_xlabel("speed index V* = V / (b omega_alpha sqrt(mu))")
    ax.set_ylabel("damping ratio zeta (selected mode)")
    ax.set_title("damping vs speed index")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)

    for i, s in enumerate(signals):
        a = fig.add_subplot(grid[i, 1])
        for label, r in shown:
            path = os.path.join(r["dir"], "results.csv")
            try:
                data, header = read_csv(path)
            except (OSError, ValueError):
                continue
            if s not in header:
                continue
            a.plot([num(d["time"]) for d in data], [num(d[s]) for d in data], lw=0.9,
                   label=f"{label}: V* = {num(r['V_star']):.4g}")
        a.set_title(s, fontsize=9)
        a.grid(True, alpha=0.3)
        a.tick_params(labelsize=8)
        if i == 0:
            a.legend(fontsize=7)
        if i == rows - 1:
            a.set_xlabel("time, s")
    fig.tight_layout()
    try:
        fig.savefig(png, dpi=110)
    except OSError as e:
        print(f"plot_flutter.py: {png}: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
