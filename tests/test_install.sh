#!/usr/bin/env bash
# make install's layout: installs into a fresh prefix, then builds examples/theory_minimal.c
# against it with pkg-config only and checks its output against docs/theory.md and docs/stability.md
# (a(0.95) = 1.044729e-02, Delta_c(1.015) exact = 2.9409).
set -euo pipefail
build=$1 src=$2
prefix=$(mktemp -d "$build/tmp-install.XXXXXX")
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
test -x "$prefix/bin/vibrogas"
"$prefix/bin/vibrogas" --version > /dev/null
pc=$(find "$prefix" -name vibrogas.pc | head -n 1)
test -n "$pc"
export PKG_CONFIG_PATH=$(dirname "$pc")
cc -std=c17 "$src/examples/theory_minimal.c" $(pkg-config --cflags --libs --static vibrogas) \
  -o "$prefix/example"
out=$("$prefix/example")
echo "$out"
case "$out" in
  "a(0.95) = 1.044729e-02, Delta_c(1.015) = 2.9409 "*) echo "test_install: 1 passed, 0 failed" ;;
  *) echo "test_install: 0 passed, 1 failed"; exit 1 ;;
esac
