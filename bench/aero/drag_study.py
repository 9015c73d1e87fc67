#!/usr/bin/python3
"""Drag error against cost for the M 2 diamond wing (bench/aero/run_drag_study.sh writes the CSVs).

usage: drag_study.py <drag dir>... [--png out.png] [--csv results.csv]
(<build>/drag of run_drag_study.sh: its drag_openfoam.csv, drag_core.csv and run logs)

Per solver and mesh family: a Richardson reference F_inf from F(h) = F_inf + C h^p over the three
finest meshes (h = unknowns^(-1/3), p solved for; p = 1 assumed as well where the observed p is
not between 0.5 and 3), the error of each mesh against it, and the cost per unknown and per cell.
The slab families (the 2D section) are compared with exact shock-expansion theory instead.
"""
import csv
import math
import os
import re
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


def tip_factor_linear(n=2000):
    """3D / 2D thickness drag of the rectangular half wing (span 0.5, chord 1) in linear
    supersonic theory: in the Mach cone from the tip's leading edge of each wedge (the diamond is
    three: +t at x = 0, -2t at 0.5, +t at 1) the 2D perturbation is reduced by
    1/2 + asin(beta y' / xi) / pi (y' inboard of the tip, xi behind the wedge's start)."""
    import numpy as np
    beta = math.sqrt(M1 * M1 - 1)
    F = lambda s: np.where(s >= 1, 1.0, 0.5 + np.arcsin(np.minimum(s, 1)) / np.pi)
    x = (np.arange(n) + 0.5) / n
    X, Y = np.meshgrid(x, 0.5 * x)
    u = F(beta * Y / X)
    u = np.where(X > 0.5, u - 2 * F(beta * Y / np.maximum(X - 0.5, 1e-12)), u)
    return float(np.mean(u * np.where(X < 0.5, 1.0, -1.0)))


def richardson(h, F):
    """F_inf, p from three (h, F) pairs, h decreasing; None where the sequence is not monotone."""
    (h1, f1), (h2, f2), (h3, f3) = zip(h, F)
    if (f2 - f1) * (f3 - f2) <= 0:
        return None

    def g(p):  # (f2 - f1) / (f3 - f2) as the model predicts it
        return (h1**p - h2**p) / (h2**p - h3**p) - (f2 - f1) / (f3 - f2)

    lo, hi = 0.3, 6.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    C = (f3 - f2) / (h3**p - h2**p)
    return f3 - C * h3**p, p


def first_order_fit(h, F):
    """F_inf of the least-squares line F = F_inf + C h over all meshes: for a sequence that
    converges at first order (the core's, the slab shows) but scatters by mesh (non-nested
    unstructured meshes), where three meshes give no stable order."""
    n = len(h)
    mh, mf = sum(h) / n, sum(F) / n
    C = sum((a - mh) * (b - mf) for a, b in zip(h, F)) / sum((a - mh)**2 for a in h)
    return mf - C * mh


CORE_COLUMNS = ('solver family size cells control_volumes unknowns Fx iterations cpu_s peak_rss_kB load_before '
                'load_after date command').split()


