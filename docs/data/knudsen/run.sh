#!/usr/bin/env bash
# 1D (y-homogeneous) profiles of every point of the --full table and of the Knudsen series,
# below their thresholds, for the effective-box prediction (`vibrogas effective`,
# docs/stability.md 9). Each run is one dsmc/md run directory; a finished one is kept.
#   bash docs/data/knudsen/run.sh BUILD OUTDIR [profiles|onset]   (default profiles)
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-out/knudsen}
V="$BUILD/vibrogas"
mkdir -p "$OUT"
dsmc() { # name alpha xi delta lx
  local d="$OUT/$1"
  [[ -f "$d/run.json" ]] && return 0
  local mx
  mx=$(python3 -c "print(max(40, round(8 * $5)))")
  "$V" dsmc --alpha "$2" --xi "$3" --delta "$4" --ppc 20 --time 6000 --transient 500 \
    --grid "$mx:4" --seed 11 -q -o "$d"
}
md() { # name nu delta
  local d="$OUT/$1"
  [[ -f "$d/run.json" ]] && return 0
  "$V" md --alpha 0.925 --nu "$2" --lx 100 --delta "$3" --time 1e6 --transient 1e5 \
    --grid 40:4 --seed 11 -q -o "$d"
}
what=${3:-profiles}
# the seven DSMC points of the --full table (docs/reproduction.md), then the Knudsen series
if [[ $what == profiles ]]; then
dsmc dsmc_a0.95_xi0.50 0.95 0.5 2.0 4.89
dsmc dsmc_a0.95_xi0.75 0.95 0.75 1.5 7.34
dsmc dsmc_a0.90_xi1.022 0.90 1.0221 1.0 6.90
dsmc dsmc_a0.95_xi1.022 0.95 1.0221 1.0 10.0
dsmc dsmc_a0.97_xi1.022 0.97 1.0221 1.0 13.06
dsmc dsmc_a0.95_xi1.30 0.95 1.3 1.0 12.72
dsmc dsmc_a0.95_xi1.60 0.95 1.6 0.8 15.65
dsmc dsmc_a0.98_xi1.022 0.98 1.0221 1.0 16.1
dsmc dsmc_a0.99_xi1.022 0.99 1.0221 1.0 22.9
md md_nu0.01 0.01 2.0
md md_nu0.00617 0.00617 3.0
# the second xi* of the Knudsen series (xi* = 0.5 at alpha = 0.97, 0.99; 0.95 is above)
dsmc dsmc_a0.97_xi0.50 0.97 0.5 2.0 6.39
dsmc dsmc_a0.99_xi0.50 0.99 0.5 2.0 11.2
fi
# The onset at the two larger boxes of the Knudsen series (the --full protocol: 7 Delta values
# from 0.8 WKB to 1.05 exact, one refinement round, cases stopped when steady): `vibrogas atlas`,
# continued with --resume when killed. Run separately: bash docs/data/knudsen/run.sh BUILD OUT onset
if [[ $what == onset ]]; then
  a=(--alpha 0.98,0.99 --xi 1.0221 --seeds 1 --points 7 --bisect 1 --t-max 2000 --seed 41 -q)
  if [[ -f $OUT/onset/atlas.csv ]]; then :
  elif [[ -d $OUT/onset ]]; then "$V" atlas "${a[@]}" --resume -o "$OUT/onset"
  else "$V" atlas "${a[@]}" -o "$OUT/onset"; fi
fi
