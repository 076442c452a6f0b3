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
# The baseline of docs/mutants.md, one output folder per part (about 3 hours on 2 cores):
# the math crate (src/) with its own tests; the core's instance code with the test
# model's and the FMU crates' tests (the FMUs' inactive and exactly-advanced states, the
# controllers' separate outputs and derivatives are only there); the binding with the
# four FMUs' tests; each model crate with its own.
FMUS=tora-plant-fmu,tora-ctrl-fmu,rtac-plant-fmu,rtac-ctrl-fmu
cargo mutants --no-shuffle -o "$OUT/src" --timeout 60 -p tora-fmu -f 'src/*.rs' -f 'src/controller/*.rs' || true
CORE=crates/fmi/fmu-core/src
for file in $CORE/instance.rs $CORE/instance/{lifecycle,cosim,modex,fmu_state,derivatives,sampling,values,probe,persist,init_derivatives,parts,state_handles}.rs; do
  part=$(basename "$file" .rs)
  cargo mutants --no-shuffle -o "$OUT/core_$part" --timeout 120 -p fmu-core \
    -f "$file" --test-package "fmu-core,testmodel,$FMUS" || true
done
cargo mutants --no-shuffle -o "$OUT/binding" --timeout 120 -p tora-binding --test-package "$FMUS" || true
for model in tora-plant-fmu tora-ctrl-fmu rtac-plant-fmu rtac-ctrl-fmu testmodel; do
  cargo mutants --no-shuffle -o "$OUT/model_$model" --timeout 120 -p "$model" || true
done
echo "results: $OUT/*/mutants.out (caught.txt, missed.txt, unviable.txt, timeout.txt)"
