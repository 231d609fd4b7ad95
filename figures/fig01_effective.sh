#!/usr/bin/env bash
# Fig. 1 with the effective-box predictions: figures/fig01_effective.sh [VIBROGAS] [OUT.png]
set -euo pipefail
V=${1:-build/vibrogas}
OUT=${2:-docs/figures/full_fig01_effective.png}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$V" marginal --xi-range 0.2:1.8:161 --method exact -o "$tmp/exact.csv"
"$V" marginal --xi-range 0.2:1.8:161 --method wkb -o "$tmp/wkb.csv"
gnuplot -c "$here/fig01_effective.gp" "$tmp" "$here/../docs/data" "$OUT"
