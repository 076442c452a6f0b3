#!/usr/bin/env bash
# Mutation testing (cargo-mutants, pinned): plant a small bug at a time in the code below and
# check that the tests of the normal run catch it. Slow (a build and a test run per mutant),
# so not part of test.sh; docs/mutants.md holds the committed baseline and what it means.
#
#   ./scripts/mutants.sh                      the parts of docs/mutants.md's baseline
#   ./scripts/mutants.sh -f src/plant.rs      one file (any cargo-mutants arguments)
#
# Results go to target/mutants/ (mutants.out/: caught.txt, missed.txt, unviable.txt,
# timeout.txt).
source "$(dirname "$0")/bootstrap.sh"
MUTANTS_VERSION=25.3.1
if [ "$(cargo mutants --version 2>/dev/null)" != "cargo-mutants $MUTANTS_VERSION" ]; then
  echo "installing cargo-mutants $MUTANTS_VERSION" >&2
  cargo install --locked "cargo-mutants@$MUTANTS_VERSION" >/dev/null || die "cargo install cargo-mutants failed"
fi
OUT=target/mutants
mkdir -p "$OUT"
if [ $# -gt 0 ]; then
  exec cargo mutants --no-shuffle -o "$OUT" --timeout 300 "$@"
fi
# The baseline: the controller's math (src/controller) with the tests of its package, and
# the core's sampling with the tests that drive it (the core's and the sampled controller's).
cargo mutants --no-shuffle -o "$OUT/controller" --timeout 300 -p tora-fmu -f 'src/controller/*.rs' || true
cargo mutants --no-shuffle -o "$OUT/sampling" --timeout 300 -p fmu-core -f crates/fmi/fmu-core/src/instance/sampling.rs \
  --test-package fmu-core,tora-ctrl-fmu || true
echo "results: $OUT/*/mutants.out (caught.txt, missed.txt, unviable.txt, timeout.txt)"
