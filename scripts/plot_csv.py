#!/usr/bin/env python3
"""Plots columns of a FlexFlight results file (results.csv, or results.npy written with
`flexflight run --format npy`) against time into a PNG.

Usage: plot_csv.py RESULTS.csv|RESULTS.npy OUT.png [COLUMN ...]

Without COLUMN arguments every column except time is plotted (at most 36), one small panel per
column ("component.variable" as its title) in a grid of up to three columns.
Exit status: 0 written, 2 usage/input error, 3 matplotlib missing (install python3-matplotlib).
"""
import csv
import sys


def read(path):
    if path.endswith(".npy"):
        import numpy as np  # matplotlib needs numpy: present wherever plotting works
        a = np.load(path)
        if a.dtype.names is None:
            raise ValueError(f"{path}: not a structured array of named columns")
        return list(a.dtype.names), {h: a[h].astype(float).tolist() for h in a.dtype.names}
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
    # One small panel per column (units differ between columns), in a grid of up to 3 columns.
    limit = 36
    if len(names) > limit:
        print(f"plot_csv.py: plotting the first {limit} of {len(names)} columns; name columns to choose", file=sys.stderr)
        names = names[:limit]
    ncol = 1 if len(names) == 1 else 2 if len(names) <= 4 else 3
    nrow = (len(names) + ncol - 1) // ncol
    t = cols["time"]
    fig, axes = plt.subplots(nrow, ncol, figsize=(4.2 * ncol, 2.2 * nrow + 0.5), sharex=True, squeeze=False)
    for k, ax in enumerate(axes.flat):
        if k >= len(names):
            ax.set_visible(False)
            continue
        ax.plot(t, cols[names[k]], lw=1.2)
        ax.set_title(names[k], fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
        if k >= len(names) - ncol:
            ax.set_xlabel("time [s]", fontsize=8)
            ax.xaxis.set_tick_params(labelbottom=True)
    fig.suptitle(csv_path, fontsize=9)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    print(f"plot_csv.py: wrote {png_path} ({len(names)} curves)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
