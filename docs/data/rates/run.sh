#!/usr/bin/env bash
# DSMC growth and damping rates of the q = 1 mode at alpha = 0.95, L_x = 10 lambda_bar
# (xi* = 1.0221; exact NS threshold 2.916), docs/stability.md "Rates measured in DSMC".
# Each series keeps its case directories, so a killed run continues with --resume.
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
C="--engine dsmc --alpha 0.95 --lx 10 --ppc 10 --rates --series --init refstate --stop-f1 0.1 \
   --t-block 2"
# One sweep for both sides of the NS threshold (2.916): below it the cases run 2e4 lambda_bar/v_b
# and give the damping rate of the autocorrelation of f1; above it (or wherever |f1| reaches
# 0.1) the growth rate from the reference state.
if [[ $what == all || $what == a095 ]]; then
  run a095 $C --t-max 20000 --seeds 4 --seed 303 \
    --deltas 1.2,1.6,2.0,2.4,2.6,3.0,3.4,3.8,4.2,4.6,5.0
fi
