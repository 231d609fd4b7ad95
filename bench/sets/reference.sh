#!/usr/bin/env bash
# Side by side with the reference codes (docs/benchmarks.md): vibrogas' engines and the
# reference programs on the same workloads, alternated REPEAT rounds on one pinned core
# (CORE, default 0), medians and their ratio.
#   DSMC: bench_dsmc (periodic box, cells of lambda/3, 20 per cell, dt = 0.25 mean free time)
#         against SPARTA on bench/reference/in.hs2d (same cells, particles per cell and dt).
#   EDMD: bench_edmd (elastic, periodic) against harddisks on bench/reference/harddisks/*.dat.
# The reference programs are built outside the project (docs/benchmarks.md says how) and named
# by SPARTA=/path/spa_serial and HARDDISKS=/path/mdhdd; a code that is not named is skipped.
# WHAT=dsmc|edmd|all (default all), SIZES (default "1e4 1e5 1e6").
# Usage: SPARTA=... HARDDISKS=... bench/sets/reference.sh [BUILD] [REPEAT]
set -euo pipefail
BUILD=${1:-build}
REP=${2:-${REPEAT:-3}}
CORE=${CORE:-0}
WHAT=${WHAT:-all}
SIZES=${SIZES:-"1e4 1e5 1e6"}
here=$(cd "$(dirname "$0")/.." && pwd)
ref="$here/reference"
pin=(taskset -c "$CORE")
command -v taskset >/dev/null || pin=()
if [[ -z ${SPARTA:-} && -z ${HARDDISKS:-} ]]; then
  echo "reference.sh: skipped (set SPARTA and/or HARDDISKS to the reference binaries, docs/benchmarks.md)"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR]=$1} END {if (NR) print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
echo "# uptime: $(uptime)" >&2
echo "engine,workload,particles,vibrogas_median,reference_median,ratio,unit,rounds"

sparta_rate() { # nx ny steps -> particle-steps/s
  (cd "$tmp" && cp "$ref"/in.hs2d "$ref"/hs.species "$ref"/hs.vss . &&
    "${pin[@]}" "$SPARTA" -in in.hs2d -screen none -log log -var nx "$1" -var ny "$2" \
      -var steps "$3" -var coll 1 -var optmove yes -var reorder 10 >/dev/null &&
    awk '/^Loop time of/ {t = $4; np = $(NF - 1)} END {print np * '"$3"' / t}' log)
}
if [[ -n ${SPARTA:-} && ($WHAT == all || $WHAT == dsmc) ]]; then
  for n in $SIZES; do
    case $n in
      1e4) g="25 20 5000" st=400 ;;
      1e5) g="100 50 500" st=100 ;;
      1e6) g="250 200 50" st=15 ;;
      *) echo "reference.sh: size $n not in the SPARTA inputs" >&2; exit 2 ;;
    esac
    : >"$tmp/a"
    : >"$tmp/b"
    for ((r = 0; r < REP; ++r)); do
      "${pin[@]}" "$BUILD/bench_dsmc" --particles "$n" --ppc 20 --steps "$st" --threads 1 \
        --warmup 5 --repeat 1 --clock cpu | tail -n1 | cut -d, -f4 >>"$tmp/a"
      # shellcheck disable=SC2086
      sparta_rate $g >>"$tmp/b"
    done
    a=$(median <"$tmp/a")
    b=$(median <"$tmp/b")
    awk -v n="$n" -v a="$a" -v b="$b" -v r="$REP" 'BEGIN {
      printf "dsmc,hard-disk box 20/cell,%s,%.3g,%.3g,%.2f,particle-steps/s,%d\n", n, a, b, a / b, r }'
  done
fi

hdd_rate() { # config -> collisions/s of steady running
  (cd "$tmp" && cp "$1" in.dat && "${pin[@]}" stdbuf -oL "$HARDDISKS" in.dat |
    python3 "$ref/harddisks/tslog.py" log.txt && python3 "$ref/harddisks/rate.py" log.txt |
    awk '{print $4}'; rm -f ./*.sph ./*.xyz)
}
if [[ -n ${HARDDISKS:-} && ($WHAT == all || $WHAT == edmd) ]]; then
  for n in $SIZES; do
    for nu in 0.01 0.1; do
      c=$([[ $n == 1e6 ]] && echo 4000000 || echo 2000000)
      : >"$tmp/a"
      : >"$tmp/b"
      for ((r = 0; r < REP; ++r)); do
        "${pin[@]}" "$BUILD/bench_edmd" --particles "$n" --nu "$nu" --alpha 1 --wall periodic \
          --collisions "$c" --seed $((r + 1)) | tail -n1 | cut -d, -f7 >>"$tmp/a"
        hdd_rate "$ref/harddisks/hdd_phi${nu}_N${n}.dat" >>"$tmp/b"
      done
      a=$(median <"$tmp/a")
      b=$(median <"$tmp/b")
      awk -v n="$n" -v nu="$nu" -v a="$a" -v b="$b" -v r="$REP" 'BEGIN {
        printf "edmd,elastic periodic nu = %s,%s,%.3g,%.3g,%.2f,collisions/s,%d\n", nu, n, a, b, a / b, r }'
    done
  done
fi
