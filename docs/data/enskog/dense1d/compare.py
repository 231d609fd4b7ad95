#!/usr/bin/env python3
"""The driven 1D state at nu = 0.053 (docs/dsmc.md, "Excluded volume"): MD (102 disks, L_x = 20
sigma, Delta = 4) against Boltzmann and Enskog DSMC in the box of the disk centres (L_x - sigma,
L_y - sigma, lengths in lambda_bar of the centres' density); profiles averaged over y, x in
sigma from the first accessible position, n in the centres' mean density.

    python3 docs/data/enskog/dense1d/compare.py
"""
import csv, gzip, math, os
HERE = os.path.dirname(os.path.abspath(__file__))
def prof(path, xscale, xshift, nscale):
    acc = {}
    for a in csv.DictReader(gzip.open(os.path.join(HERE, path), 'rt')):
        x = float(a['x']); acc.setdefault(x, []).append((float(a['n']), float(a['T'])))
    return [(x * xscale - xshift, nscale * sum(v[0] for v in l) / len(l), sum(v[1] for v in l) / len(l))
            for x, l in sorted(acc.items())]
def interp(x, p, k):
    for a, b in zip(p, p[1:]):
        if a[0] <= x <= b[0]:
            w = (x - a[0]) / (b[0] - a[0]); return a[k] + w * (b[k] - a[k])
    return p[0][k] if x < p[0][0] else p[-1][k]
lam_acc = 5.202780777259842; lam_md = 5.5459355387180187
md = prof('md/fields.csv.gz', lam_md, 0.5, 1501 / 1600)
for name in ('boltz', 'ens'):
    try:
        d = prof(name + '/fields.csv.gz', lam_acc, 0.0, 1.0)
    except FileNotFoundError:
        continue
    inner = [r for r in d if 1.0 < r[0] < 18.0]
    dn = [r[1] / interp(r[0], md, 1) - 1 for r in inner]
    dt = [r[2] / interp(r[0], md, 2) - 1 for r in inner]
    rms = lambda v: math.sqrt(sum(e * e for e in v) / len(v))
    print(f"{name}: n/n_MD - 1 rms {rms(dn):.4f} max {max(map(abs, dn)):.4f} (first {dn[0]:+.3f}, last {dn[-1]:+.3f}); "
          f"T/T_MD - 1 rms {rms(dt):.4f} max {max(map(abs, dt)):.4f} (first {dt[0]:+.3f}, last {dt[-1]:+.3f})")

