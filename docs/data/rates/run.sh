#!/usr/bin/env bash
# DSMC growth and damping rates of the q = 1 mode at alpha = 0.95, L_x = 10 lambda_bar
# (xi* = 1.0221; exact NS threshold 2.916), docs/stability.md "Rates measured in DSMC".
# The growth series keep their case directories (a killed run continues with --resume); the
# damping series are one sweep per Delta (see below).
#   bash docs/data/rates/run.sh BUILD OUTDIR [growth|damping|...]
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/rates}
V="$BUILD/vibrogas"
mkdir -p "$OUT"
run() { # name, options...
  local name=$1
  shift
  if [[ -f "$OUT/$name/run.json" && ! -f "$OUT/$name/delta_c.json" ]]; then
    "$V" sweep "$@" --case-dirs --resume -o "$OUT/$name"
  elif [[ ! -f "$OUT/$name/delta_c.json" ]]; then
    "$V" sweep "$@" --case-dirs -o "$OUT/$name"
  fi
}
what=${3:-all}
# Damping below the NS threshold (2.916): long steady runs, autocorrelation of f1. One sweep per
# Delta and no case directories: a sweep case's checkpoint holds every block so far, which for
# 1e4 blocks of 2 lambda_bar/v_b is hundreds of MB per write; a finished Delta is kept, so a
# killed series continues at the next Delta.
plain() { # name, options...
  local name=$1
  shift
  [[ -f "$OUT/$name/delta_c.json" ]] || "$V" sweep "$@" --force -o "$OUT/$name"
}
if [[ $what == all || $what == damping ]]; then
  for d in 1.6 2.0 2.4 2.6; do
    plain "damp_d$d" --engine dsmc --alpha 0.95 --lx 10 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max 20000 --seeds 4 --seed 303 --deltas "$d"
  done
fi
# Growth above it, from the NS reference state until |f1| = 0.1 (the series in growth/).
if [[ $what == all || $what == growth ]]; then
  run growth --engine dsmc --alpha 0.95 --lx 10 --ppc 10 --rates --series --init refstate \
    --stop-f1 0.1 --t-block 2 --t-max 3000 --seeds 8 --seed 101 --delta 2.6:5.0:0.4
fi
# Convergence of the growth measurement in the particle number (ppc 5..40), with the series kept
# up to |f1| = 0.2 so that the fit window can be varied afterwards (refit.py).
if [[ $what == all || $what == conv ]]; then
  for ppc in 5 10 20 40; do
    run "conv_ppc$ppc" --engine dsmc --alpha 0.95 --lx 10 --ppc "$ppc" --rates --series \
      --init refstate --stop-f1 0.2 --t-block 2 --t-max 3000 --seeds 8 --seed 404 --deltas 3.4,4.2
  done
  # time step halved, and cells halved at the particle number of ppc 10
  run conv_dt --engine dsmc --alpha 0.95 --lx 10 --ppc 10 --dt-frac 0.1 --rates --series \
    --init refstate --stop-f1 0.2 --t-block 2 --t-max 3000 --seeds 8 --seed 404 --deltas 3.4,4.2
  run conv_cell --engine dsmc --alpha 0.95 --lx 10 --ppc 2.5 --cell-frac 0.1666666667 --rates \
    --series --init refstate --stop-f1 0.2 --t-block 2 --t-max 3000 --seeds 8 --seed 404 \
    --deltas 3.4,4.2
fi
# One MD point: alpha = 0.925, nu = 0.01, L_x = 100 sigma (xi* = 0.4568, exact NS Delta_c = 6.86,
# MD onset 6.0 +- 0.25): damping below the threshold from the default (uniform) start, whose
# transient the steady-state test removes; times in lambda_bar/v_b as for DSMC.
if [[ $what == all || $what == md ]]; then
  for d in 3.0 4.0 5.0 6.0; do
    plain "md_damp_d$d" --engine md --alpha 0.925 --lx 100 --nu 0.01 --rates --series \
      --stop-f1 0.3 --t-block 2 --t-max 20000 --seeds 4 --seed 505 --deltas "$d"
  done