def read_rows(d):
    """Rows of <d>/drag_openfoam.csv and <d>/drag_core.csv, with the CPU time to a settled drag."""
    rows = []
    for name in ('drag_openfoam.csv', 'drag_core.csv'):
        path = os.path.join(d, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            lines = list(csv.reader(f))
        for v in lines[1:]:
            if len(v) == len(lines[0]):
                r = dict(zip(lines[0], v))
            elif name == 'drag_core.csv':
                # rows of earlier versions of the script: no family (wing), no iteration count
                if len(v) == len(CORE_COLUMNS) - 2:
                    v = v[:1] + ['wing'] + v[1:6] + [''] + v[6:]
                elif len(v) == len(CORE_COLUMNS) - 1:
                    v = v[:7] + [''] + v[7:]
                r = dict(zip(CORE_COLUMNS, v))
            else:
                r = dict(zip(lines[0], v))
            if r.get('Fx') in (None, '', 'nan'):
                continue
            r['family'] = r.get('family') or 'wing'
            r['frac'] = settled_fraction(d, r)
            r['cpu_settled_s'] = float(r['cpu_s']) * r['frac']
            rows.append(r)
            if r.get('Fx_nodal'):  # the same run, drag from the nodal wall pressure
                rows.append(dict(r, Fx=r['Fx_nodal'], family=r['family'] + ' nodal p'))
    return rows


def settled_fraction(d, r, tol=1e-3):
    """Share of the run's steps until Fx stays within tol of its final value (the README's
    criterion): OpenFOAM from the forces file (every 10 steps), the core from its log."""
    if r['solver'] == 'openfoam':
        case = f"of_{r['size']}" if r['family'] == 'wing' else f"of_{r['family']}_{r['size']}"
        path = os.path.join(d, case, 'postProcessing', 'forces', '0', 'force.dat')
        fx = []
        with open(path) as f:
            for line in f:
                if not line.startswith('#'):
                    fx.append(float(line.replace('(', ' ').replace(')', ' ').split()[1]))
        k = len(fx)
        while k > 0 and abs(fx[k - 1] - fx[-1]) <= tol * abs(fx[-1]):
            k -= 1
        return min(1.0, (k + 1) / len(fx))
    tag = {'--no-limiter': '_nolim', 'ybox': '_ybox1'}
    suffix = next((v for key, v in tag.items() if key in r.get('command', '')), '')
    fam = r['family'].replace(' nodal p', '')
    for log in (f"core_{fam}_{r['size']}{suffix}.log", f"core_{r['size']}.log"):
        path = os.path.join(d, log)
        if os.path.exists(path):
            text = open(path).read()
            n = re.search(r'(\d+) iterations \(', text)
            k = re.search(r'settled within [^ ]+ % at iteration (\d+)', text)
            if n and k:
                r['iterations'] = n.group(1)
                return int(k.group(1)) / int(n.group(1))
    return 1.0


def main(argv):
    args = [a for a in argv[1:] if not a.startswith('--')]
    opts = dict(zip(argv[1::1], argv[2::1]))
    if not args:
        sys.exit(__doc__)
    png, out_csv = opts.get('--png'), opts.get('--csv')
    args = [a for a in args if a not in (png, out_csv)]
    w = 0.1  # diamond_slab.geo's width
    rows = [r for d in args for r in read_rows(d)]
    D2 = shock_expansion_drag_per_span()
    tip = tip_factor_linear()
    wing_ref = 0.5 * D2 * tip
    print(f"shock-expansion theory: 2D drag per unit span {D2:.6e}; half wing (span 0.5) {0.5 * D2:.6e}; "
          f"slab (span {w}) {w * D2:.6e}; linear-theory tip factor {tip:.5f}: half wing {wing_ref:.6e}")
    groups = {}
    for r in rows:
        tag = ' no limiter' if '--no-limiter' in r.get('command', '') else (
            ' ybox 1' if 'ybox' in r.get('command', '') else '')
        groups.setdefault((r['solver'], r['family'] + tag), []).append(r)
    series, table, notes = {}, [], []
    for (solver, fam), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r['unknowns']))
        n = [int(r['unknowns']) for r in rs]
        cells = [int(r['cells']) for r in rs]
        F = [float(r['Fx']) for r in rs]
        cpu = [r['cpu_settled_s'] for r in rs]
        h = [x**(-1 / 3) for x in n]
        # The reference of the errors: theory, independent of both codes (the slab: exact; the
        # wing: 2D shock-expansion x linear tip factor). The per-solver extrapolations are printed
        # beside it: this core's non-nested meshes scatter too much for a stable observed order.
        ref = w * D2 if fam.startswith('slab') else wing_ref
        label = 'theory'
        if len(F) >= 3:
            rich = richardson(h[-3:], F[-3:])
            p1 = first_order_fit(h, F)
            print(f"{solver} {fam}: Richardson (3 finest) " +
                  (f"F_inf = {rich[0]:.6e}, observed order {rich[1]:.2f}" if rich else "gives no order in [0.3, 6]") +
                  f"; first-order least-squares fit over {len(F)} meshes F_inf = {p1:.6e}")
            notes.append(f"{solver} {fam}: Richardson of the 3 finest " +
                         (f"{rich[0]:.6e} (order {rich[1]:.2f})" if rich else "none (no order in [0.3, 6])") +
                         f", first-order least-squares fit {p1:.6e}")
        common = w * D2 if fam.startswith('slab') else wing_ref
        for r, ni, ci, f, c in zip(rs, n, cells, F, cpu):
            err = f / ref - 1 if ref else float('nan')
            print(f"  {r['size']:>5} cells {ci:>7} unknowns {ni:>8} Fx {f:.6e} {100 * err:+8.3f} % "
                  f"(theory {100 * (f / common - 1):+7.3f} %) "
                  f"cpu {float(r['cpu_s']):8.2f} s, to settled {c:8.2f} s = {1e6 * c / ni:7.1f} us/unknown, "
                  f"{1e6 * c / ci:7.1f} us/cell")
            table.append([solver, fam, r['size'], ci, ni, r['Fx'], f'{ref:.6e}' if ref else '', label,
                          f'{100 * err:+.3f}', f'{100 * (f / common - 1):+.3f}', r['cpu_s'], f'{c:.2f}', f'{1e6 * c / ni:.1f}', f'{1e6 * c / ci:.1f}',
                          r.get('steps') or r.get('iterations', ''), r['peak_rss_kB'], r['load_before'],
                          r['load_after'], r['date'], r.get('command', '').strip()])
        series[(solver, fam)] = (n, cpu, [abs(f / ref - 1) if ref else float('nan') for f in F], label,
                                 [abs(f / common - 1) for f in F])
    if out_csv:
        with open(out_csv, 'w', newline='') as f:
            f.write('# M 2 diamond wing drag study (bench/aero/run_drag_study.sh, drag_study.py); serial;\n'
                    '# cpu = user + sys by /usr/bin/time -v; cpu_settled = cpu x share of steps until Fx stays '
                    'within 0.1 % of its final value; loads = /proc/loadavg before and after\n'
                    f'# reference: theory, half wing {wing_ref:.6e}, slab {w * D2:.6e}\n')
            for line in notes:
                f.write(f'# {line}\n')
            wr = csv.writer(f)
            wr.writerow(['solver', 'family', 'size', 'cells', 'unknowns', 'Fx', 'reference', 'reference_is',
                         'error_percent', 'error_vs_theory_percent', 'cpu_s', 'cpu_settled_s', 'us_per_unknown', 'us_per_cell',
                         'steps_or_iterations', 'peak_rss_kB', 'load_before', 'load_after', 'date', 'command'])
            wr.writerows(table)
        print('wrote', out_csv)
    if png and series:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
        for (solver, fam), (n, cpu, e, label, ec) in series.items():
            if fam.endswith(('no limiter', 'ybox 1')):
                continue
            name = f'{"rhoCentralFoam" if solver == "openfoam" else "this core"}, {fam}'
            ls = '--' if 'nodal' in fam else '-'
            ax[0].loglog(cpu, e, 'o' + ls, label=name, ms=4)
            ax[1].loglog(n, e, 'o' + ls, label=name, ms=4)
        ax[0].set_xlabel('CPU time (user + sys) to a settled drag [s], serial, loaded machine')
        ax[1].set_xlabel('unknowns (5 per cell / per control volume)')
        for a in ax:
            a.set_ylabel('|drag error| against theory')
            a.axhline(5e-3, color='gray', lw=0.8, ls=':')
            a.grid(True, which='both', lw=0.3)
        ax[0].legend(fontsize=6.5)
        fig.suptitle('M 2 diamond wing, inviscid: drag error against cost (wing: 2D shock-expansion x linear '
                     'tip factor; slab: exact)', fontsize=9)
        fig.tight_layout()
        fig.savefig(png, dpi=80)
        print('wrote', png)


if __name__ == '__main__':
    main(sys.argv)
