#!/usr/bin/env bash
# Excluded volume at the paper's MD conditions (alpha = 0.925, nu = 0.01, L_x = 100 sigma =
# 3.6013 lambda_bar, xi* = 0.4568; docs/dsmc.md "Excluded volume"):
#   profiles  1D (Delta = 2) profiles of Enskog and Boltzmann DSMC, next to md_nu0.01 of
#             docs/data/knudsen (NAME/fields.csv.gz, run.json)
#   sweeps    the onset in Delta with Enskog and with Boltzmann DSMC, as the MD series of
#             docs/reproduction.md (MD: 6.0 +- 0.25), case directories (--resume continues)
#   md7       MD at Delta = 7 on the same bins (the cluster)
#   hydro     Navier-Stokes states of the dilute and the Enskog gas next to these (seconds)
#   ns1d      the 1D state at alpha = 0.99, nu = 0.1, L_x = 64 sigma: MD, Enskog, Boltzmann DSMC
#   (and dense1d, dense75, dense65, curve: see below)
#   bash docs/data/enskog/run.sh BUILD OUTDIR [profiles|sweeps|md7|hydro|ns1d|...|all]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/enskog}
V="$BUILD/vibrogas"
what=${3:-all}
mkdir -p "$OUT"
if [[ $what == all || $what == profiles ]]; then
  for e in enskog boltz; do
    [[ -f $OUT/${e}_nu0.01/run.json ]] && continue
    opt=(); [[ $e == enskog ]] && opt=(--enskog 0.01)
    "$V" dsmc --alpha 0.925 --lx 3.6013 --ly 7.2026 "${opt[@]}" --ppc 40 --time 6000 \
      --transient 500 --grid 40:4 --seed 11 -q -o "$OUT/${e}_nu0.01"
  done
fi
if [[ $what == all || $what == sweeps ]]; then
  for e in boltz enskog; do
    d="$OUT/sweep_$e"
    opt=(); [[ $e == enskog ]] && opt=(--enskog 0.01)
    res=(); [[ -f $d/run.json && ! -f $d/delta_c.json ]] && res=(--resume)
    [[ -f $d/delta_c.json ]] && continue
    "$V" sweep --engine dsmc --alpha 0.925 --xi 0.4568 "${opt[@]}" --delta 5:7:0.5 --seeds 2 \
      --seed 31 --ppc 10 --t-max 4000 --t-block 20 --until-steady --min-blocks 40 \
      --target-err 3e-3 --case-dirs "${res[@]}" -o "$d"
  done
fi
# MD at Delta = 7 with the sweeps' bins, for the cluster comparison (sweep_md_d7).
if [[ $what == all || $what == md7 ]]; then
  [[ -f $OUT/sweep_md_d7/delta_c.json ]] ||
    "$V" sweep --engine md --alpha 0.925 --lx 100 --nu 0.01 --deltas 7 --seeds 2 --seed 31 \
      --t-max 1200 --t-block 20 --case-dirs -q -o "$OUT/sweep_md_d7"
fi
# |f1| at Delta = 6.5, four seeds each (seed 51): Boltzmann DSMC, Enskog DSMC at nu = 0.01, the
# Enskog nu scan (1e-4, 0.003: does Enskog DSMC go over to Boltzmann DSMC continuously?) and
# Enskog at nu = 0.01 with cells three times finer at the same particle number per area (the
# resolution test of docs/reproduction.md, dense clusters, question 2).
if [[ $what == all || $what == d65 ]]; then
  c=(--engine dsmc --alpha 0.925 --xi 0.4568 --deltas 6.5 --seeds 4 --seed 51 --t-max 4000
    --t-block 20 --until-steady --min-blocks 40 --target-err 3e-3 -q)
  one() { # name, options
    local name=$1
    shift
    [[ -f $OUT/$name/delta_c.json ]] || "$V" sweep "${c[@]}" "$@" --force -o "$OUT/$name"
  }
  one sweep_boltz_d6.5_4s --ppc 10
  one sweep_enskog_d6.5_4s --ppc 10 --enskog 0.01
  one sweep_enskog_nu1e-4_d6.5_4s --ppc 10 --enskog 1e-4
  one sweep_enskog_nu0.003_d6.5_4s --ppc 10 --enskog 0.003
  one sweep_enskog_fine_d6.5_4s --ppc 3.3333333 --cell-frac 0.1111111 --enskog 0.01
  one sweep_boltz_fine_d6.5_4s --ppc 3.3333333 --cell-frac 0.1111111
  # the particle number of the MD box (830 disks at nu = 0.01, Delta = 6.5), so that the
  # fluctuations that drive the system are those of MD
  one sweep_boltz_n830_d6.5_16s --particles 830 --seeds 16 --seed 61
  one sweep_enskog_n830_d6.5_8s --particles 830 --seeds 8 --seed 61 --enskog 0.01
  # the same with cells of lambda_min (8 per cell): both sets are outside DSMC's accurate range
  one sweep_boltz_n830_cell1_d6.5_16s --particles 830 --cell-frac 1 --seeds 16 --seed 61
  one sweep_enskog_n830_cell1_d6.5_8s --particles 830 --cell-frac 1 --seeds 8 --seed 61 --enskog 0.01
