#!/usr/bin/env bash
# Linearized hydrodynamics: one spectrum at 64 points (target < 50 ms), a curve of 200 Delta
# values (target < 2 s), one threshold; CPU time on one core (one OpenBLAS thread).
set -euo pipefail
BUILD=${1:-build}
OPENBLAS_NUM_THREADS=1 "$BUILD/bench_linear" --runs 7
