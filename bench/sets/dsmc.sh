#!/usr/bin/env bash
# DSMC throughput set (docs/dsmc.md, "Performance"): N = 1e4, 1e5, 1e6 particles at about
# 20 per cell, elastic periodic box, cells of lambda/3, dt = 0.25 mean free time, 1 and 2
# threads. Each row is the median of 3 timed segments. CLOCK=cpu (the default here) divides
# the process CPU time by the thread count, which discounts other processes on the same
# machine; CLOCK=wall gives wall-clock rates (use it on an idle machine); CLOCK=thread with
# OMP_WAIT_POLICY=passive gives the largest per-thread CPU time (critical path). Neither
# clock shields a run from a VM host that slows the vCPUs for seconds at a time: for ratios
# between runs (2 threads / 1 thread) use bench/alternate.sh or dsmc_cores.sh, which
# alternate the runs and take medians.
set -euo pipefail
BUILD=${1:-build}
CLOCK=${CLOCK:-cpu}
bin="$BUILD/bench_dsmc"
if [[ ! -x "$bin" ]]; then
  echo "dsmc.sh: $bin not built" >&2
  exit 1
fi
echo "# uptime: $(uptime)" >&2
echo "particles,threads,steps,particle_steps_per_s,collisions_per_s"
for n in 10000 100000 1000000; do
  case $n in
    10000) steps=400 ;;
    100000) steps=100 ;;
    *) steps=15 ;;
  esac
  for t in 1 2; do
    "$bin" --particles "$n" --ppc 20 --steps "$steps" --threads "$t" --warmup 5 --repeat 3 \
      --clock "$CLOCK"
  done
done
