#!/usr/bin/python3
"""Drag error against cost for the M 2 diamond wing (bench/aero/run_drag_study.sh writes the CSVs).

usage: drag_study.py <drag dir>... [--png out.png] [--csv results.csv]
(<build>/drag of run_drag_study.sh: its drag_openfoam.csv, drag_core.csv and run logs)

Per solver and mesh family: a Richardson reference F_inf from F(h) = F_inf + C h^p over the three
finest meshes (h = unknowns^(-1/3), p solved for; p = 1 assumed as well where the observed p is
not between 0.5 and 3), the error of each mesh against it, and the cost per unknown and per cell.
The slab families (the 2D section) are compared with exact shock-expansion theory instead.
The wing is also compared with rhoCentralFoam's own sequence: Richardson over its three finest
meshes where the increments shrink, else its finest run (said so). Printed at the end: the first
run within 0.5 % of each reference per solver and mesh family, with the CPU-time ratio of
rhoCentralFoam's to this core's, and the tip strip's drag per span from the wing wall CSVs.
"""
import csv
import glob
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


def tip_strip(path, width=0.05):
    """Drag per unit span of the strip within `width` of the tip (z = max) over that of the strip
    [0, 2 width) at the root, from an aero_diamond_wing --wall-csv file (nodal wall pressure)."""
    rows = list(csv.DictReader(open(path)))
    z = [float(r['z']) for r in rows]
    tip = max(z)
    fx = [(float(r['p']) - 1) * float(r['Sx']) for r in rows]
    strip = sum(f for f, zz in zip(fx, z) if zz >= tip - width) / width
    root = sum(f for f, zz in zip(fx, z) if zz < 2 * width) / (2 * width)
    return strip / root


