#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Byte identity of seeded runs: small seeded runs of each engine (fields, series, XYZ frames,
# checkpoints) and of a DSMC and an MD sweep with case directories must give exactly the bytes
# recorded in tests/data/identity.sha256. A refactoring of the run loop, the engines' interface
# or the sweep's case loop must not change any output of a seeded run (docs/architecture.md).
# Left out of the digest: run.json (provenance: time, host, build), the cpu_seconds column of
# cases.csv, a sweep case's result.vgck (it holds the same result record with its CPU time;
# cases.csv has the rest of it) and the 64-byte checkpoint header (it names the library version and git commit;
# the payload after it is compared, the header's payload CRC with it).
#
# usage: test_identity.sh VIBROGAS EXPECTED        compare
#        test_identity.sh VIBROGAS EXPECTED --write record the digests (after a deliberate change)
set -euo pipefail
vg=$(realpath "$1")
expected=$(realpath -m "$2")
mode=${3:-check}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/runs"
cd "$tmp/runs"
export OMP_NUM_THREADS=2

"$vg" dsmc --alpha 0.9 --xi 1.0 --delta 1.5 --time 30 --seed 7 --checkpoint-every 10 -q -o dsmc
"$vg" dsmc --alpha 0.8 --lx 6 --ly 4 --wall thermal --init refstate --steps 120 --grid 6:4 \
    --seed 3 -q -o dsmc_thermal
"$vg" md --alpha 0.9 --nu 0.02 --lx 60 --delta 1 --time 300 --seed 5 --checkpoint-every 100 \
    --dump-every 100 -q -o md
"$vg" md --alpha 0.95 --nu 0.03 --lx 40 --delta 0.5 --wall thermal --time 200 --seed 9 -q -o md_thermal
"$vg" dsmc --alpha 0.9 --xi 1.0 --delta 2.0 --time 10 --seed 8 --init-from dsmc -q -o dsmc_from
"$vg" dsmc --alpha 0.9 --lx 6 --ly 6 --time 10 --seed 8 --init-from md -q -o dsmc_from_md
# The hot start from the MD state sub-steps (up to 4 per step); with plain steps it gives the
# bytes it gave before sub-steps were the default.
"$vg" dsmc --alpha 0.9 --lx 6 --ly 6 --time 10 --seed 8 --init-from md --no-dt-follow -q \
    -o dsmc_from_md_plain
"$vg" md --alpha 0.9 --nu 0.02 --lx 60 --delta 0.5 --time 50 --seed 6 --init-from md -q -o md_from
"$vg" sweep --engine dsmc --alpha 0.9 --xi 1.0 --deltas 1.0,2.5 --seeds 2 --t-max 150 --ppc 6 \
    --case-dirs -q -o sweep_dsmc >/dev/null
"$vg" sweep --engine md --alpha 0.9 --xi 1.0 --nu 0.02 --deltas 1.0,2.0 --t-max 150 --case-dirs \
    -q -o sweep_md >/dev/null

digest() {
    find . -type f | LC_ALL=C sort | while read -r f; do
        case "$f" in
        */run.json | */result.vgck) continue ;;
        *.vgck) h=$(tail -c +65 "$f" | sha256sum) ;;
        */cases.csv) h=$(cut -d, -f1-17 "$f" | sha256sum) ;;
        *) h=$(sha256sum <"$f") ;;
        esac
        echo "${h%% *}  $f"
    done
}

got=$tmp/got.sha256
digest >"$got"
if [ "$mode" = --write ]; then
    cp "$got" "$expected"
    echo "recorded $(wc -l <"$expected") digests in $expected"
    exit 0
fi
if diff -u "$expected" "$got"; then
    echo "identity: $(wc -l <"$expected") files byte-identical to the recorded runs"
    exit 0
fi
echo "identity: outputs of seeded runs differ from tests/data/identity.sha256 (lines above)" >&2
exit 1
