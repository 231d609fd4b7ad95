#!/usr/bin/env bash
# Long runs at the Delta where the downward chains of run.sh end between cluster and gas
# (a090: 2.5, a095: 6.0): start from the chain's state one step above (seed 1) and run
# 6000 lambda_bar/v_b, averaging the last 1000; the same from a uniform gas.
# Usage (from the repository root, after run.sh a090 1 and run.sh a095 1):
#   docs/data/hysteresis/long.sh [VIBROGAS [SEED [CHAINS]]]   (SEED default 11; CHAINS "a090 a095")
set -euo pipefail
vg=${1:-build/vibrogas} seed=${2:-11} chains=${3:-a090 a095}
sfx=""
[[ $seed != 11 ]] && sfx=_s$seed
out=docs/data/hysteresis/long
mkdir -p "$out"
run() { # name alpha xi delta init-args...
  local name=$1 alpha=$2 xi=$3 d=$4
  shift 4
  name=$name$sfx
  [[ -f $out/$name/run.json ]] && return 0
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$vg" dsmc --alpha "$alpha" --xi "$xi" --delta "$d" \
    --ppc 10 --time 6000 --transient 5000 --seed "$seed" -q --force "$@" -o "$out/$name" 2>/dev/null
  rm -f "$out/$name/timeseries.csv"
  gzip -9f "$out/$name/fields.csv"
  echo "$name: $(grep -o '"f1": [0-9.e-]*' "$out/$name/run.json" | head -1)" >&2
}
h=docs/data/hysteresis
zcat $h/a090_s1/d2.6/fields.csv.gz >"$out/.a090$sfx.csv"
zcat $h/a095_s1/d6.2/fields.csv.gz >"$out/.a095$sfx.csv"
if [[ " $chains " == *" a090 "* ]]; then
  run a090_down_d2.5 0.90 1.0221 2.5 --init-fields "$out/.a090$sfx.csv"
  run a090_up_d2.5 0.90 1.0221 2.5
fi
if [[ " $chains " == *" a095 "* ]]; then
  run a095_down_d6.0 0.95 0.5 6.0 --init-fields "$out/.a095$sfx.csv"
  run a095_up_d6.0 0.95 0.5 6.0
fi
rm -f "$out/.a090$sfx.csv" "$out/.a095$sfx.csv"