def first_within(rs, F, ref, tol=5e-3):
    """Index of the first run (coarsest first) within tol of ref, and whether every finer run
    stays within; None if none is."""
    for k, f in enumerate(F):
        if abs(f / ref - 1) <= tol:
            return k, all(abs(g / ref - 1) <= tol for g in F[k:])
    return None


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
            elif name == 'drag_openfoam.csv' and 'family' not in lines[0] and len(v) == len(lines[0]) + 1:
                r = dict(zip(lines[0][:1] + ['family'] + lines[0][1:], v))  # newer row, older header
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
    tag = {'--no-limiter': '_nolim', 'ybox': '_ybox1', '--wall-flux reconstructed': '_wf', '--sharp-edges': '_split'}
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
    rows, seen = [], set()
    for d in args:  # a run found in two folders counts once
        for r in read_rows(d):
            key = (r['solver'], r['family'], r['size'], r['date'], r.get('command', ''))
            if key not in seen:
                seen.add(key)
                rows.append(r)
    D2 = shock_expansion_drag_per_span()
    tip = tip_factor_linear()
    wing_ref = 0.5 * D2 * tip
    print(f"shock-expansion theory: 2D drag per unit span {D2:.6e}; half wing (span 0.5) {0.5 * D2:.6e}; "
          f"slab (span {w}) {w * D2:.6e}; linear-theory tip factor {tip:.5f}: half wing {wing_ref:.6e}")
    groups = {}
    for r in rows:
        cmd = r.get('command', '')
        tag = ' no limiter' if '--no-limiter' in cmd else (' ybox 1' if 'ybox' in cmd else '')
        if '--wall-flux reconstructed' in cmd:
            tag += ' wall flux reconstructed'
        if '--sharp-edges' in cmd:
            tag += ' split edges'
        groups.setdefault((r['solver'], r['family'] + tag), []).append(r)
    for rs in groups.values():
        rs.sort(key=lambda r: int(r['unknowns']))
    # The wing's second reference: rhoCentralFoam's own sequence, Richardson over its three
    # finest meshes with the observed order (none where the increments do not shrink).
    of_wing = groups.get(('openfoam', 'wing'), [])
    of_ref, of_name = None, 'rhoCentralFoam extrapolated'
    if len(of_wing) >= 3:
        hs = [int(r['unknowns'])**(-1 / 3) for r in of_wing[-3:]]
        Fs = [float(r['Fx']) for r in of_wing[-3:]]
        rich = richardson(hs, Fs)
        sizes = '/'.join(r['size'] for r in of_wing[-3:])
        incr = [Fs[1] - Fs[0], Fs[2] - Fs[1]]
        if rich:
            of_ref = rich[0]
            pre = (' (pre-asymptotic: the order is far from the scheme\'s 1-2)' if not 0.8 <= rich[1] <= 2.5 else '')
            msg = (f"wing reference from rhoCentralFoam {sizes}: Richardson {rich[0]:.6e}, observed order "
                   f"{rich[1]:.2f}{pre}; increments {incr[0]:+.3e} {incr[1]:+.3e}")
        else:
            # No extrapolation: its finest settled run stands in, labelled as such.
            of_ref = Fs[-1]
            of_name = f"rhoCentralFoam {of_wing[-1]['size']}"
            msg = (f"wing reference from rhoCentralFoam {sizes}: no Richardson extrapolation (increments "
                   f"{incr[0]:+.3e} {incr[1]:+.3e} neither shrink with one sign: pre-asymptotic); its finest run, "
                   f"{of_wing[-1]['size']}, {Fs[-1]:.6e} ({100 * (Fs[-1] / wing_ref - 1):+.3f} % from linear "
                   f"theory), stands in")
        print(msg)
    series, table, notes = {}, [], [msg] if len(of_wing) >= 3 else []
    firsts = []
    for (solver, fam), rs in sorted(groups.items()):
        n = [int(r['unknowns']) for r in rs]
        cells = [int(r['cells']) for r in rs]
        F = [float(r['Fx']) for r in rs]
        cpu = [r['cpu_settled_s'] for r in rs]
        h = [x**(-1 / 3) for x in n]
        # The reference of the errors: theory, independent of both codes (the slab: exact; the
        # wing: 2D shock-expansion x linear tip factor). The per-solver extrapolations are printed
        # beside it: this core's non-nested meshes scatter too much for a stable observed order.
        slab = fam.startswith('slab')
        ref = w * D2 if slab else wing_ref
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
        refs = [('theory', ref)] + ([] if slab or of_ref is None else [(of_name, of_ref)])
        for name, rv in refs:
            fw = first_within(rs, F, rv)
            if fw:
                k, stays = fw
                firsts.append((name, slab, solver, fam, rs[k], F[k] / rv - 1, cpu[k], stays))
        for r, ni, ci, f, c in zip(rs, n, cells, F, cpu):
            err = f / ref - 1
            e2 = f'{100 * (f / of_ref - 1):+.3f}' if of_ref and not slab else ''
            print(f"  {r['size']:>5} cells {ci:>7} unknowns {ni:>8} Fx {f:.6e} {100 * err:+8.3f} % " +
                  (f"({of_name} {e2} %) " if e2 else '') +
                  f"cpu {float(r['cpu_s']):8.2f} s, to settled {c:8.2f} s = {1e6 * c / ni:7.1f} us/unknown, "
                  f"{1e6 * c / ci:7.1f} us/cell, load {r['load_before']} -> {r['load_after']}")
            table.append([solver, fam, r['size'], ci, ni, r['Fx'], f'{ref:.6e}', label, f'{100 * err:+.3f}', e2,
                          r['cpu_s'], f'{c:.2f}', f'{1e6 * c / ni:.1f}', f'{1e6 * c / ci:.1f}',
                          r.get('steps') or r.get('iterations', ''), r['peak_rss_kB'], r['load_before'],
                          r['load_after'], r['date'], r.get('command', '').strip()])
        series[(solver, fam)] = (n, cpu, [abs(f / ref - 1) for f in F], label,
                                 [abs(f / of_ref - 1) for f in F] if of_ref and not slab else None)
    # The goal: the first run within 0.5 % of the reference, per solver and mesh family, and the
    # CPU-time ratio of rhoCentralFoam's to each of this core's.
    print('first run within 0.5 % of the reference (CPU to a settled drag):')
    for name, slab, solver, fam, r, e, c, stays in firsts:
        of = [x for x in firsts if x[0] == name and x[1] == slab and x[2] == 'openfoam' and
              x[3] == ('slab' if slab else 'wing')]
        ratio = f", rhoCentralFoam / this = {of[0][6] / c:.1f}x" if of and solver == 'core' else ''
        line = (f"{'slab' if slab else 'wing'} vs {name}: {solver} {fam} {r['size']} ({r['unknowns']} unknowns) "
                f"{100 * e:+.3f} %, {c:.2f} s{'' if stays else ' (a finer mesh leaves the band)'}{ratio}")
        print('  ' + line)
        notes.append('first within 0.5 %: ' + line)
    walls = {}
    for d in args:
        for path in sorted(glob.glob(os.path.join(d, 'core_wing*_wall.csv'))):
            walls.setdefault(os.path.basename(path), path)
    for path in walls.values():
        if True:
            line = f"tip strip (z > 0.45) / root strip (z < 0.1) drag per span, {os.path.basename(path)}: {tip_strip(path):.3f}"
            print(line)
            notes.append(line)
    if out_csv:
        with open(out_csv, 'w', newline='') as f:
            f.write('# M 2 diamond wing drag study (bench/aero/run_drag_study.sh, drag_study.py); serial;\n'
                    '# cpu = user + sys by /usr/bin/time -v; cpu_settled = cpu x share of steps until Fx stays '
                    'within 0.1 % of its final value; loads = /proc/loadavg before and after\n'
                    f'# reference: theory, half wing {wing_ref:.6e}, slab {w * D2:.6e}' +
                    (f'; wing also against {of_name} {of_ref:.6e} (error_vs_openfoam_reference_percent)' if of_ref else '') + '\n')
            for line in notes:
                f.write(f'# {line}\n')
            wr = csv.writer(f)
            wr.writerow(['solver', 'family', 'size', 'cells', 'unknowns', 'Fx', 'reference', 'reference_is',
                         'error_percent', 'error_vs_openfoam_reference_percent', 'cpu_s', 'cpu_settled_s', 'us_per_unknown', 'us_per_cell',
                         'steps_or_iterations', 'peak_rss_kB', 'load_before', 'load_after', 'date', 'command'])
            wr.writerows(table)
        print('wrote', out_csv)
    if png and series:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 2, figsize=(12, 9))
        for (solver, fam), (n, cpu, e, label, e_of) in series.items():
            if fam.endswith(('no limiter', 'ybox 1')):
                continue
            row = 0 if fam.startswith('slab') else 1
            name = f'{"rhoCentralFoam" if solver == "openfoam" else "this core"}, {fam}'
            ls = '--' if 'nodal' in fam or 'wall flux' in fam else '-'
            l0, = ax[row][0].loglog(cpu, e, 'o' + ls, label=name, ms=4)
            ax[row][1].loglog(n, e, 'o' + ls, label=name, ms=4, color=l0.get_color())
            if e_of:  # the wing against rhoCentralFoam's extrapolation: open markers, dotted
                ax[row][0].loglog(cpu, e_of, 's:', ms=3, mfc='none', color=l0.get_color(), lw=0.8)
                ax[row][1].loglog(n, e_of, 's:', ms=3, mfc='none', color=l0.get_color(), lw=0.8)
        ref_text = (f' (squares, dotted: against {of_name}, {of_ref:.4e})' if of_ref else '')
        for row, what in ((0, 'slab: |error| against exact shock-expansion theory'),
                          (1, 'half wing: |error| against linear theory 5.1720e-3' + ref_text)):
            ax[row][0].set_xlabel('CPU time (user + sys) to a settled drag [s], serial, loaded machine')
            ax[row][1].set_xlabel('unknowns (5 per cell / per control volume)')
            for a in ax[row]:
                a.set_ylabel('|drag error|')
                a.set_title(what, fontsize=8)
                a.axhline(5e-3, color='gray', lw=0.8, ls=':')
                a.grid(True, which='both', lw=0.3)
            ax[row][0].legend(fontsize=6)
        fig.suptitle('M 2 diamond wing and its 2D section, inviscid: drag error against cost', fontsize=9)
        fig.tight_layout()
        fig.savefig(png, dpi=80)
        print('wrote', png)


if __name__ == '__main__':
    main(sys.argv)
