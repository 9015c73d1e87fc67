#!/usr/bin/env python3
"""Plots columns of a FlexFlight results CSV against time into a PNG.

Usage: plot_csv.py RESULTS.csv OUT.png [COLUMN ...]

Without COLUMN arguments every numeric column except time is plotted, grouped into one panel per
component (the part of "component.variable" before the first dot), at most 8 curves per panel.
Exit status: 0 written, 2 usage/input error, 3 matplotlib missing (install python3-matplotlib).
"""
import csv
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file")
    header, body = rows[0], rows[1:]
    cols = {h: [] for h in header}
    for r in body:
        for h, v in zip(header, r):
            try:
                cols[h].append(float(v))
            except ValueError:
                cols[h].append(float("nan"))
    return header, cols


def main(argv):
    if len(argv) < 3 or argv[1] in ("-h", "--help"):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    csv_path, png_path, wanted = argv[1], argv[2], argv[3:]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_csv.py: matplotlib is not installed (apt-get install python3-matplotlib)", file=sys.stderr)
        return 3
    try:
        header, cols = read(csv_path)
    except (OSError, ValueError) as e:
        print(f"plot_csv.py: {e}", file=sys.stderr)
        return 2
    if "time" not in cols:
        print(f"plot_csv.py: {csv_path}: no 'time' column", file=sys.stderr)
        return 2
    names = wanted or [h for h in header if h != "time"]
    missing = [n for n in names if n not in cols]
    if missing:
        print(f"plot_csv.py: {csv_path}: no column(s) {', '.join(missing)}; have {', '.join(header)}", file=sys.stderr)
        return 2
    groups = {}
    for n in names:
        groups.setdefault(n.split(".", 1)[0], []).append(n)
    panels = []
    for comp, members in groups.items():
        for i in range(0, len(members), 8):
            panels.append((comp, members[i:i + 8]))
    t = cols["time"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 * len(panels) + 0.6), sharex=True, squeeze=False)
    for ax, (comp, members) in zip(axes[:, 0], panels):
        for n in members:
            ax.plot(t, cols[n], label=n.split(".", 1)[-1])
        ax.set_title(comp, fontsize=10, loc="left")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best", ncol=2)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    print(f"plot_csv.py: wrote {png_path} ({len(names)} curves)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
