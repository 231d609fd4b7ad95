#!/usr/bin/env bash
# Runs the test suite (or the tests matching a regex) under valgrind memcheck;
# fails on any memory error or definite leak, in the test programs and in the
# vibrogas commands they start. Usage: scripts/memcheck.sh BUILD_DIR [REGEX]
# (BUILD_DIR: a build without sanitizers; tests labelled slow are left out).
set -euo pipefail
build=${1:?usage: scripts/memcheck.sh BUILD_DIR [REGEX]}
regex=${2:-.}
supp="$(cd "$(dirname "$0")" && pwd)/valgrind.supp"
VG_EXTRA_PACKAGES="valgrind" "$(dirname "$0")/install-deps.sh"
cd "$build/tests"
mapfile -t tests < <(ctest -N -LE slow -R "$regex" | sed -n 's/^ *Test *#[0-9]*: *//p')
if [[ ${#tests[@]} -eq 0 ]]; then
  echo "memcheck: no tests match '$regex'" >&2
  exit 1
fi
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
bin=$(cd .. && pwd)
failed=()
skipped=()
for t in "${tests[@]}"; do
  log="memcheck-$t.log"
  rm -f "$log".*
  # The test's command line and environment as ctest runs it (a test may run another
  # test's program, e.g. test_dsmc_one_thread = test_dsmc with OMP_THREAD_LIMIT=1).
  info=$(ctest -N -V -R "^$t\$")
  eval "cmd=($(sed -n 's/^[0-9]*: Test command: //p' <<<"$info"))"
  mapfile -t envs < <(sed -n 's/^[0-9]*:  \([A-Za-z_][A-Za-z0-9_]*=.*\)$/\1/p' <<<"$info")
  if [[ ${#cmd[@]} -eq 0 || "${cmd[0]}" != "$bin"/* ]]; then
    # A script (test_install: cmake --install and a pkg-config build), not a program of ours.
    echo "memcheck: $t skipped (runs ${cmd[0]:-nothing}, not a test program)" >&2
    skipped+=("$t")
    continue
  fi
  start=$(date +%s)
  # Children are traced too, so a test that runs the CLI checks the CLI.
  if env "${envs[@]}" valgrind --quiet --error-exitcode=99 --leak-check=full \
      --errors-for-leak-kinds=definite --show-leak-kinds=definite --trace-children=yes \
      --track-origins=yes --suppressions="$supp" \
      --log-file="$log.%p" "${cmd[@]}" >"$log.out" 2>&1 &&
    ! find . -maxdepth 1 -name "$log.[0-9]*" -size +0 | grep -q .; then
    echo "memcheck: $t ok ($(( $(date +%s) - start ))s)" >&2
  else
    echo "memcheck: $t FAILED, see $build/tests/$log.*" >&2
    cat "$log".[0-9]* 2>/dev/null | head -n 60 >&2 || true
    failed+=("$t")
  fi
  # Keep only the reports that say something.
  find . -maxdepth 1 -name "$log.[0-9]*" -empty -delete
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "memcheck: ${#failed[@]} of ${#tests[@]} failed: ${failed[*]}" >&2
  exit 1
fi
echo "memcheck: all $(( ${#tests[@]} - ${#skipped[@]} )) test programs clean${skipped:+ (skipped: ${skipped[*]})}" >&2
