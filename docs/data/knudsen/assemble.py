#!/usr/bin/env python3
"""The Knudsen series of docs/stability.md 9: per box the kinetic linear threshold (NS rate
curve shifted and scaled to the measured q = 1 rates, ../rates/analyze.py shift), the onset
of the --full sweeps (10x floor, ../full), and the effective-box prediction (effective.csv,
window 0.4:1, with the spread over the windows 0.3 and 0.6 as its systematic error); then
weighted straight lines ratio = c0 + c1 lambda_bar/L_x per xi*.

    python3 docs/data/knudsen/assemble.py        # writes knudsen.csv, prints the fits
"""
import csv
import io
import json
import math
import os
import sys
import tempfile
from contextlib import redirect_stdout

HERE = os.path.dirname(os.path.abspath(__file__))
RATES = os.path.join(HERE, "..", "rates")
FULL = os.path.join(HERE, "..", "full")
TMP = tempfile.mkdtemp()
sys.path.insert(0, RATES)
import analyze  # noqa: E402

# xi*, alpha, effective.csv name, rate files (in ../rates), --full delta_c.json (or None)
SERIES = [
    (1.0221, 0.90, "dsmc_a0.90_xi1.022", ["growth_a0.90", "damp_a0.90_d2.0"],
     "dsmc_a0.90_xi1.022"),
    # alpha = 0.95: damping 1.6-2.4 and growth 3.0-5.0; the Delta = 2.6 excursions (neither growth
    # nor damping, docs/stability.md 8.2) are left out
    (1.0221, 0.95, "dsmc_a0.95_xi1.022", ["damp_d1.6", "damp_d2.0", "damp_d2.4", "growth!2.6"],
     "dsmc_a0.95_lx10"),
    (1.0221, 0.97, "dsmc_a0.97_xi1.022", ["growth_a0.97", "damp_a0.97_d2.4", "damp_a0.97_d2.6"],
     "dsmc_a0.97_xi1.022"),
    (1.0221, 0.98, "dsmc_a0.98_xi1.022", ["growth_a0.98", "low_a0.98"], "dsmc_a0.98_xi1.022"),
    (1.0221, 0.99, "dsmc_a0.99_xi1.022", ["growth_a0.99", "low_a0.99"], "dsmc_a0.99_xi1.022"),
    (0.5, 0.95, "dsmc_a0.95_xi0.50", ["xi05_a0.95", "xi05_low_a0.95"], "dsmc_a0.95_xi0.5"),
    (0.5, 0.97, "dsmc_a0.97_xi0.50", ["xi05_a0.97", "xi05_low_a0.97"], None),
    (0.5, 0.99, "dsmc_a0.99_xi0.50", ["xi05_a0.99", "xi05_low_a0.99"], None),
]
THEORY = {(1.0221, a): f"theory_a{a:.2f}.csv" for a in (0.90, 0.95, 0.97, 0.98, 0.99)}
THEORY.update({(0.5, a): f"theory_xi05_a{a:.2f}.csv" for a in (0.95, 0.97, 0.99)})


def effective():
    rows = {}
    path = os.path.join(HERE, "effective.csv")
    if not os.path.exists(path):
        return rows
    with open(path) as fp:
        for r in csv.DictReader(fp):
            rows.setdefault(r["name"], {})[r["window_lo"]] = r
    return rows


def line(pts):
    """Weighted LSQ y = c0 + c1 x; errors scaled by sqrt(chi2/dof) when > 1."""
    sw = sx = sy = sxx = sxy = 0.0
    for x, y, e in pts:
        w = 1.0 / (e * e)
        sw += w
        sx += w * x
        sy += w * y
        sxx += w * x * x
        sxy += w * x * y
    det = sw * sxx - sx * sx
    c1 = (sw * sxy - sx * sy) / det
    c0 = (sy - c1 * sx) / sw
    chi2 = sum(((y - c0 - c1 * x) / e) ** 2 for x, y, e in pts)
    dof = len(pts) - 2
    scale = max(1.0, chi2 / dof) if dof > 0 else 1.0
    return c0, math.sqrt(sxx / det * scale), c1, math.sqrt(sw / det * scale), (
        chi2 / dof if dof > 0 else float("nan"))


