# shellcheck shell=bash
# Shell function for the benchmark sets (sourced, not run: bench/run-all.sh runs only
# bench/sets/*.sh). `hiccups LABEL` prints to stderr, one line per CPU prefixed with
# "# hiccups LABEL: ", how much of CPUs 0 and 1 the machine itself takes now (timer
# interrupts and the like; the "alone" part is what a barrier between two threads on them
# pays): bench_hiccups for one second, from $BUILD. Nothing where it is not built or CPU 1
# cannot be used (docs/validation-dsmc.md, "What the VM takes of each vCPU").
hiccups() {
  if [[ -x "$BUILD/bench_hiccups" ]] && taskset -c 1 true 2>/dev/null; then
    "$BUILD/bench_hiccups" --cpus 0,1 --seconds 1 --header | sed "s/^/# hiccups $1: /" >&2
  fi
}
