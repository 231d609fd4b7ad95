#!/usr/bin/env bash
# Hysteresis chains with vibrogas sweep --hysteresis (docs/hydro.md 4.5): each case of a chain
# starts from the final particles of the one before it. Resumable: rerun the same command.
#   bash docs/data/hysteresis/sweeps.sh BUILD/vibrogas OUTDIR
# Each sweep's sweep.csv, cases.csv, delta_c.json and run.json are kept in
# docs/data/hysteresis/sweeps/NAME/ (the case directories, with their final.vgck states, are not).
set -euo pipefail
vg=${1:-build/vibrogas}
out=${2:-out/hys}
mkdir -p "$out"
run() { # name, options...
  local name=$1; shift
  if [[ -f $out/$name/delta_c.json ]]; then return; fi
  if [[ -f $out/$name/run.json ]]; then
    "$vg" sweep "$@" --resume -q -o "$out/$name"
  else
    "$vg" sweep "$@" -q -o "$out/$name"
  fi
}
common="--engine dsmc --ppc 10 --t-max 6000 --seeds 3 --seed 4242"
run a090_down --alpha 0.90 --xi 1.0221 --deltas 3.0,2.8,2.6,2.5,2.4,2.3,2.2 --hysteresis down $common
run a090_up   --alpha 0.90 --xi 1.0221 --deltas 3.0,2.8,2.6,2.5,2.4,2.3,2.2 --hysteresis up $common
run a095_down --alpha 0.95 --xi 0.5 --deltas 6.6,6.4,6.2,6.0,5.8,5.6,5.4 --hysteresis down $common
run a095_up   --alpha 0.95 --xi 0.5 --deltas 6.6,6.4,6.2,6.0,5.8,5.6,5.4 --hysteresis up $common
