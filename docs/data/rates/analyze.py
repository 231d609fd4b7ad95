#!/usr/bin/env python3
"""Rates of the q = 1 mode measured by `vibrogas sweep --rates` (docs/stability.md 8).

  analyze.py refit SERIES.csv [F_HI ...]   growth rates refitted from a series.csv with other
                                           upper ends of the fit window (same rule as
                                           src/sweep/sweep.c and vg_order_growth_rate)
  analyze.py damp DIR [C_MIN ...]           damping rates refitted from DIR/series.csv (blocks
                                           after each case's steady_time in DIR/cases.csv)
                                           with other lower ends C_MIN of the autocorrelation
                                           window (rule of vg_order_damping_rate)
  analyze.py zero [LO:HI] RATES.csv ...     seed-averaged rates of several sweeps merged (and
                                           restricted to LO <= Delta <= HI), and the zero
                                           crossing by the rule of vg_sweep_dc_rate_zero
                                           (weighted quadratic, root inside the data)
  analyze.py gap ALPHA THEORY.csv RATES.csv  rows alpha-tagged: delta,alpha,s - s_NS,err,s_NS
  analyze.py shift THEORY.csv RATES.csv ... the shift d (and scale a) with which the linearized
                                           NS rate fits the measured ones, s = a s_NS(Delta + d)
                                           (THEORY.csv: vibrogas spectrum output, rank 1, q 1);
                                           the measured threshold is then Delta_NS - d
Pure Python (no numpy)."""
import csv
import gzip
import math
import os
import sys
from collections import defaultdict


