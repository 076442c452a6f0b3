#!/usr/bin/env bash
# Every test: formatting, clippy, the Rust tests, the FMUs through fmpy (pytest).
source "$(dirname "$0")/bootstrap.sh"
# The win64 binaries are tested under wine (tests/test_win64.py).
apt_need wine wine64 wine
# A one-shot build gains nothing from incremental caches (0.8 GB of disk).
if [ -n "${CI:-}" ]; then export CARGO_INCREMENTAL=0; fi
step() { echo; echo "== $*"; }
step "cargo fmt --check";   cargo fmt --all -- --check
step "cargo clippy";        cargo clippy --workspace --all-targets --all-features --quiet -- -D warnings
step "cargo test";          cargo test --workspace --quiet
step "FMI 3.0 C ABI";     cargo test --quiet -p testmodel --features fmi3 --test fmi3
step "cargo xtask dist";    cargo xtask dist
step "release tools";       cargo build --release --quiet -p tora-fmu -p fmi2-host -p tora-cosim --bin tora-closed-loop --bin fmi2-cycles --bin tora-cosim --bin tora-batch --bin tora-linearize --bin work-precision
step "pytest";              "$VPY" -m pytest -q tests
echo; echo "all tests passed"
