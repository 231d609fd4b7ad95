#!/usr/bin/env python3
"""The cluster's shape: rho(y) (the density averaged over x, against y/L_y) of the Enskog DSMC
cluster at Delta = 7.842 (../dense1d/cluster_d7.84_cell8, |f1| 0.734) and of the Enskog NS state
with the same |f1| (state_nu0.053_d8.3952, Delta = 8.395; docs/hydro.md 7). The DSMC cluster may
sit at either side wall; the profile is reflected to put it at y = 0 like the NS state.

    python3 docs/data/enskog/hydro/shape.py
"""
import csv, gzip, os
HERE = os.path.dirname(os.path.abspath(__file__))
def rhoy(path):
    op = gzip.open if path.endswith('.gz') else open
    acc = {}
    for r in csv.DictReader(op(path, 'rt')):
        acc.setdefault(float(r['y']), []).append(float(r['n']))
    ys = sorted(acc)
    ly = ys[-1] + (ys[1] - ys[0]) / 2
    return [(y / ly, sum(acc[y]) / len(acc[y])) for y in ys]
def interp(x, p):
    for a, b in zip(p, p[1:]):
        if a[0] <= x <= b[0]:
            w = (x - a[0]) / (b[0] - a[0]); return a[1] + w * (b[1] - a[1])
    return p[0][1] if x < p[0][0] else p[-1][1]
d = rhoy(os.path.join(HERE, '..', 'dense1d', 'cluster_d7.84_cell8', 'fields.csv.gz'))
h = rhoy(os.path.join(HERE, 'state_nu0.053_d8.3952', 'fields.csv'))
if d[0][1] < d[-1][1]:
    d = [(1 - y, n) for y, n in reversed(d)]
print(' y/L_y   DSMC    NS   NS/DSMC - 1')
for y in (0.02, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.98):
    a, b = interp(y, d), interp(y, h)
    print(f'{y:6.2f} {a:6.3f} {b:6.3f} {b / a - 1:+8.3f}')