fi
# The driven 1D state at nu = 0.053 (below the threshold, Delta = 4): MD with 102 disks in
# 20 x 80 sigma, and DSMC in the box of the disk centres (19 x 79 sigma = 3.652 x 15.184
# lambda_bar of the centres' density, whose area fraction is 0.05337); gzip the three fields.csv
# for compare.py.
if [[ $what == all || $what == dense1d ]]; then
  d=$OUT/dense1d
  mkdir -p "$d"
  [[ -f $d/md/run.json ]] || "$V" md --alpha 0.925 --nu 0.05 --lx 20 --delta 4 --time 3e6 \
    --transient 3e5 --grid 40:4 --seed 3 -q -o "$d/md"
  for e in ens boltz; do
    opt=(); [[ $e == ens ]] && opt=(--enskog 0.0533715)
    [[ -f $d/$e/run.json ]] || "$V" dsmc --alpha 0.925 --lx 3.6518932 --ly 15.1841877 "${opt[@]}" \
      --ppc 20 --time 4000 --transient 500 --grid 40:4 --seed 11 -q -o "$d/$e"
  done
fi
# The cluster at nu = 0.05 well above the onset (Delta = 7.5, 191 disks in 20 x 150 sigma): MD
# (8 seeds) against Boltzmann and Enskog DSMC at ppc 10 in the box of the disk centres (19 x 149
# sigma = 3.6257 lambda_bar x Delta 7.842, area fraction 0.05299), 4 seeds each.
if [[ $what == all || $what == dense75 ]]; then
  d=$OUT/dense1d
  mkdir -p "$d"
  c=(--alpha 0.925 --t-max 4000 --t-block 20 --until-steady --min-blocks 40 --target-err 3e-3 -q)
  [[ -f $d/sweep_md_nu0.05_d7.5_8s/delta_c.json ]] || "$V" sweep --engine md --lx 20 --nu 0.05 \
    --deltas 7.5 --seeds 8 --seed 81 "${c[@]}" -o "$d/sweep_md_nu0.05_d7.5_8s"
  for e in boltz enskog; do
    opt=(); [[ $e == enskog ]] && opt=(--enskog 0.0529887)
    [[ -f $d/sweep_${e}_nu0.05_d7.5_4s/delta_c.json ]] || "$V" sweep --engine dsmc \
      --lx 3.6257019 --deltas 7.8421053 --ppc 10 --seeds 4 --seed 81 "${opt[@]}" "${c[@]}" \
      -o "$d/sweep_${e}_nu0.05_d7.5_4s"
  done
fi
# The same at Delta = 6.5 (166 disks in 20 x 130 sigma; DSMC box 3.6397 lambda_bar x Delta
# 6.789, area fraction 0.05319), seed 91.
if [[ $what == all || $what == dense65 ]]; then
  d=$OUT/dense1d
  mkdir -p "$d"
  c=(--alpha 0.925 --seed 91 --t-max 4000 --t-block 20 --until-steady --min-blocks 40
    --target-err 3e-3 -q)
  [[ -f $d/sweep_md_nu0.05_d6.5_8s/delta_c.json ]] || "$V" sweep --engine md --lx 20 --nu 0.05 \
    --deltas 6.5 --seeds 8 "${c[@]}" -o "$d/sweep_md_nu0.05_d6.5_8s"
  for e in boltz enskog; do
    opt=(); [[ $e == enskog ]] && opt=(--enskog 0.053193)
    [[ -f $d/sweep_${e}_nu0.05_d6.5_4s/delta_c.json ]] || "$V" sweep --engine dsmc \
      --lx 3.6396814 --deltas 6.7894737 --ppc 10 --seeds 4 "${opt[@]}" "${c[@]}" \
      -o "$d/sweep_${e}_nu0.05_d6.5_4s"
  done
fi
# The amplitude just above the onset at nu = 0.01: MD at Delta = 6.5, 6.75, 7.0 (8 seeds), Enskog
# and Boltzmann DSMC at 6.75 and 7.0 (4 seeds, ppc 10), seed 101.
if [[ $what == all || $what == curve ]]; then
  c=(--alpha 0.925 --seed 101 --t-max 4000 --t-block 20 --until-steady --min-blocks 40
    --target-err 3e-3 -q)
  [[ -f $OUT/sweep_md_curve_8s/delta_c.json ]] || "$V" sweep --engine md --lx 100 --nu 0.01 \
    --deltas 6.5,6.75,7.0 --seeds 8 "${c[@]}" -o "$OUT/sweep_md_curve_8s"
  for e in boltz enskog; do
    opt=(); [[ $e == enskog ]] && opt=(--enskog 0.01)
    [[ -f $OUT/sweep_${e}_curve_4s/delta_c.json ]] || "$V" sweep --engine dsmc --xi 0.4568 \
      --ppc 10 --deltas 6.75,7.0 --seeds 4 "${opt[@]}" "${c[@]}" -o "$OUT/sweep_${e}_curve_4s"
  done
