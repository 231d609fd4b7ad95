#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the data of Fig. 1 (theory) with `vibrogas marginal` and renders it.
# Usage: figures/fig01_theory.sh [VIBROGAS] [DATA_DIR] [OUT.png]
set -euo pipefail
VG=${1:-build/vibrogas}
DIR=${2:-out/fig01}
PNG=${3:-$DIR/fig01_theory.png}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$DIR"
for m in wkb exact; do
  for w in vibrating thermal; do
    "$VG" marginal --method "$m" --wall "$w" --xi-range 0.2:3:561 -o "$DIR/${m}_${w}.csv"
  done
done
"$VG" marginal --landmarks -o "$DIR/landmarks.csv"
gnuplot -c "$here/fig01_theory.gp" "$DIR" "$PNG"
echo "$PNG"
