#!/usr/bin/env bash
# DSMC thread scaling on a machine whose cores may not be equally fast (a VM whose vCPUs
# share host cores with other tenants). For N = 1e4, 1e5, 1e6: one thread pinned to each
# core in turn (taskset), then two threads, alternating, REPEAT times; prints the medians
# (particle-steps/s) and two ratios: 2-thread / fastest core (the usual speed-up) and
# 2-thread / (core 0 + core 1) (the parallel efficiency against what the two cores can do
# alone). Also the ceiling of a 2-thread run: two independent boxes of N/2 particles, one
# per thread, at the same time (`bench_dsmc --independent free`: what two busy cores give
# when splitting the box costs nothing; below core 0 + core 1 where the host slows a vCPU
# whose sibling is busy), and 2-thread / ceiling, the efficiency of the split itself.
# Needs taskset (util-linux) and two online CPUs 0 and 1. Before and after, bench_hiccups
# prints to stderr what the machine takes of each CPU (docs/validation-dsmc.md).
set -euo pipefail
BUILD=${1:-build}
REPEAT=${REPEAT:-5}
bin="$BUILD/bench_dsmc"
if [[ ! -x "$bin" ]]; then
  echo "dsmc_cores.sh: $bin not built" >&2
  exit 1
fi
echo "# uptime: $(uptime)" >&2
# shellcheck source=SCRIPTDIR/../hiccups.sh
source "$(dirname "$0")/../hiccups.sh"
hiccups before
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
echo "particles,core0,core1,two_threads,speedup_vs_fastest,efficiency_vs_sum,ceiling,efficiency_vs_ceiling"
for n in 10000 100000 1000000; do
  case $n in
    10000) steps=800 ;;
    100000) steps=100 ;;
    *) steps=15 ;;
  esac
  c0=() c1=() t2=() ce=()
  for ((k = 0; k < REPEAT; ++k)); do
    args=(--particles "$n" --ppc 20 --steps "$steps" --warmup 5 --repeat 3 --clock wall)
    c0+=("$(taskset -c 0 "$bin" "${args[@]}" --threads 1 | cut -d, -f4)")
    c1+=("$(taskset -c 1 "$bin" "${args[@]}" --threads 1 | cut -d, -f4)")
    t2+=("$("$bin" "${args[@]}" --threads 2 | cut -d, -f4)")
    ce+=("$("$bin" "${args[@]}" --threads 2 --independent free | cut -d, -f4)")
  done
  m0=$(printf '%s\n' "${c0[@]}" | median)
  m1=$(printf '%s\n' "${c1[@]}" | median)
  m2=$(printf '%s\n' "${t2[@]}" | median)
  mc=$(printf '%s\n' "${ce[@]}" | median)
  awk -v n="$n" -v a="$m0" -v b="$m1" -v c="$m2" -v d="$mc" \
    'BEGIN { f = a > b ? a : b; printf "%d,%.3g,%.3g,%.3g,%.2f,%.2f,%.3g,%.2f\n", n, a, b, c, c / f, c / (a + b), d, c / d }'
done
hiccups after