def opentext(path):
    """A CSV file, or its .gz when only that exists."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        path += ".gz"
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)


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


def summarize(v):
    """Seed average of (rate, err, ...) tuples as src/sweep/plan.c: mean, and the larger of the
    scatter / sqrt(n) and the combined errors of the cases (NaN ones left out of the latter)."""
    n = len(v)
    m = sum(x[0] for x in v) / n
    sd = math.sqrt(sum((x[0] - m) ** 2 for x in v) / (n - 1)) if n > 1 else float("nan")
    own = math.sqrt(sum(x[1] ** 2 for x in v)) / n
    if n == 1:
        return n, m, own, sd
    return n, m, max(sd / math.sqrt(n), own) if math.isfinite(own) else sd / math.sqrt(n), sd


def refit(path, fhis):
    cases = defaultdict(lambda: ([], [], []))
    with opentext(path) as fp:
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
            n, m, err, sd = summarize(v)
            print(f"{d},{fh},{n},{m:.6g},{err:.3g},{sd:.3g}")


def acf_fit(x, dt, c_min):
    n = len(x)
    m = sum(x) / n
    c0 = sum((v - m) ** 2 for v in x)
    tk, lc = [], []
    for k in range(1, n // 4 + 1):
        c = sum((x[i] - m) * (x[i + k] - m) for i in range(n - k)) / c0
        if not c >= c_min:
            break
        tk.append(k * dt)
        lc.append(math.log(c))
    if len(tk) < 3:
        return None
    mt, ml = sum(tk) / len(tk), sum(lc) / len(lc)
    return sum((a - mt) * (b - ml) for a, b in zip(tk, lc)) / sum((a - mt) ** 2 for a in tk), len(tk)


def damping(x, dt, c_min):
    if len(x) < 40:
        return None
    r = acf_fit(x, dt, c_min)
    if not r:
        return None
    nq = len(x) // 4
    q = [acf_fit(x[k * nq:(k + 1) * nq], dt, c_min) for k in range(4)]
    err = float("nan")
    if all(q):
        mq = sum(v[0] for v in q) / 4
        err = math.sqrt(sum((v[0] - mq) ** 2 for v in q) / 3 / 4)
    return r[0], err, r[1]


def damp(d, cmins):
    steady = {}
    with open(d + "/cases.csv") as fp:
        for r in csv.DictReader(fp):
            steady[(float(r["delta"]), r["seed"])] = float(r["steady_time"])
    ser = defaultdict(lambda: ([], []))
    with opentext(d + "/series.csv") as fp:
        for r in csv.DictReader(fp):
            k = (float(r["delta"]), r["seed"])
            ser[k][0].append(float(r["t"]))
            ser[k][1].append(float(r["f1"]))
    print("delta,c_min,n,rate,rate_err,sd,lags")
    for dl in sorted({k[0] for k in ser}):
        for cm in cmins:
            v = []
            for k, (t, f) in ser.items():
                if k[0] != dl:
                    continue
                x = [fv for tv, fv in zip(t, f) if tv > steady[k]]
                dt = t[1] - t[0]
                r = damping(x, dt, cm)
                if r:
                    v.append(r)
            if not v:
                print(f"{dl},{cm},0,,,,")
                continue
            n, m, err, sd = summarize(v)
            print(f"{dl},{cm},{n},{m:.6g},{err:.3g},{sd:.3g},{sum(x[2] for x in v) / n:.1f}")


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


def load(paths, lo=-math.inf, hi=math.inf):
    pts = []
    for p in paths:
        with open(p) as fp:
            for r in csv.DictReader(fp):
                if r["rate"] in ("nan", "") or r["rate_err"] in ("nan", "") or not float(r["rate_err"]) > 0:
                    continue
                d = float(r["delta"])
                if lo <= d <= hi:
                    pts.append((d, float(r["rate"]), float(r["rate_err"]), int(r["n_rate"])))
    pts.sort()
    return pts


def shift(theory, paths):
    th = []
    with open(theory) as fp:
        for r in csv.DictReader(fp):
            if r["rank"] == "1" and r["q"] == "1" and r["kind"] == "mode":
                th.append((float(r["delta"]), float(r["re_s"])))
    th.sort()

    def s_ns(d):
        if d < th[0][0] or d > th[-1][0]:
            return None
        for (d0, s0), (d1, s1) in zip(th, th[1:]):
            if d0 <= d <= d1:
                return s0 + (s1 - s0) * (d - d0) / (d1 - d0)
        return None

    pts = load(paths)
    best = None
    for i in range(-1500, 1501):
        dd = i * 0.001
        v = [(s_ns(d + dd), s, e) for d, s, e, _ in pts]
        if any(x[0] is None for x in v):
            continue
        # scale a by weighted least squares, and the scale-free fit (a = 1)
        sw = sum(t * s / e ** 2 for t, s, e in v)
        tt = sum(t * t / e ** 2 for t, s, e in v)
        a = sw / tt
        c2a = sum(((s - a * t) / e) ** 2 for t, s, e in v)
        c21 = sum(((s - t) / e) ** 2 for t, s, e in v)
        for key, c2, aa in (("scaled", c2a, a), ("shift", c21, 1.0)):
            if best is None:
                best = {}
            if key not in best or c2 < best[key][0]:
                best[key] = (c2, dd, aa)
    # zero of the NS curve
    z = next(d0 - s0 * (d1 - d0) / (s1 - s0) for (d0, s0), (d1, s1) in zip(th, th[1:]) if s0 < 0 <= s1)
    res = {}
    for key in ("shift", "scaled"):
        c2, dd, aa = best[key]
        # 1-sigma interval: chi2 <= min + 1 (profile over the scale)
        ok = []
        for i in range(-1500, 1501):
            d2 = i * 0.001
            v = [(s_ns(d + d2), s, e) for d, s, e, _ in pts]
            if any(x[0] is None for x in v):
                continue
            if key == "scaled":
                a2 = sum(t * s / e ** 2 for t, s, e in v) / sum(t * t / e ** 2 for t, s, e in v)
            else:
                a2 = 1.0
            if sum(((s - a2 * t) / e) ** 2 for t, s, e in v) <= c2 + 1.0:
                ok.append(d2)
        dof = len(pts) - (2 if key == "scaled" else 1)
        print(f"{key}: d = {dd:.3f} [{min(ok):.3f}, {max(ok):.3f}], a = {aa:.3f}, chi2/dof = "
              f"{c2 / dof:.2f} ({len(pts)} points); NS zero {z:.4f} -> measured {z - dd:.3f} "
              f"+ {dd - min(ok):.3f} - {max(ok) - dd:.3f}")
        res[key] = (z - dd, dd - min(ok), max(ok) - dd, aa, c2 / dof, z)
    return res


def theory(path):
    th = []
    with open(path) as fp:
        for r in csv.DictReader(fp):
            if r["rank"] == "1" and r["q"] == "1" and r["kind"] == "mode":
                th.append((float(r["delta"]), float(r["re_s"])))
    th.sort()
    return th


def interp(th, d):
    for (d0, s0), (d1, s1) in zip(th, th[1:]):
        if d0 <= d <= d1:
            return s0 + (s1 - s0) * (d - d0) / (d1 - d0)
    return float("nan")


def gap(alpha, tpath, paths):
    th = theory(tpath)
    for d, s, e, _ in load(paths):
        t = interp(th, d)
        print(f"{d:.6g},{alpha},{s - t:.6g},{e:.3g},{t:.6g}")


def zero(paths, lo=-math.inf, hi=math.inf):
    pts = load(paths, lo, hi)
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
    elif len(sys.argv) >= 3 and sys.argv[1] == "damp":
        damp(sys.argv[2], [float(x) for x in sys.argv[3:]] or [0.05, 0.1, 0.15])
    elif len(sys.argv) >= 3 and sys.argv[1] == "zero":
        args = sys.argv[2:]
        lo, hi = -math.inf, math.inf
        if ":" in args[0] and not args[0].endswith(".csv"):
            lo, hi = (float(x) for x in args[0].split(":"))
            args = args[1:]
        zero(args, lo, hi)
    elif len(sys.argv) >= 5 and sys.argv[1] == "gap":
        gap(sys.argv[2], sys.argv[3], sys.argv[4:])
    elif len(sys.argv) >= 4 and sys.argv[1] == "shift":
        shift(sys.argv[2], sys.argv[3:])
    else:
        print(__doc__)
        sys.exit(2)
