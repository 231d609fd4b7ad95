#!/usr/bin/env bash
# Hysteresis in DSMC (docs/hydro.md 4.4): downward chains in Delta that start from a cluster.
# The first case starts from the hydrostatic cluster state (vibrogas hydro) above the
# threshold; every later case from the time-averaged fields of the case above it, stretched to
# its own L_y (vibrogas dsmc --init-fields). Each case runs T lambda_bar/v_b and averages the
# last T - T0; its |f1| (results.f1 of run.json) is compared with the upward series from a
# uniform gas (docs/data/conv090, docs/data/conv05). Cases already finished (run.json present)
# are skipped, so the script continues an interrupted series.
# Usage (from the repository root): [T=.. T0=..] docs/data/hysteresis/run.sh CHAIN SEED [VIBROGAS]
#   CHAIN a090: alpha 0.90, xi* 1.0221, Delta 2.8 2.6 2.5 2.4 2.3 2.2 2.0 (hydro start 3.0)
#   CHAIN a095: alpha 0.95, xi* 0.5,    Delta 6.4 6.2 6.0 5.8 5.6 5.4 5.2 (hydro start 6.6)
#   run.sh up CHAIN SEED: the same cases from a uniform gas at the Delta values near the onset
#   (a090: 2.6 2.5 2.4; a095: 6.2 6.0 5.8), the same run length, for the upward side.
set -euo pipefail
up=0
if [[ $1 == up ]]; then up=1; shift; fi
chain=$1 seed=$2 vg=${3:-build/vibrogas}
out=docs/data/hysteresis
T=${T:-2000} T0=${T0:-1000}   # run length and transient of every case (env)
case $chain in
  a090) alpha=0.90 xi=1.0221 start=3.0 deltas=(2.8 2.6 2.5 2.4 2.3 2.2 2.0) ;;
  a095) alpha=0.95 xi=0.5 start=6.6 deltas=(6.4 6.2 6.0 5.8 5.6 5.4 5.2) ;;
  *) echo "unknown chain $chain" >&2; exit 2 ;;
esac
base=$out/${chain}_s$seed
[[ $T != 2000 || $T0 != 1000 ]] && base=${base}_T$T
if [[ $up == 1 ]]; then
  base=$out/${chain}_up_s$seed
  [[ $chain == a090 ]] && deltas=(2.6 2.5 2.4) || deltas=(6.2 6.0 5.8)
  mkdir -p "$base"
  for d in "${deltas[@]}"; do
    dir=$base/d$d
    if [[ ! -f $dir/run.json ]]; then
      OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$vg" dsmc --alpha "$alpha" --xi "$xi" --delta "$d" \
        --ppc 10 --time $T --transient $T0 --seed "$seed" -q --force -o "$dir" 2>"$dir.log" ||
        { cat "$dir.log" >&2; exit 1; }
      rm -f "$dir/timeseries.csv"
      gzip -9f "$dir/fields.csv"
    fi
    echo "$chain up seed $seed Delta $d: $(grep -o '"f1": [0-9.e-]*' "$dir/run.json" | head -1)" >&2
  done
  exit 0
fi
mkdir -p "$base"
if [[ ! -f $base/hydro/run.json ]]; then
  "$vg" hydro --alpha "$alpha" --xi "$xi" --delta "$start" --grid 64:64 --stretch-x 3 \
    --stretch-y 2 --max-density 400 -q --force -o "$base/hydro"
fi
prev=$base/hydro/fields.csv
# finished cases keep their fields gzipped; the next case reads them back through a copy
unz() { if [[ -f $1.gz ]]; then zcat "$1.gz" >"$base/.init.csv"; echo "$base/.init.csv"; else echo "$1"; fi; }
for d in "${deltas[@]}"; do
  dir=$base/d$d
  if [[ ! -f $dir/run.json ]]; then
    init=$(unz "$prev")
    OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$vg" dsmc --alpha "$alpha" --xi "$xi" --delta "$d" \
      --ppc 10 --init-fields "$init" --time $T --transient $T0 --seed "$seed" -q --force \
      -o "$dir" 2>"$dir.log" || { cat "$dir.log" >&2; exit 1; }
    rm -f "$dir/timeseries.csv" "$base/.init.csv"
    gzip -9f "$dir/fields.csv"
  fi
  f1=$(grep -o '"f1": [0-9.e-]*' "$dir/run.json" | head -1 | awk '{print $2}')
  echo "$chain seed $seed Delta $d: |f1| = $f1" >&2
  prev=$dir/fields.csv
done
