#!/usr/bin/env bash
# Runs every benchmark set (bench/sets/*.sh) against the binaries in BUILD (default build/).
set -euo pipefail
BUILD=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
shopt -s nullglob
sets=("$here"/sets/*.sh)
if [[ ${#sets[@]} -eq 0 ]]; then
  echo "no benchmark sets in bench/sets/"
  exit 0
fi
for s in "${sets[@]}"; do
  echo "== $(basename "$s")"
  bash "$s" "$BUILD"
done