fi
# The Enskog gas's Navier-Stokes states next to the particle runs (docs/hydro.md 7): the
# bifurcation diagram of the dilute and of the Enskog gas in the box of the dense75/dense65 runs
# (nu = 0.053) and at the paper's MD conditions (nu = 0.01, xi* = 0.4568); the 1D states of
# the ns1d runs below and of dense1d (refstate --enskog).
if [[ $what == all || $what == hydro ]]; then
  d=$OUT/hydro
  mkdir -p "$d"
  c=(--alpha 0.925 --delta 1:10 --grid 48:64 --states 7.8421053 -q --force)
  "$V" bifurcation --lx 3.6257019 "${c[@]}" -o "$d/bif_nu0.053_dilute"
  "$V" bifurcation --lx 3.6257019 --enskog 0.0529887 "${c[@]}" -o "$d/bif_nu0.053_enskog"
  "$V" bifurcation --xi 0.4568 "${c[@]}" -o "$d/bif_nu0.01_dilute"
  "$V" bifurcation --xi 0.4568 --enskog 0.01 "${c[@]}" -o "$d/bif_nu0.01_enskog"
  # the Enskog NS state with the |f1| of the Enskog DSMC cluster at 7.842 (0.73): shape.py
  "$V" hydro --alpha 0.925 --lx 3.6257019 --enskog 0.0529887 --delta 8.3952 --grid 48:64 -q \
    --force -o "$d/state_nu0.053_d8.3952"
  for nu in 0 0.0533715; do
    "$V" refstate --alpha 0.925 --lx-over-lambda 3.6518932 --enskog $nu --points 181 \
      -o "$d/ns1d_dense1d_nu$nu.csv"
  done
  for nu in 0 0.104961044878; do
    "$V" refstate --alpha 0.99 --lx-over-lambda 23.813531598669538 --enskog $nu --points 241 \
      -o "$d/ns1d_a0.99_nu$nu.csv"
  done
fi
# The 1D driven state where Navier-Stokes should hold (alpha = 0.99, L_x = 64 sigma = 23.8
# lambda_bar of the centres, Delta = 0.5, nu = 0.1, 261 disks): MD against Enskog and Boltzmann
# DSMC in the box of the disk centres (63 x 31 sigma, area fraction 0.10496).
if [[ $what == all || $what == ns1d ]]; then
  d=$OUT/ns1d
  mkdir -p "$d"
  [[ -f $d/md/run.json ]] || "$V" md --alpha 0.99 --nu 0.1 --lx 64 --delta 0.5 --time 4e5 \
    --transient 4e4 --grid 64:1 --seed 3 -q -o "$d/md"
  for e in ens boltz; do
    opt=(); [[ $e == ens ]] && opt=(--enskog 0.104961044878)
    [[ -f $d/$e/run.json ]] || "$V" dsmc --alpha 0.99 --lx 23.813531598669538 \
      --ly 11.717769516805646 "${opt[@]}" --ppc 20 --time 3500 --transient 500 --grid 64:1 \
      --seed 11 -q -o "$d/$e"
  done
fi
# The Enskog DSMC cluster of dense75 converged in the cell size: one seed at the default cells
# (1/3 of the smallest expected Enskog mean free path, ppc 10) and at 1/6 and 1/8 of it (ppc 5),
# Delta = 7.842 (docs/dsmc.md "Excluded volume").
if [[ $what == all || $what == cluster_cells ]]; then
  d=$OUT/dense1d
  mkdir -p "$d"
  c=(--alpha 0.925 --lx 3.6257019 --ly 28.433 --enskog 0.0529887 --time 1600 --transient 800
    --seed 5 -q)
  [[ -f $d/cluster_d7.84_cell3/run.json ]] || "$V" dsmc "${c[@]}" --ppc 10 -o "$d/cluster_d7.84_cell3"
  [[ -f $d/cluster_d7.84_cell6/run.json ]] || "$V" dsmc "${c[@]}" --ppc 5 --cell 0.1666667 \
    -o "$d/cluster_d7.84_cell6"
  [[ -f $d/cluster_d7.84_cell8/run.json ]] || "$V" dsmc "${c[@]}" --ppc 5 --cell 0.125 \
    -o "$d/cluster_d7.84_cell8"
fi
