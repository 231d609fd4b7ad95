#!/usr/bin/env bash
# The effective-box prediction (docs/stability.md 9) for every profile of run.sh, in three bulk
# windows (x/L_x from 0.3, 0.4, 0.6 to 1): effective.csv. The profiles are kept here as
# NAME/fields.csv.gz; with OUTDIR (run.sh's) the fresh ones are used and copied in.
#   bash docs/data/knudsen/effective.sh BUILD [OUTDIR]
set -euo pipefail
BUILD=${1:-build}
SRC=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
V="$BUILD/vibrogas"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out="$here/effective.csv"
first=1
for name in dsmc_a0.95_xi0.50 dsmc_a0.95_xi0.75 dsmc_a0.90_xi1.022 dsmc_a0.95_xi1.022 \
  dsmc_a0.97_xi1.022 dsmc_a0.95_xi1.30 dsmc_a0.95_xi1.60 dsmc_a0.98_xi1.022 \
  dsmc_a0.99_xi1.022 md_nu0.01 md_nu0.00617 dsmc_a0.97_xi0.50 dsmc_a0.99_xi0.50; do
  if [[ -n $SRC && -f $SRC/$name/fields.csv ]]; then
    mkdir -p "$here/$name"
    gzip -9nc "$SRC/$name/fields.csv" > "$here/$name/fields.csv.gz"
    cp "$SRC/$name/run.json" "$here/$name/run.json"
  fi
  [[ -f $here/$name/fields.csv.gz ]] || continue
  gunzip -c "$here/$name/fields.csv.gz" > "$tmp/fields.csv"
  case $name in
    md_*) alpha=0.925 ;;
    *) alpha=${name#dsmc_a}; alpha=${alpha%%_*} ;;
  esac
  for lo in 0.3 0.4 0.6; do
    "$V" effective --alpha "$alpha" --fields "$tmp/fields.csv" --window-lo "$lo" > "$tmp/row"
    if ((first)); then
      echo "name,$(head -1 "$tmp/row")" > "$out.tmp"
      first=0
    fi
    echo "$name,$(tail -1 "$tmp/row")" >> "$out.tmp"
  done
done
mv "$out.tmp" "$out"
