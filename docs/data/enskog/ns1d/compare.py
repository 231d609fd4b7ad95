#!/usr/bin/env python3
"""The driven 1D state at alpha = 0.99, nu = 0.1 (261 disks, L_x = 64 sigma = 23.8 lambda_bar of
the disk centres, Delta = 0.5; docs/hydro.md 7): MD against Enskog and Boltzmann DSMC in the box of
the disk centres, and the Navier-Stokes states of the Enskog and the dilute gas
(`refstate --enskog`, ../hydro/ns1d_a0.99_*.csv). Profiles averaged over y; x in sigma from the
first accessible position; n in the centres' mean density; T in m v_b^2. Ratios Enskog/Boltzmann
of each description show the excluded-volume effect with the Knudsen layers divided out.

    python3 docs/data/enskog/ns1d/compare.py
"""
import csv, gzip, math, os
HERE = os.path.dirname(os.path.abspath(__file__))
LAM = 2.645554681335876          # lambda_bar of the centres' density, in sigma
LAM_MD = 2.77424269706906        # lambda_bar of the MD box's density
def prof(path, xscale, xshift, nscale):
    acc = {}
    op = gzip.open if path.endswith('.gz') else open
    for a in csv.DictReader(op(os.path.join(HERE, path), 'rt')):
        x = float(a['x']); acc.setdefault(x, []).append((float(a['n']), float(a['T'])))
    return [(x * xscale - xshift, nscale * sum(v[0] for v in l) / len(l), sum(v[1] for v in l) / len(l))
            for x, l in sorted(acc.items())]
def ns(name):
    rows = csv.DictReader(open(os.path.join(HERE, '..', 'hydro', name)))
    return [(float(r['x_over_lambda']) * LAM, float(r['n_over_nbar']), float(r['T'])) for r in rows]
def interp(x, p, k):
    for a, b in zip(p, p[1:]):
        if a[0] <= x <= b[0]:
            w = (x - a[0]) / (b[0] - a[0]); return a[k] + w * (b[k] - a[k])
    return p[0][k] if x < p[0][0] else p[-1][k]
sets = {'MD': prof('md/fields.csv.gz', LAM_MD, 0.5, (63 * 31) / (64 * 32)),
        'Enskog DSMC': prof('ens/fields.csv.gz', LAM, 0.0, 1.0),
        'Boltzmann DSMC': prof('boltz/fields.csv.gz', LAM, 0.0, 1.0),
        'Enskog NS': ns('ns1d_a0.99_nu0.104961044878.csv'),
        'dilute NS': ns('ns1d_a0.99_nu0.csv')}
xs = [1, 4, 8, 16, 24, 32, 40, 48, 56, 62]
print('T (m v_b^2) at x/sigma ' + ' '.join(f'{x:6d}' for x in xs))
for k, p in sets.items():
    print(f'{k:22s} ' + ' '.join(f'{interp(x, p, 2):6.3f}' for x in xs))
print('n/n_bar')
for k, p in sets.items():
    print(f'{k:22s} ' + ' '.join(f'{interp(x, p, 1):6.3f}' for x in xs))
inner = [x / 4 for x in range(8, 249)]  # 2 .. 62 sigma
def rms(v): return math.sqrt(sum(e * e for e in v) / len(v))
for k in ('Enskog DSMC', 'Boltzmann DSMC', 'Enskog NS', 'dilute NS'):
    dt = [interp(x, sets[k], 2) / interp(x, sets['MD'], 2) - 1 for x in inner]
    dn = [interp(x, sets[k], 1) / interp(x, sets['MD'], 1) - 1 for x in inner]
    print(f'{k:15s} vs MD: T rms {rms(dt):.4f} max {max(map(abs, dt)):.4f}; n rms {rms(dn):.4f} max {max(map(abs, dn)):.4f}')
for a, b in (('Enskog DSMC', 'Boltzmann DSMC'), ('Enskog NS', 'dilute NS'), ('MD', 'Enskog NS'), ('Enskog DSMC', 'Enskog NS'), ('Boltzmann DSMC', 'dilute NS')):
    r = [interp(x, sets[a], 2) / interp(x, sets[b], 2) for x in inner]
    print(f'T {a} / {b}: mean {sum(r) / len(r):.4f} (min {min(r):.4f}, max {max(r):.4f})')
