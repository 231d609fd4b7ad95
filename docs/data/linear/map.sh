#!/usr/bin/env bash
# Linearized hydrodynamics over xi* in [0.2, 3] for both walls (docs/stability.md, "Growth
# rates"): the leading rates on 27 aspect ratios in [0.3, 1.6] Delta_c(xi*) for q = 1..3
# (map_WALL_aALPHA.csv, spectrum columns + delta_exact; lead_WALL_aALPHA.csv the largest over
# q), the q = 1 zero crossing with the
# mode there (threshold_WALL_aALPHA.csv) and s at Delta = Delta_c / 2 (half_WALL_aALPHA.csv).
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
  half="$OUT/half_${wall}_a${ALPHA}.csv"
  echo "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind,delta_exact" > "$map.tmp"
  echo "xi_star,q,delta_lin,ds_ddelta,im_s,max_u_over_n,delta_exact" > "$thr.tmp"
  echo "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind" > "$half.tmp"
  for i in $(seq 0 56); do
    xi=$(awk -v i="$i" 'BEGIN { printf "%.4f", 0.2 + 0.05 * i }')
    dc=$("$V" marginal --method exact --wall "$wall" --xi "$xi" | awk -F, 'NR == 2 { print $4 }')
    [[ -n "$dc" ]] || continue # thermal wall below xi* tanh xi* = 1: no instability
    lo=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 0.3 * d }')
    hi=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 1.6 * d }')
    hd=$(awk -v d="$dc" 'BEGIN { printf "%.10g", 0.5 * d }')
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --delta-range "$lo:$hi:27" --q 1:3 \
      --modes 1 | awk -v d="$dc" -F, 'NR > 1 { print $0 "," d }' >> "$map.tmp"
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --threshold | awk 'NR > 1' >> "$thr.tmp"
    "$V" spectrum --alpha "$ALPHA" --wall "$wall" --xi "$xi" --delta "$hd" --modes 1 |
      awk 'NR > 1' >> "$half.tmp"
  done
  mv "$map.tmp" "$map"
  # the largest Re s over q (modes only) at each (xi*, Delta): lead_WALL_aALPHA.csv
  awk -F, 'NR > 1 && $8 == "mode" { k = $1 "," $2; if (!(k in r) || $5 > r[k]) { r[k] = $5; l[k] = $0 } }
    END { print "xi_star,delta,q,rank,re_s,im_s,max_u_over_n,kind,delta_exact"; for (k in l) print l[k] }' \
    "$map" | sort -t, -k1,1g -k2,2g > "$OUT/lead_${wall}_a${ALPHA}.csv"
  mv "$thr.tmp" "$thr"
  mv "$half.tmp" "$half"
done
