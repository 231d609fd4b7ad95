#!/usr/bin/env bash
# Bifurcation diagrams of the hydrostatic states (docs/hydro.md): both walls, xi* in
# 0.3-2 (thermal: above 1.1997, where its instability starts), two grids each for the
# convergence of the branch point, the fold and the |f1|^2 coefficient.
# Usage: docs/data/hydro/run.sh [VIBROGAS]   (from the repository root; about 20 min)
set -euo pipefail
vg=${1:-build/vibrogas}
out=docs/data/hydro
export OPENBLAS_NUM_THREADS=1
cases=(
  "vibrating 0.3" "vibrating 0.5" "vibrating 0.75" "vibrating 1.0221" "vibrating 1.1"
  "vibrating 1.2" "vibrating 1.22" "vibrating 1.24" "vibrating 1.26" "vibrating 1.3"
  "vibrating 1.5" "vibrating 1.6" "vibrating 2.0" "thermal 1.21"
  "thermal 1.25" "thermal 1.3" "thermal 1.5" "thermal 1.75" "thermal 2.0"
)
for c in "${cases[@]}"; do
  read -r wall xi <<<"$c"
  dc=$("$vg" marginal --method exact --wall "$wall" --xi "$xi" | awk -F, 'NR==2{print $4}')
  f=0.8; [[ $wall == thermal && $xi == 1.2* ]] && f=0.2; [[ $wall == thermal && $xi == 1.3 ]] && f=0.5
  lo=$(awk -v d="$dc" -v f="$f" 'BEGIN{printf "%.6g", f*d}')
  hi=$(awk -v d="$dc" 'BEGIN{printf "%.6g", 1.5*d}')
  for g in 64:48 128:96; do
    dir=$out/${wall}_xi${xi}_g${g/:/x}
    [[ -f $dir/run.json ]] && continue
    "$vg" bifurcation --wall "$wall" --xi "$xi" --delta "$lo:$hi" --grid "$g" \
      --stretch-x 3 --stretch-y 2 --max-density 100 --max-states 400 --points-1d 8 \
      --quiet --force -o "$dir"
    echo "$wall xi* $xi grid $g: $(grep -o '"bifurcation": "[a-z]*"' "$dir/run.json")" >&2
  done
done
python3 "$out/summary.py" "$out" >"$out/summary.csv"
