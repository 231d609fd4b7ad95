#!/usr/bin/env python3
"""Hysteresis table: |f1| of the downward chains (run.sh) beside the upward series from a
uniform gas at the same Delta (seed-averaged sweeps of docs/data/conv090 and conv05).
Usage (from the repository root): python3 docs/data/hysteresis/summary.py > docs/data/hysteresis/summary.csv"""
import csv, glob, json, os, re

root = "docs/data/hysteresis"
up_files = {"a090": "docs/data/conv090/base_sweep.csv", "a095": "docs/data/conv05/base_sweep.csv"}
up = {}
for ch, f in up_files.items():
    for r in csv.DictReader(open(f)):
        up[(ch, round(float(r["delta"]), 6))] = (float(r["f1"]), float(r["f1_err"]))
w = csv.writer(__import__("sys").stdout, lineterminator="\n")
# the same protocol from a uniform gas (run.sh up): per (chain, delta), the mean over seeds
same = {}
for d in glob.glob(os.path.join(root, "a0*_up_s*", "d*", "run.json")):
    m = re.search(r"(a0\d+)_up_s(\d+)/d([0-9.]+)/run.json", d)
    same.setdefault((m.group(1), float(m.group(3))), []).append(json.load(open(d))["results"]["f1"])
w.writerow(["chain", "seed", "t_run", "delta", "f1_down", "max_n_over_nbar_down", "f1_up",
            "f1_up_err", "f1_up_same_protocol", "n_up_same"])
rows = []
for d in glob.glob(os.path.join(root, "a0*_s*", "d*", "run.json")):
    if "_up_" in d:
        continue
    m = re.search(r"(a0\d+)_s(\d+)(_T(\d+))?/d([0-9.]+)/run.json", d)
    ch, seed, delta = m.group(1), int(m.group(2)), float(m.group(5))
    t_run = int(m.group(4)) if m.group(4) else 2000
    res = json.load(open(d))["results"]
    u = up.get((ch, round(delta, 6)), (float("nan"), float("nan")))
    rows.append([ch, seed, t_run, delta, f'{res.get("f1", float("nan")):.4f}',
                 f'{res.get("max_n_over_nbar", float("nan")):.4g}', f"{u[0]:.4f}", f"{u[1]:.4f}",
                 "" if (ch, delta) not in same else f"{sum(same[(ch, delta)]) / len(same[(ch, delta)]):.4f}",
                 len(same.get((ch, delta), []))])
for r in sorted(rows, key=lambda r: (r[0], r[1], r[2], -r[3])):
    w.writerow(r)
# long runs (long.sh): 6000 lambda_bar/v_b, the last 1000 averaged
for d in sorted(glob.glob(os.path.join(root, "long", "*", "run.json"))):
    m = re.search(r"long/(a0\d+)_(down|up)_d([0-9.]+)(_s(\d+))?/run.json", d)
    res = json.load(open(d))["results"]
    seed = m.group(5) or "11"
    w.writerow([m.group(1), seed + "-" + m.group(2), 6000, float(m.group(3)),
                f'{res.get("f1", float("nan")):.4f}', f'{res.get("max_n_over_nbar", float("nan")):.4g}',
                "", "", "", ""])
