#!/usr/bin/env python3
"""Summary of the bifurcation runs of run.sh: one row per (wall, xi*, grid).

c2 = 1/slope: Delta - Delta_b = c2 |f1|^2 near the branch point (c2 < 0: subcritical).
delta_100: Delta of the first nonuniform state with max n/n_bar >= 100 (the approach to
the corner collapse of the dilute hydrostatics)."""
import csv, json, os, subprocess, sys

root = sys.argv[1]
w = csv.writer(sys.stdout, lineterminator="\n")
w.writerow(["wall", "xi_star", "grid", "delta_exact", "delta_branch", "bifurcation", "c2",
            "delta_fold", "f1_fold", "nmax_fold", "delta_100", "f1_100", "stop"])
rows = []
for d in sorted(os.listdir(root)):
    p = os.path.join(root, d, "run.json")
    if not os.path.isfile(p):
        continue
    j = json.load(open(p))
    par, res = j["parameters"], j["results"]
    wall, xi = par["wall"], par["xi_x"]
    grid = f'{par["grid_x"]}x{par["grid_y"]}'
    ex = subprocess.run(["build/vibrogas", "marginal", "--method", "exact", "--wall", wall,
                         "--xi", str(xi)], capture_output=True, text=True).stdout
    dex = float(ex.splitlines()[1].split(",")[3])
    fold_n, d100, f100 = "", "", ""
    with open(os.path.join(root, d, "bifurcation.csv")) as f:
        for r in csv.DictReader(f):
            if r["branch"] != "1":
                continue
            if r["kind"] == "fold" and fold_n == "":
                fold_n = r["max_n_over_nbar"]
            if r["kind"] == "state" and d100 == "" and float(r["max_n_over_nbar"]) >= 100:
                d100, f100 = r["delta"], r["f1"]
    s = res.get("f1_squared_slope")
    c2 = f"{1.0 / s:.6g}" if s else ""
    rows.append([wall, xi, grid, f"{dex:.8g}", f'{res["delta_branch"]:.8g}',
                 res.get("bifurcation", ""), c2,
                 "" if res["delta_fold"] is None else f'{res["delta_fold"]:.7g}',
                 "" if res["f1_fold"] is None else f'{res["f1_fold"]:.4g}', fold_n, d100, f100,
                 res["stop"]])
rows.sort(key=lambda r: (r[0], float(r[1]), r[2]))
for r in rows:
    w.writerow(r)
