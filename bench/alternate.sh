#!/usr/bin/env bash
# Compares benchmark commands on a machine whose speed drifts (a shared VM): runs them in
# turn, REPEAT rounds, and prints for each the median of CSV field FIELD of its last line
# (default 4, the rate of bench_dsmc; use FIELD=7 for bench_edmd's collisions/s) and its ratio
# to the first command's median. Rounds alternate, so a slow phase of the machine hits every
# command alike.
# Usage: REPEAT=10 [FIELD=4] bench/alternate.sh "cmd A" "cmd B" ...
set -euo pipefail
REPEAT=${REPEAT:-10}
FIELD=${FIELD:-4}
if [[ $# -lt 1 ]]; then
  echo "usage: REPEAT=R $0 \"command\" ..." >&2
  exit 2
fi
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
echo "# uptime: $(uptime)" >&2
for ((r = 0; r < REPEAT; ++r)); do
  for ((j = 1; j <= $#; ++j)); do
    v=$(bash -c "${!j}" | tail -n1 | cut -d, -f"$FIELD")
    echo "$j $v" >>"$tmp"
  done
done
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
echo "median,ratio_to_first,command"
m1=""
for ((j = 1; j <= $#; ++j)); do
  m=$(awk -v j="$j" '$1 == j {print $2}' "$tmp" | median)
  [[ -z "$m1" ]] && m1=$m
  awk -v m="$m" -v f="$m1" -v c="${!j}" 'BEGIN { printf "%.4g,%.3f,%s\n", m, m / f, c }'
done