def main():
    eff = effective()
    out = []
    for xi, alpha, ename, rates, full in SERIES:
        files = []
        for r in rates:
            name, _, skip = r.partition("!")  # NAME!D: leave out the rate at Delta = D
            f = os.path.join(RATES, name, "rates.csv")
            if not os.path.exists(f):
                continue
            if skip:
                with open(f) as fp:
                    rows = [row for row in csv.DictReader(fp)
                            if abs(float(row["delta"]) - float(skip)) > 1e-9]
                f = os.path.join(TMP, name + ".csv")
                with open(f, "w", newline="") as fp:
                    w = csv.DictWriter(fp, fieldnames=list(rows[0].keys()))
                    w.writeheader()
                    w.writerows(rows)
            files.append(f)
        lin = (float("nan"),) * 3
        dex = float("nan")
        if files:
            with redirect_stdout(io.StringIO()):
                res = analyze.shift(os.path.join(RATES, THEORY[(xi, alpha)]), files)
            z, up, dn, _, _, dex = res["scaled"]
            lin = (z, dn, up)
        onset = (float("nan"), float("nan"))
        if full:
            d = json.load(open(os.path.join(FULL, full + "_delta_c.json")))
            t = next(t for t in d["threshold"] if t["factor"] == 10)
            onset = (t["delta_c"], t["err"])
        pred = (float("nan"),) * 3
        lx = float("nan")
        if ename in eff and "0.4" in eff[ename]:
            r = eff[ename]["0.4"]
            lx = float(r["lx"])
            dex = float(r["delta_exact"])
            ws = [float(eff[ename][w]["delta_pred"]) for w in eff[ename]]
            pred = (float(r["delta_pred"]), float(r["delta_pred_err"]),
                    0.5 * (max(ws) - min(ws)))
        out.append(dict(xi_star=xi, alpha=alpha, lx=lx, kn=1.0 / lx if math.isfinite(lx) else float("nan"), delta_exact=dex,
                        delta_lin=lin[0], lin_err_lo=lin[1], lin_err_hi=lin[2],
                        delta_onset=onset[0], onset_err=onset[1], delta_pred=pred[0],
                        pred_err=pred[1], pred_sys=pred[2], rate_files=" ".join(rates)))
    keys = list(out[0].keys())
    with open(os.path.join(HERE, "knudsen.csv"), "w", newline="") as fp:
        w = csv.writer(fp)
        w.writerow(keys)
        for r in out:
            w.writerow([f"{r[k]:.6g}" if isinstance(r[k], float) else r[k] for k in keys])
    fits = []  # gnuplot variables for figures/knudsen.gp: <kind>_<k>_c0, _c1, _e0 (NaN: no fit)
    for k, xi in enumerate((1.0221, 0.5), start=1):
        rows = [r for r in out if r["xi_star"] == xi]
        print(f"xi* = {xi}: exact NS Delta_c = {rows[0]['delta_exact']:.4f}")
        for name, key, err in (("linear (rates)", "delta_lin", None),
                               ("onset (10x)", "delta_onset", "onset_err"),
                               ("effective box", "delta_pred", "pred_err")):
            pts = []
            for r in rows:
                v = r[key]
                if not (math.isfinite(v) and math.isfinite(r["kn"])):
                    continue
                if err is None:
                    e = 0.5 * (r["lin_err_lo"] + r["lin_err_hi"])
                elif key == "delta_onset":
                    e = math.hypot(r[err], 0.07)  # the scatter between independent series
                else:
                    e = math.hypot(r[err], r["pred_sys"])
                pts.append((r["kn"], v / r["delta_exact"], e / r["delta_exact"]))
            desc = ", ".join(f"{x:.3f}: {y:.3f} +- {e:.3f}" for x, y, e in pts)
            print(f"  {name}: {desc}")
            c0 = e0 = c1 = float("nan")
            if len(pts) >= 3:
                c0, e0, c1, e1, q = line(pts)
                print(f"    ratio = {c0:.3f} +- {e0:.3f} {c1:+.2f} +- {e1:.2f} Kn "
                      f"(chi2/dof {q:.2f}); at Kn = 0.1: {c0 + 0.1 * c1:.3f}")
            elif len(pts) == 2:
                print("    two points: no fit with an error")
            tag = key.split("_")[1]
            fits += [f"{tag}_{k}_c0 = {c0!r}", f"{tag}_{k}_c1 = {c1!r}", f"{tag}_{k}_e0 = {e0!r}"]
    with open(os.path.join(HERE, "knudsen_fit.gp"), "w") as fp:
        fp.write("# written by assemble.py: weighted lines ratio = c0 + c1 Kn (NaN: fewer than 3 "
                 "points)\n")
        fp.write("\n".join(fits).replace("nan", "NaN") + "\n")


if __name__ == "__main__":
    try:
        main()
    finally:
        import shutil
        shutil.rmtree(TMP, ignore_errors=True)
