#!/usr/bin/env bash
# Leading growth rates of the linearized hydrodynamics over (xi*, Delta) for both walls, and
# the q = 1 thresholds with the mode at the crossing (docs/stability.md, "Growth rates").
#   bash docs/data/linear/map.sh BUILD ALPHA OUTDIR
set -euo pipefail
BUILD=${1:-build}
ALPHA=${2:-0.95}
OUT=${3:-docs/data/linear}
V="$BUILD/vibrogas"
mkdir -p "$OUT"
for wall in vibrating thermal; do
  map="$OUT/map_${wall}_a${ALPHA}.csv"
  thr="$OUT/threshold_${wall}_a${ALPHA}.csv"
  : > "$map.tmp"
  : > "$thr.tmp"
  for i in $(seq 0 56); do
    xi=$(awk -v i="$i" 'BEGIN { printf "%.4f", 0.2 + 0.05 * i }')
    dc=$("$V" marginal --method exact --wall "$wall" --xi "$xi" | awk -F, 'NR == 2 { print $4 }')
    [[ -n "$dc" ]] || continue # thermal wall below xi* tanh xi* = 1: no instability
    lo=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 0.3 * d }')
    hi=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 1.6 * d }')
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --delta-range "$lo:$hi:27" --q 1:3 \
      --modes 3 | awk -v d="$dc" -F, 'NR > 1 { print $0 "," d }' >> "$map.tmp"
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --threshold | awk -F, 'NR > 1' >> "$thr.tmp"
    half=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 0.5 * d }')
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --delta "$half" --modes 1 |
      awk -F, 'NR > 1 { print "half," $0 }' >> "$thr.tmp"
  done
  { echo "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind,delta_exact"; cat "$map.tmp"; } > "$map"
  mv "$thr.tmp" "$thr"
  rm -f "$map.tmp"
done
