#!/usr/bin/env bash
# Where the time of a multi-thread DSMC step goes (docs/validation-dsmc.md, "Where the rest
# goes"). For N particles (default 1e4) and T threads (default 2): the engine with T threads
# and the ceiling (`--independent free`: T boxes of N/T, one per thread, never meeting),
# alternated REPEAT times, each with `bench_dsmc --profile` (the engine's own clock reads
# around each phase). Per run it prints, per range (engine) or box (ceiling), in
# microseconds per step: phase 1 (collide and stream; median and mean), the wait at the
# barrier (mean), phase 2 (the sort; median and mean), the time between a range's sort and
# its next step (mean: call and parallel-region boundaries), and the emigrants per step.
# For the engine it also replays the measured phase durations through five models of the
# step: "barrier" (the engine as it is: every range waits for the slowest phase 1), "split"
# (a split-phase barrier: a range sorts F = 0.8 of its particles before it waits),
# "steal" (phase 1 balanced within every step, as stealing blocks from a slower range
# would at best give), "uncoupled" (no waiting at all) and "edge" (a range streams its edge
# blocks first, a fraction E = 0.55 of its phase 1, and publishes their emigrants; another
# range sorts once every range's edges are done and starts its next step once every range's
# phase 1 is done), and prints the step time each gives and its gain over "barrier".
# Usage: dsmc_profile.sh [BUILD] (N, T, STEPS, REPEAT, F, E from the environment).
set -euo pipefail
BUILD=${1:-build}
N=${N:-10000}
T=${T:-2}
STEPS=${STEPS:-3000}
REPEAT=${REPEAT:-3}
F=${F:-0.8}
E=${E:-0.55}
bin="$BUILD/bench_dsmc"
if [[ ! -x "$bin" ]]; then
  echo "dsmc_profile.sh: $bin not built" >&2
  exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# uptime: $(uptime)" >&2
# shellcheck source=SCRIPTDIR/../hiccups.sh
source "$(dirname "$0")/../hiccups.sh"
hiccups before

# Summary of one profile CSV; $2 = engine or ceiling.
summarise() {
  awk -F, -v what="$2" -v F="$F" -v E="$E" '
    function qs(a, lo, hi,   i, last, t) {
      if (lo >= hi) return
      last = lo
      for (i = lo + 1; i <= hi; ++i) if (a[i] < a[lo]) { ++last; t = a[last]; a[last] = a[i]; a[i] = t }
      t = a[lo]; a[lo] = a[last]; a[last] = t
      qs(a, lo, last - 1); qs(a, last + 1, hi)
    }
    function median(key, n,   i, a) {
      for (i = 1; i <= n; ++i) a[i] = V[key, i]
      qs(a, 1, n)
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
    }
    NR == 1 { next }
    {
      u = what == "engine" ? $3 : $1          # range (engine) or box (ceiling)
      if (!(u in cnt)) { units[++nu] = u; cnt[u] = 0 }
      k = ++cnt[u]
      p1 = $8 - $7; so = $10 - $9; wt = $9 - $8
      V["p1" u, k] = p1; V["so" u, k] = so
      sp1[u] += p1; sso[u] += so; swt[u] += wt; sem[u] += $6
      if (k > 1) { sgap[u] += $7 - lastend[u]; ngap[u]++ }
      lastend[u] = $10
      if (first == "" || $7 < first) first = $7
      if ($10 > last) last = $10
      # per step, for the models (engine: records of one step are consecutive)
      st = $2; if (!(st in seen)) { seen[st] = 1; steps[++ns] = st }
      P[st, u] = p1; S[st, u] = so
    }
    END {
      for (j = 1; j <= nu; ++j) {
        u = units[j]; n = cnt[u]
        printf "%s %s %s: phase 1 %.1f / %.1f, wait %.2f, sort %.1f / %.1f, between %.2f, emigrants %.1f (us per step; median / mean)\n",
          what, (what == "engine" ? "range" : "box"), u, median("p1" u, n), sp1[u] / n,
          swt[u] / n, median("so" u, n), sso[u] / n, ngap[u] ? sgap[u] / ngap[u] : 0, sem[u] / n
      }
      if (what != "engine" || nu < 2) exit
      for (j = 1; j <= nu; ++j) { Tb[j] = 0; Ts[j] = 0; Tt[j] = 0; Te[j] = 0; busy[j] = 0 }
      for (i = 1; i <= ns; ++i) {
        st = steps[i]; eb = -1e300; es = -1e300; et = -1e300; msum = 0
        for (j = 1; j <= nu; ++j) {
          u = units[j]
          ab[j] = Tb[j] + P[st, u]; if (ab[j] > eb) eb = ab[j]
          as[j] = Ts[j] + P[st, u]; if (as[j] > es) es = as[j]
          at[j] = Tt[j] + P[st, u]; if (at[j] > et) et = at[j]; msum += at[j]
          ae[j] = Te[j] + P[st, u]; ee[j] = Te[j] + E * P[st, u]
          busy[j] += P[st, u] + S[st, u]
        }
        if (msum / nu < et) et = msum / nu
        for (j = 1; j <= nu; ++j) {
          u = units[j]
          Tb[j] = eb + S[st, u]
          x = as[j] + F * S[st, u]; Ts[j] = (x > es ? x : es) + (1 - F) * S[st, u]
          Tt[j] = et + S[st, u]
        }
        for (j = 1; j <= nu; ++j) {
          u = units[j]; x = ae[j]; y = 0
          for (q = 1; q <= nu; ++q) if (q != j) { if (ee[q] > x) x = ee[q]; if (ae[q] > y) y = ae[q] }
          x += S[st, u]; nTe[j] = x > y ? x : y
        }
        for (j = 1; j <= nu; ++j) Te[j] = nTe[j]
      }
      mb = ms = mt = mu = me = 0
      for (j = 1; j <= nu; ++j) {
        if (Tb[j] > mb) mb = Tb[j]; if (Ts[j] > ms) ms = Ts[j]
        if (Tt[j] > mt) mt = Tt[j]; if (busy[j] > mu) mu = busy[j]; if (Te[j] > me) me = Te[j]
      }
      printf "engine: %.1f us per step (wall); models, us per step (gain over barrier): barrier %.1f, split %.1f (%.3f), steal %.1f (%.3f), uncoupled %.1f (%.3f), edge %.1f (%.3f)\n",
        (last - first) / ns, mb / ns, ms / ns, mb / ms, mt / ns, mb / mt, mu / ns, mb / mu, me / ns, mb / me
    }' "$1"
}

args=(--particles "$N" --ppc 20 --steps "$STEPS" --warmup 5 --repeat 1 --clock wall)
for ((k = 0; k < REPEAT; ++k)); do
  e=$("$bin" "${args[@]}" --threads "$T" --profile "$tmp/engine.csv" | cut -d, -f4)
  c=$("$bin" "${args[@]}" --threads "$T" --independent free --profile "$tmp/ceiling.csv" |
    cut -d, -f4)
  echo "run $((k + 1)): engine $e, ceiling $c particle-steps/s ($(awk -v a="$e" -v b="$c" 'BEGIN { printf "%.2f", a / b }') of the ceiling)"
  summarise "$tmp/engine.csv" engine
  summarise "$tmp/ceiling.csv" ceiling
done
hiccups after
