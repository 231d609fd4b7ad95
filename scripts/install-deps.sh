#!/usr/bin/env bash
# Installs the Debian packages vibrogas needs to build, test and plot.
# Idempotent: does nothing when everything is present. As root it runs
# apt-get; otherwise it prints the exact command to run and fails.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git python3
  libgsl-dev librandom123-dev libinih-dev zlib1g-dev liblapacke-dev libopenblas-dev
  libsuitesparse-dev
  gnuplot-nox
)
# Extra tools some targets need (fuzzing, memcheck), listed in VG_EXTRA_PACKAGES.
if [[ -n "${VG_EXTRA_PACKAGES:-}" ]]; then
  read -r -a extra <<<"$VG_EXTRA_PACKAGES"
  packages+=("${extra[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

cmd="apt-get install -y --no-install-recommends ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "vibrogas: error: missing Debian packages; run as root: apt-get update && $cmd" >&2
  exit 1
fi
echo "vibrogas: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# shellcheck disable=SC2086
$cmd
