#!/usr/bin/env bash
# The corner cluster of docs/dsmc.md "Resolution that follows the state" at ppc 8, 16, 32 with
# both options (and plain at ppc 32): does the sub-cell answer converge in the particle number?
#   bash docs/data/cluster/run_resolve.sh BUILD OUTDIR
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/cluster_resolve}
V="$BUILD/vibrogas"
mkdir -p "$OUT"
one() { # name, options...
  local name=$1
  shift
  [[ -f "$OUT/$name/run.json" ]] || "$V" dsmc --alpha 0.9 --xi 1.3 --delta 2.8 --time 400 \
    --seed 4 --series-every 20 -q "$@" -o "$OUT/$name"
}
for ppc in 8 16 32; do
  one "resolved_ppc$ppc" --ppc "$ppc" --dt-follow --subcells
done
one plain_ppc32 --ppc 32 --no-dt-follow
one follow_ppc32 --ppc 32 --dt-follow
