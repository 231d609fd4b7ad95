# Seed-average collect.py output into sweep.csv columns and apply the threshold rule of src/sweep/dc.c.
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {}
for r in rows:
    by.setdefault(float(r['delta']), []).append(r)
pts = []
print('delta,f1,f1_err,noise_floor,steady_time,samples,n_seeds,n_ok,n_steady', file=open(sys.argv[2], 'w'))
out = open(sys.argv[2], 'a')
for d in sorted(by):
    rs = by[d]; k = len(rs)
    f = [abs(float(r['f1'])) for r in rs]
    fm = sum(f) / k
    e = math.sqrt(sum(float(r['f1_err']) ** 2 for r in rs)) / k
    if k > 1:
        v = sum((x - fm) ** 2 for x in f) / (k - 1)
        e = max(e, math.sqrt(v / k))
    fl = sum(float(r['noise_floor']) for r in rs) / k
    st = max(float(r['steady_time']) for r in rs)
    pts.append((d, fm, e, fl))
    print('%g,%.6g,%.6g,%.6g,%g,0,%d,%d,0' % (d, fm, e, fl, st, k, k), file=out)
def cross(d0, r0, d1, r1, fac):
    l0, l1, lf = math.log(max(r0, 1e-300)), math.log(max(r1, 1e-300)), math.log(fac)
    if not l1 > l0: return 0.5 * (d0 + d1)
    t = min(1, max(0, (lf - l0) / (l1 - l0))); return d0 + t * (d1 - d0)
for fac in (5, 10, 20):
    j = None
    for i, p in enumerate(pts):
        if p[1] < fac * p[3]: j = i
    if j is None or j + 1 == len(pts):
        print('factor %d: not bracketed' % fac); continue
    a, b = pts[j], pts[j + 1]
    c = cross(a[0], a[1] / a[3], b[0], b[1] / b[3], fac)
    cp = cross(a[0], (a[1] + a[2]) / a[3], b[0], (b[1] + b[2]) / b[3], fac)
    cm = cross(a[0], (a[1] - a[2]) / a[3], b[0], (b[1] - b[2]) / b[3], fac)
    err = math.sqrt((0.5 * abs(cp - cm)) ** 2 + (b[0] - a[0]) ** 2 / 12)
    print('factor %d: Delta_c = %.3f +- %.3f  [%g, %g]' % (fac, c, err, a[0], b[0]))
