#!/usr/bin/python3
"""Drag error against cost for the M 2 diamond wing (bench/aero/run_drag_study.sh writes the CSVs).

usage: drag_study.py <drag_openfoam.csv> <drag_core.csv> [--png out.png] [--slab-width w]

Per solver and mesh family: a Richardson reference F_inf from F(h) = F_inf + C h^p over the three
finest meshes (h = unknowns^(-1/3), p solved for; p = 1 assumed as well where the observed p is
not between 0.5 and 3), the error of each mesh against it, and the cost per unknown and per cell.
The slab families (the 2D section) are compared with exact shock-expansion theory instead.
"""
import csv
import math
import sys

GAMMA, M1, THICK = 1.4, 2.0, 0.04  # the peer case: p = 1, rho = 1.4, |U| = 2


def shock_expansion_drag_per_span():
    """Exact 2D drag per unit span of the 4 % diamond airfoil (chord 1) at M 2, p_inf = 1."""
    g, th = GAMMA, math.atan(THICK)

    def bisect(f, lo, hi):
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
        return 0.5 * (lo + hi)

    # weak oblique shock at the leading edge
    beta = bisect(lambda b: math.tan(th) - 2 / math.tan(b) * (M1**2 * math.sin(b)**2 - 1) /
                  (M1**2 * (g + math.cos(2 * b)) + 2), math.asin(1 / M1) + 1e-12, math.radians(64))
    mn1 = M1 * math.sin(beta)
    p2 = 1 + 2 * g / (g + 1) * (mn1**2 - 1)
    m2 = math.sqrt((1 + (g - 1) / 2 * mn1**2) / (g * mn1**2 - (g - 1) / 2)) / math.sin(beta - th)
    # Prandtl-Meyer expansion through 2 th at the ridge, isentropic
    nu = lambda m: (math.sqrt((g + 1) / (g - 1)) * math.atan(math.sqrt((g - 1) / (g + 1) * (m * m - 1))) -
                    math.atan(math.sqrt(m * m - 1)))
    m3 = bisect(lambda m: nu(m) - nu(m2) - 2 * th, 1.0001, 10.0)
    p0 = lambda m: (1 + (g - 1) / 2 * m * m)**(g / (g - 1))
    p3 = p2 * p0(m2) / p0(m3)
    return 2 * (p2 - p3) * THICK / 2  # two sides, each face rises t/2


def richardson(h, F):
    """F_inf, p from three (h, F) pairs, h decreasing; None where the sequence is not monotone."""
    (h1, f1), (h2, f2), (h3, f3) = zip(h, F)
    if (f2 - f1) * (f3 - f2) <= 0:
        return None

    def g(p):  # (f2 - f1) / (f3 - f2) as the model predicts it
        return (h1**p - h2**p) / (h2**p - h3**p) - (f2 - f1) / (f3 - f2)

    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    C = (f3 - f2) / (h3**p - h2**p)
    return f3 - C * h3**p, p


def fixed_order(h, F, p):
    """F_inf from the two finest meshes for an assumed order p."""
    (h2, f2), (h3, f3) = zip(h[-2:], F[-2:])
    return f3 + (f3 - f2) / ((h2 / h3)**p - 1)


def read(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r.get('Fx') not in (None, '', 'nan')]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    png = argv[argv.index('--png') + 1] if '--png' in argv else None
    w = float(argv[argv.index('--slab-width') + 1]) if '--slab-width' in argv else 0.1
    rows = read(argv[1]) + read(argv[2])
    D2 = shock_expansion_drag_per_span()
    print(f"shock-expansion theory: 2D drag per unit span {D2:.6e}; half wing (span 0.5) {0.5 * D2:.6e}; "
          f"slab (span {w}) {w * D2:.6e}")
    groups = {}
    for r in rows:
        fam = r.get('family') or 'wing'
        groups.setdefault((r['solver'], fam), []).append(r)
    series = {}
    for (solver, fam), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r['unknowns']))
        n = [int(r['unknowns']) for r in rs]
        cells = [int(r['cells']) for r in rs]
        F = [float(r['Fx']) for r in rs]
        cpu = [float(r['cpu_s']) for r in rs]
        h = [x**(-1 / 3) for x in n]
        exact = w * D2 if fam.startswith('slab') else None
        ref, label = exact, 'shock-expansion theory'
        if len(F) >= 3:
            rich = richardson(h[-3:], F[-3:])
            p1 = fixed_order(h, F, 1.0)
            if rich and 0.5 <= rich[1] <= 3:
                print(f"{solver} {fam}: Richardson (3 finest) F_inf = {rich[0]:.6e}, observed order {rich[1]:.2f};"
                      f" first-order extrapolation {p1:.6e}")
            else:
                print(f"{solver} {fam}: 3 finest give no order in [0.5, 3] ({rich}); first-order extrapolation"
                      f" {p1:.6e}")
            if ref is None:
                ref, label = (rich[0], f'Richardson p={rich[1]:.2f}') if rich and 0.5 <= rich[1] <= 3 else (
                    p1, 'Richardson p=1')
        for r, ni, ci, f, c in zip(rs, n, cells, F, cpu):
            err = f'{100 * (f / ref - 1):+.3f} %' if ref else ''
            print(f"  {r['size']:>5} cells {ci:>7} unknowns {ni:>8} Fx {f:.6e} {err:>10} cpu {c:8.2f} s = "
                  f"{1e6 * c / ni:7.1f} us/unknown, {1e6 * c / ci:7.1f} us/cell")
        if ref:
            series[(solver, fam)] = (n, cpu, [abs(f / ref - 1) for f in F], label)
    if png and series:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for (solver, fam), (n, cpu, e, label) in series.items():
            name = f'{"rhoCentralFoam" if solver == "openfoam" else "this core"} {fam} (ref: {label})'
            ax[0].loglog(cpu, e, 'o-', label=name)
            ax[1].loglog(n, e, 'o-', label=name)
        ax[0].set_xlabel('CPU time (user + sys) [s], serial')
        ax[1].set_xlabel('unknowns (5 per cell / per control volume)')
        for a in ax:
            a.set_ylabel('|drag error|')
            a.axhline(5e-3, color='gray', lw=0.8, ls='--')
            a.grid(True, which='both', lw=0.3)
        ax[0].legend(fontsize=7)
        fig.suptitle('M 2 diamond wing, inviscid: drag error against cost', fontsize=10)
        fig.tight_layout()
        fig.savefig(png, dpi=90)
        print('wrote', png)


if __name__ == '__main__':
    main(sys.argv)
