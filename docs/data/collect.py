# Rebuild per-case |f1|, error and floor from a sweep's case directories (same definitions as src/order).
import csv, math, os, sys, glob
def case(d, mx, lo=0.75):
    rows = list(csv.DictReader(open(os.path.join(d, 'fields.csv'))))
    n = [float(r['n']) for r in rows]
    my = len(n) // mx
    cols = [ix for ix in range(mx) if (ix + 0.5) / mx >= lo]
    rb = [0.0] * my
    for ix in cols:
        m = sum(n[iy * mx + ix] for iy in range(my)) / my
        for iy in range(my):
            rb[iy] += n[iy * mx + ix] / m - 1
    rb = [v / len(cols) for v in rb]
    fq = lambda q: 2.0 / my * sum(rb[j] * math.cos(math.pi * q * (j + 0.5) / my) for j in range(my))
    f1 = fq(1)
    qs = range(max(4, my // 2), my)
    harm = math.sqrt(2 / math.pi) * math.sqrt(sum(fq(q) ** 2 for q in qs) / len(qs))
    b = list(csv.DictReader(open(os.path.join(d, 'blocks.csv'))))
    post = [float(r['f1']) for r in b if r['transient'] == '0']
    nb = len(post); nbat = min(nb, 10)
    bm = [sum(post[k * nb // nbat:(k + 1) * nb // nbat]) / ((k + 1) * nb // nbat - k * nb // nbat) for k in range(nbat)]
    mu = sum(bm) / nbat
    err = math.sqrt(sum((x - mu) ** 2 for x in bm) / (nbat - 1) / nbat) if nbat > 1 else float('nan')
    tend = float(b[-1]['t'])
    ts = [float(r['t']) for r in b if r['transient'] == '1']
    return f1, err, max(harm, math.sqrt(2 / math.pi) * err), harm, (ts[-1] if ts else 0.0), tend, nb
top = sys.argv[1]; mx = int(sys.argv[2]) if len(sys.argv) > 2 else 20
print('delta,seed,f1,f1_err,noise_floor,noise_harm,steady_time,t_end,post_blocks')
for d in sorted(glob.glob(os.path.join(top, 'cases', 'd*'))):
    if not os.path.exists(os.path.join(d, 'blocks.csv')):
        continue
    base = os.path.basename(d)
    delta = float(base[1:].split('_s')[0]); seed = base.split('_s')[1]
    r = case(d, mx)
    print('%g,%s,%.6g,%.6g,%.6g,%.6g,%g,%g,%d' % ((delta, seed) + r))
