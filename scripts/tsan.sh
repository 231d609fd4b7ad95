#!/usr/bin/env bash
# ThreadSanitizer run of the multi-threaded tests: clang with -fsanitize=thread, LLVM's
# OpenMP runtime and its Archer tool, which tells TSan what OpenMP's regions and barriers
# order (without it the runtime's own synchronisation is invisible and every barrier looks
# like a race). Fails on the first report. The DSMC step runs several steps per parallel
# region with one barrier per step, relying on double-buffered arrays instead of a second
# barrier; this is the check that the reasoning holds (docs/dsmc.md).
# Usage: scripts/tsan.sh [build directory, default build-tsan] [ctest label regex]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-tsan}
labels=${2:-threads|restart}

VG_EXTRA_PACKAGES="clang" scripts/install-deps.sh
major=$(clang -dumpversion | cut -d. -f1)
VG_EXTRA_PACKAGES="clang libomp-${major}-dev libclang-rt-${major}-dev" scripts/install-deps.sh
archer=/usr/lib/llvm-${major}/lib/libarcher.so
if [[ ! -f "$archer" ]]; then
  echo "tsan.sh: $archer not found (package libomp-${major}-dev)" >&2
  exit 1
fi

CC=clang cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_FLAGS=-fsanitize=thread \
  -DVG_WERROR=ON -DVG_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "${JOBS:-2}"
cd "$build"
OMP_TOOL_LIBRARIES="$archer" \
  TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=1 exitcode=66" \
  ctest -L "$labels" --output-on-failure -j "${JOBS:-2}"
