#!/usr/bin/env bash
# Marginal-curve benchmark: 200 points x 2 walls x {WKB, exact}; target < 1 s CPU on one core.
set -euo pipefail
BUILD=${1:-build}
"$BUILD/bench_stability" --points 200 --runs 7
