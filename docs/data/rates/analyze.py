#!/usr/bin/env python3
"""Rates of the q = 1 mode measured by `vibrogas sweep --rates` (docs/stability.md 8).

  analyze.py refit SERIES.csv [F_HI ...]   growth rates refitted from a series.csv with other
                                           upper ends of the fit window (same rule as
                                           src/sweep/sweep.c and vg_order_growth_rate)
  analyze.py zero RATES.csv [RATES.csv ...] seed-averaged rates of several sweeps merged, and
                                           the zero crossing by the rule of
                                           vg_sweep_dc_rate_zero (weighted quadratic, root
                                           inside the data)
Pure Python (no numpy)."""
import csv
import math
import sys
from collections import defaultdict


def growth(t, f, z, f_hi, k_noise=3.0):
    n = len(f)
    g = next((i for i in range(2, n)
              if all(abs(f[k]) >= f_hi and abs(f[k]) >= 5 * z[k] for k in range(i - 2, i + 1))), None)
    if g is None:
        return None
    end = next((i for i in range(g + 1) if abs(f[i]) >= f_hi), None)
    if not end:
        return None
    sg = 1.0 if f[end] > 0 else -1.0
    first = end
    while first > 0 and sg * f[first - 1] >= k_noise * z[first - 1] and sg * f[first - 1] > 0:
        first -= 1
    m = end - first
    if m < 4:
        return None
    x = t[first:end]
    y = [math.log(sg * v) for v in f[first:end]]
    mx, my = sum(x) / m, sum(y) / m
    sxx = sum((a - mx) ** 2 for a in x)
    s = sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx
    res = sum((b - my - s * (a - mx)) ** 2 for a, b in zip(x, y))
    return s, math.sqrt(res / (m - 2) / sxx)


def refit(path, fhis):
    cases = defaultdict(lambda: ([], [], []))
    with open(path) as fp:
        for r in csv.DictReader(fp):
            c = cases[(float(r["delta"]), r["seed"])]
            c[0].append(float(r["t"]))
            c[1].append(float(r["f1"]))
            c[2].append(float(r["noise"]))
    print("delta,f_hi,n,rate,rate_err,sd")
    for d in sorted({k[0] for k in cases}):
        for fh in fhis:
            v = [growth(*cases[k], fh) for k in cases if k[0] == d]
            v = [x for x in v if x]
            if not v:
                print(f"{d},{fh},0,,,")
                continue
            n = len(v)
            m = sum(x[0] for x in v) / n
            sd = math.sqrt(sum((x[0] - m) ** 2 for x in v) / (n - 1)) if n > 1 else float("nan")
            own = math.sqrt(sum(x[1] ** 2 for x in v)) / n
            err = max(sd / math.sqrt(n), own) if n > 1 else own
            print(f"{d},{fh},{n},{m:.6g},{err:.3g},{sd:.3g}")


def solve3(a, b):
    n = len(b)
    a = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(a[r][c]))
        a[c], a[p] = a[p], a[c]
        for r in range(n):
            if r != c:
                f = a[r][c] / a[c][c]
                for k in range(c, n + 1):
                    a[r][k] -= f * a[c][k]
    return [a[i][n] / a[i][i] for i in range(n)]


def inverse(a):
    n = len(a)
    cols = [solve3(a, [1.0 if i == j else 0.0 for i in range(n)]) for j in range(n)]
    return [[cols[j][i] for j in range(n)] for i in range(n)]


def zero(paths):
    pts = []
    for p in paths:
        with open(p) as fp:
            for r in csv.DictReader(fp):
                if r["rate"] not in ("nan", "") and r["rate_err"] not in ("nan", "") and float(r["rate_err"]) > 0:
                    pts.append((float(r["delta"]), float(r["rate"]), float(r["rate_err"]), int(r["n_rate"])))
    pts.sort()
    print("delta,rate,rate_err,n_rate")
    for p in pts:
        print(f"{p[0]:.6g},{p[1]:.6g},{p[2]:.3g},{p[3]}")
    m = len(pts)
    npar = 3 if m >= 4 else 2
    if m < 3:
        print("zero: fewer than 3 points")
        return
    ata = [[0.0] * npar for _ in range(npar)]
    atb = [0.0] * npar
    chi2 = 0.0
    for d, s, e, _ in pts:
        w = 1.0 / (e * e)
        row = [d ** j for j in range(npar)]
        for i in range(npar):
            atb[i] += w * row[i] * s
            for j in range(npar):
                ata[i][j] += w * row[i] * row[j]
    c = solve3(ata, atb)
    cov = inverse(ata)
    for d, s, e, _ in pts:
        chi2 += ((s - sum(c[j] * d ** j for j in range(npar))) / e) ** 2
    dof = m - npar
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
    a0, a1 = c[0], c[1]
    a2 = c[2] if npar == 3 else 0.0
    roots = [-a0 / a1] if a2 == 0.0 else []
    if a2 != 0.0:
        disc = a1 * a1 - 4 * a2 * a0
        if disc >= 0:
            q = -0.5 * (a1 + math.copysign(math.sqrt(disc), a1))
            roots = [q / a2, a0 / q]
    lo, hi = pts[0][0], pts[-1][0]
    for r in roots:
        sl = a1 + 2 * a2 * r
        if lo <= r <= hi and sl > 0:
            g = [1.0, r, r * r][:npar]
            v = sum(g[i] * cov[i][j] * g[j] for i in range(npar) for j in range(npar))
            print(f"zero: Delta_lin = {r:.4f} +- {math.sqrt(v * scale) / sl:.4f} "
                  f"(slope {sl:.4g}, chi2/dof {chi2 / dof if dof else float('nan'):.2f}, {m} points)")
            return
    print("zero: the fitted rate has no rising zero inside the data")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "refit":
        refit(sys.argv[2], [float(x) for x in sys.argv[3:]] or [0.05, 0.1, 0.2])
    elif len(sys.argv) >= 3 and sys.argv[1] == "zero":
        zero(sys.argv[2:])
    else:
        print(__doc__)
        sys.exit(2)
