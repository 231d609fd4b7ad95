#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Distributed sweeps (VG_MPI): the same sweep as one process and under mpirun with 2 and 3 ranks
# gives the same sweep.csv, cases.csv (but for its CPU-time column) and case files byte for
# byte; a job stopped by SIGTERM (what Slurm sends) and resumed with another rank count gives
# them too. Ranks run as root in CI, so the test (not the tool) allows it.
# usage: test_mpi.sh VIBROGAS MPIRUN
set -euo pipefail
vg=$(realpath "$1")
mpirun=$2
srcdir=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
mpi() { "$mpirun" --oversubscribe -x OMP_NUM_THREADS -n "$@"; }
sweep="sweep --engine dsmc --alpha 0.9 --xi 1.0 --deltas 1.0,2.5,3.2 --seeds 2 --t-max 150 --ppc 6 --case-dirs -q"
long="sweep --engine dsmc --alpha 0.9 --xi 1.0 --deltas 1.0,1.5,2.0,2.5,3.0,3.5 --seeds 2 --t-max 400 --t-block 10 --ppc 6 --case-dirs -q"

digest() { # the sweep's outputs that must not depend on the rank count
    (cd "$1" && {
        sha256sum sweep.csv delta_c.json
        cut -d, -f1-17 cases.csv | sha256sum
        find cases -name '*.csv' | LC_ALL=C sort | xargs sha256sum
    })
}
fail=0
check() { # name, dir, reference
    if [ "$(digest "$2")" == "$(digest "$3")" ]; then
        echo "ok: $1"
    else
        echo "FAIL: $1" >&2
        diff <(digest "$3") <(digest "$2") >&2 || true
        fail=1
    fi
}

"$vg" $sweep -o p1 >/dev/null
mpi 2 "$vg" $sweep -o p2 >/dev/null
mpi 3 "$vg" $sweep -o p3 >/dev/null
check "2 ranks give the one-process bytes" p2 p1
check "3 ranks give the one-process bytes" p3 p1

# The atlas, too: its table but for the CPU and wall columns.
atlas="atlas --alpha 0.9 --xi 0.8,1.2 --points 3 --bisect 1 --seeds 1 --t-max 100 --t-block 10 --ppc 5 -q"
"$vg" $atlas -o at1 >/dev/null
mpi 3 "$vg" $atlas -o at3 >/dev/null
if cmp -s <(cut -d, -f1-10 at1/atlas.csv) <(cut -d, -f1-10 at3/atlas.csv); then
    echo "ok: the atlas with 3 ranks gives the one-process table"
else
    echo "FAIL: atlas tables differ" >&2
    fail=1
fi

# vibrogas paper (all series as one job under mpirun): the figure data and the table.
"$vg" paper --quick --time-factor 0.02 --figures "$srcdir/figures" -q -o pa1 >/dev/null 2>&1
mpi 3 "$vg" paper --quick --time-factor 0.02 --figures "$srcdir/figures" -q -o pa3 >/dev/null 2>&1
same=1
for f in pa1/data/*.csv; do cmp -s "$f" "pa3/data/$(basename "$f")" || same=0; done
cmp -s <(cut -d, -f1-12 pa1/table.csv) <(cut -d, -f1-12 pa3/table.csv) || same=0
if [ $same = 1 ]; then
    echo "ok: paper with 3 ranks gives the one-process figure data and table"
else
    echo "FAIL: paper data differ between 1 process and 3 ranks" >&2
    fail=1
fi

# Stopped and resumed: the reference in one process, then 3 ranks stopped by SIGTERM once a
# case has finished, resumed with 2.
"$vg" $long -o ref >/dev/null
"$mpirun" --oversubscribe -x OMP_NUM_THREADS -n 3 "$vg" $long -o stop >/dev/null 2>stop.log &
pid=$!
count() { find stop/cases -name "$1" 2>/dev/null | wc -l; }
for _ in $(seq 1 600); do
    if [ "$(count result.vgck)" -ge 1 ]; then break; fi
    sleep 0.05
done
kill -TERM $pid 2>/dev/null || true
set +e
wait $pid
rc=$?
set -e
done_n=$(count result.vgck)
if [ "$rc" -eq 0 ] && [ "$done_n" -eq 12 ]; then
    echo "note: the job finished before the signal (rc 0); resume then reads everything back"
elif ! grep -q "continue with the same command and --resume" stop.log; then
    echo "FAIL: the stopped job did not say how to continue (rc $rc):" >&2
    cat stop.log >&2
    fail=1
else
    echo "ok: SIGTERM stopped the job (exit $rc, $done_n of 12 cases finished)"
fi
mpi 2 "$vg" $long --resume -o stop >/dev/null
check "stopped with 3 ranks, resumed with 2: the one-process bytes" stop ref

# A rank that dies (SIGKILL to rank 1): the job ends, rank 0 names the case it ran (on the
# SIGTERM with which mpirun ends the job) and so does running.txt, nothing finished is lost,
# and --resume finishes with the one-process bytes.
"$mpirun" --oversubscribe -x OMP_NUM_THREADS -n 3 "$vg" $long -o dead >/dev/null 2>dead.log &
pid=$!
for _ in $(seq 1 600); do
    if [ "$(find dead/cases -name result.vgck 2>/dev/null | wc -l)" -ge 1 ]; then break; fi
    sleep 0.05
done
victim=""
for p in $(pgrep -f "vibrogas $long -o dead" || true); do
    if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then
        victim=$p
    fi
done
[ -n "$victim" ] && kill -KILL "$victim"
set +e
wait $pid
rc=$?
set -e
if [ -n "$victim" ] && [ "$rc" -ne 0 ] && grep -q "^rank 1: Delta = " dead/running.txt &&
    grep -q "stopping: rank 1 runs the case Delta = " dead.log; then
    echo "ok: a dead rank ends the job (exit $rc) naming its case: $(grep -o 'rank 1 runs.*' dead.log)"
elif [ -z "$victim" ]; then
    echo "note: rank 1 was not found (the job finished first?)"
else
    echo "FAIL: a dead rank: exit $rc, running.txt and the job's stderr:" >&2
    cat dead/running.txt dead.log >&2 || true
    fail=1
fi
mpi 2 "$vg" $long --resume -o dead >/dev/null
check "a rank killed, resumed with 2: the one-process bytes" dead ref
exit $fail
