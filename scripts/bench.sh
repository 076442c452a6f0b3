#!/usr/bin/env bash
# Every benchmark; prints the ratios each one measured side by side in the same run.
source "$(dirname "$0")/bootstrap.sh"
cargo xtask dist >/dev/null   # the loop bench runs the packaged FMUs
log=$(mktemp)
cargo bench --workspace --quiet -- "$@" 2>&1 | tee "$log" | grep -E "time:|RATIO" || true
echo
echo "== ratios (same run, $(nproc) cores, $(uname -m))"
grep "^RATIO" "$log" | sed 's/^RATIO /  /'
rm -f "$log"
