#!/usr/bin/env bash
# Builds the libFuzzer harnesses in fuzz/ with clang (ASan + UBSan) and runs
# each for a bounded time; fails on any crash, leak, timeout or sanitizer
# report. Usage: scripts/fuzz.sh [SECONDS per harness, default 60] [harness...]
# Environment: FUZZ_BUILD (build directory, default build-fuzz).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
harnesses=("$@")
if [[ ${#harnesses[@]} -eq 0 ]]; then
  harnesses=(config checkpoint engine)
fi
build=${FUZZ_BUILD:-build-fuzz}

# clang, then the compiler-rt of that clang version (libFuzzer and the
# sanitizer runtimes; only recommended by clang, so not pulled in by
# --no-install-recommends).
VG_EXTRA_PACKAGES="clang" scripts/install-deps.sh
major=$(clang -dumpversion | cut -d. -f1)
VG_EXTRA_PACKAGES="clang libclang-rt-${major}-dev" scripts/install-deps.sh

mkdir -p "$build/include/vibrogas" "$build/obj" "$build/artifacts"
version=$(sed -n 's/^project(vibrogas VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
IFS=. read -r vmaj vmin vpat <<<"$version"
sed -e "s/@PROJECT_VERSION@/$version/" -e "s/@PROJECT_VERSION_MAJOR@/$vmaj/" \
    -e "s/@PROJECT_VERSION_MINOR@/$vmin/" -e "s/@PROJECT_VERSION_PATCH@/$vpat/" \
    include/vibrogas/version.h.in >"$build/include/vibrogas/version.h"

random123=$(dirname "$(dirname "$(find /usr/include /usr/local/include -name philox.h -path '*Random123*' 2>/dev/null | head -n1)")")
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cflags="-std=c17 -D_POSIX_C_SOURCE=200809L -O1 -g -ffp-contract=off $san
  -Iinclude -I$build/include -Isrc -Isrc/cli -I$random123 $(pkg-config --cflags inih gsl zlib lapacke)"
libs="$(pkg-config --libs inih gsl zlib lapacke) -lumfpack -lm"

# Only the modules the harnesses reach, instrumented for coverage.
sources=(src/core/error.c src/core/log.c src/core/version.c src/io/afile.c src/io/checkpoint.c
  src/rng/rng.c src/sample/sample.c src/cli/opts.c src/cli/config.c)
objs=()
for s in "${sources[@]}"; do
  o="$build/obj/$(echo "$s" | tr / _).o"
  # shellcheck disable=SC2086
  clang $cflags -fsanitize=fuzzer-no-link -c "$s" -o "$o"
  objs+=("$o")
done
# shellcheck disable=SC2086
clang $cflags -fsanitize=fuzzer fuzz/fuzz_config.c "${objs[@]}" $libs -o "$build/fuzz_config"
# shellcheck disable=SC2086
clang $cflags -fsanitize=fuzzer fuzz/fuzz_checkpoint.c "${objs[@]}" $libs -o "$build/fuzz_checkpoint"
# The checkpoint seeds come from the writer itself, so they follow the format version.
# shellcheck disable=SC2086
clang $cflags fuzz/seed_checkpoint.c "${objs[@]}" $libs -o "$build/seed_checkpoint"
mkdir -p "$build/seeds/checkpoint"
ASAN_OPTIONS=detect_leaks=1 "$build/seed_checkpoint" "$build/seeds/checkpoint"

# The engine loaders: the whole library (without OpenMP; the loaders are serial).
eobjs=()
for s in src/*/*.c; do
  case $s in src/cli/*) continue ;; esac
  o="$build/obj/$(echo "$s" | tr / _).o"
  # shellcheck disable=SC2086
  [[ " ${objs[*]} " == *" $o "* ]] || clang $cflags -fsanitize=fuzzer-no-link -c "$s" -o "$o"
  eobjs+=("$o")
done
clang $cflags -fsanitize=fuzzer fuzz/fuzz_engine.c "${eobjs[@]}" $libs -o "$build/fuzz_engine"
clang $cflags fuzz/seed_engine.c "${eobjs[@]}" $libs -o "$build/seed_engine"
mkdir -p "$build/seeds/engine"
ASAN_OPTIONS=detect_leaks=1 "$build/seed_engine" "$build/seeds/engine"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"
  mkdir -p "$work"
  seeds=()
  [[ -d "fuzz/corpus/$h" ]] && seeds+=("fuzz/corpus/$h")
  [[ -d "$build/seeds/$h" ]] && seeds+=("$build/seeds/$h")
  log="$build/fuzz-$h.log"
  max_len=8192
  [[ $h == engine ]] && max_len=32768 # the seed checkpoints are 3-12 kB
  echo "fuzz: $h for ${seconds}s (log $log)" >&2
  # New inputs go to the first (scratch) corpus; the committed seeds are read only.
  if ! "$build/fuzz_$h" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len="$max_len" -close_fd_mask=2 -print_final_stats=1 -dict="fuzz/$h.dict" \
      -artifact_prefix="$build/artifacts/$h-" "$work" "${seeds[@]}" >"$log" 2>&1; then
    echo "fuzz: $h FAILED; crash input under $build/artifacts/, report:" >&2
    grep -E "ERROR|runtime error|SUMMARY|==[0-9]+==" "$log" | head -n 40 >&2 || tail -n 40 "$log" >&2
    status=1
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
  cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -n1 || true)
  echo "fuzz: $h ok: ${runs:-?} runs in ${seconds}s, ${rate:-?} exec/s, ${cov:-cov: ?}" >&2
done
exit $status
