#!/usr/bin/env bash
# Hydrostatic continuation: a branch of 100 states on a 100 x 300 grid (target: under a
# minute of CPU on one core), and a 64 x 64 branch for comparison.
set -euo pipefail
BUILD=${1:-build}
OPENBLAS_NUM_THREADS=1 "$BUILD/bench_hydro" --grid 64:64 --states 100 --runs 3
OPENBLAS_NUM_THREADS=1 "$BUILD/bench_hydro" --grid 100:300 --states 100 --runs 1
