#!/usr/bin/env bash
# MD engine speed set: N = 1e4, 1e5, 1e6 at nu = 0.01 and 0.1, elastic periodic (like for like with
# the reference codes) and inelastic driven (alpha = 0.925, sawtooth wall, L_x/lambda_bar = 3.6 as
# in the paper's MD runs). One core, CPU time. Usage: bench/sets/edmd.sh [BUILD] [REPEATS]
set -euo pipefail
BUILD=${1:-build}
REP=${2:-1}
B="$BUILD/bench_edmd"
[[ -x $B ]] || { echo "edmd.sh: $B not built" >&2; exit 1; }
echo "particles,nu,alpha,wall,collisions,events,collisions_per_s,events_per_s,peak_rss_mb,crossings,stale,other_events"
for n in 10000 100000 1000000; do
  c=$(( n < 1000000 ? 2000000 : 4000000 ))
  for nu in 0.01 0.1; do
    for r in $(seq "$REP"); do
      "$B" --particles $n --nu $nu --alpha 1 --wall periodic --collisions $c --seed $r
      "$B" --particles $n --nu $nu --alpha 0.925 --wall sawtooth --collisions $c --seed $r
    done
  done
done