fi
# MD growth above the threshold from the default start: blocks of 10 lambda_bar/v_b (the block
# noise of ~800 disks is 0.05 at 2), up to |f1| = 0.3.
if [[ $what == all || $what == mdgrowth ]]; then
  plain md_growth --engine md --alpha 0.925 --lx 100 --nu 0.01 --rates --series --stop-f1 0.3 \
    --t-block 10 --t-max 5000 --seeds 8 --seed 707 --deltas 7.0,8.0,9.0
fi
# The same growth measurement at the same xi* = 1.0221 in a smaller and a larger box
# (alpha = 0.90, L_x = 6.90; alpha = 0.97, L_x = 13.06 lambda_bar): does the gap to the
# linearized NS rates shrink as the Knudsen number lambda_bar/L_x goes down?
if [[ $what == all || $what == knudsen ]]; then
  for a in 0.90 0.97; do
    run "growth_a$a" --engine dsmc --alpha "$a" --xi 1.0221 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max 3000 --seeds 8 --seed 606 \
      --deltas 3.0,3.4,3.8,4.2
  done
fi
# The two larger boxes of the Knudsen series (docs/stability.md 8.5; 4 seeds per Delta).
if [[ $what == all || $what == knudsen2 ]]; then
  for at in 0.98:6000 0.99:10000; do
    a=${at%%:*} t=${at##*:}
    run "growth_a$a" --engine dsmc --alpha "$a" --xi 1.0221 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max "$t" --seeds 4 --seed 606 \
      --deltas 3.0,3.4,3.8,4.2
  done
fi
# The damping side at the other two box sizes (for the zero crossing at each Knudsen number).
if [[ $what == all || $what == knudsen_damp ]]; then
  for ad in 0.90:2.0 0.97:2.4 0.90:2.4 0.97:2.6; do
    a=${ad%%:*} d=${ad##*:}
    plain "damp_a${a}_d$d" --engine dsmc --alpha "$a" --xi 1.0221 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max 20000 --seeds 4 --seed 303 --deltas "$d"
  done
fi
# The low side of the zero crossing in the two larger boxes: Delta = 2.6, where the NS rate is
# negative; a case that does not reach |f1| = 0.1 by t_max gives the damping of its autocorrelation.
if [[ $what == all || $what == knudsen_low ]]; then
  for a in 0.98 0.99; do
    run "low_a$a" --engine dsmc --alpha "$a" --xi 1.0221 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max 10000 --seeds 4 --seed 808 --deltas 2.6
  done
fi
# The second xi* of the Knudsen study: xi* = 0.5 (exact NS threshold 6.265) at three alphas,
# growth from the reference state above the threshold (docs/stability.md 9).
if [[ $what == all || $what == xi05 ]]; then
  for at in 0.95:4000 0.97:4000 0.99:6000; do
    a=${at%%:*} t=${at##*:}
    run "xi05_a$a" --engine dsmc --alpha "$a" --xi 0.5 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max "$t" --seeds 4 --seed 909 \
      --deltas 6.4,7.0,7.6,8.2
  done
fi
# The damping side at xi* = 0.5: Delta = 5.6 (NS rate about -0.012 v_b/lambda_bar there, against
# the threshold 6.265), from the reference state, 4 seeds, as knudsen_low at xi* = 1.0221.
if [[ $what == all || $what == xi05_low ]]; then
  for a in 0.95 0.97 0.99; do
    run "xi05_low_a$a" --engine dsmc --alpha "$a" --xi 0.5 --ppc 10 --rates --series \
      --init refstate --stop-f1 0.1 --t-block 2 --t-max 6000 --seeds 4 --seed 1010 --deltas 5.6
  done
fi
# Convergence of the growth measurement in the largest box (alpha = 0.99, L_x = 22.9 lambda_bar):
# N doubled, dt halved, cells halved at the particle number of ppc 10 (base: growth_a0.99 at 3.8).
if [[ $what == all || $what == conv99 ]]; then
  c=(--engine dsmc --alpha 0.99 --xi 1.0221 --rates --series --init refstate --stop-f1 0.1
    --t-block 2 --t-max 10000 --seeds 4 --seed 606 --deltas 3.8)
  run conv99_ppc20 "${c[@]}" --ppc 20
  run conv99_dt "${c[@]}" --ppc 10 --dt-frac 0.1
  run conv99_cell "${c[@]}" --ppc 2.5 --cell-frac 0.1666666667
fi
