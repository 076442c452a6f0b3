#!/usr/bin/env bash
# Every benchmark; prints the ratios each one measured side by side in the same run.
source "$(dirname "$0")/bootstrap.sh"
cargo xtask dist >/dev/null   # the loop bench runs the packaged FMUs
log=$(mktemp)
cargo bench --workspace --quiet -- "$@" 2>&1 | tee "$log" | grep -E "time:|RATIO" || true
# FMI 3.0 against FMI 2.0 (the bench needs both C ABIs linked in).
cargo bench --quiet -p tora-ctrl-fmu --features fmi3 --bench fmi3 -- "$@" 2>&1 | tee -a "$log" | grep -E "time:|RATIO" || true
echo
echo "== ratios (same run, $(nproc) cores, $(uname -m))"
grep "^RATIO" "$log" | sed 's/^RATIO /  /'
rm -f "$log"

echo
echo "== work-precision (results/work_precision.csv, results/work_precision.png)"
cargo build --release --quiet -p tora-cosim --bin work-precision
"$VPY" -m tora.tools.work_precision

echo
echo "== native runner: 10^6 closed-loop steps of paper case 1, h = 0.01, one core"
cargo build --release --quiet -p tora-cosim --bin tora-cosim
taskset -c 0 ./target/release/tora-cosim --stop 10000 --step 0.01 2>/dev/null || ./target/release/tora-cosim --stop 10000 --step 0.01

echo
echo "== native runner against 941af5b (the layer before the per-step work): both trees built the same way, run alternately"
"$VPY" -m tora.tools.loop_vs_baseline --base 941af5b

echo
echo "== robustness-map sweep: 10^3 points, 1 vs 2 LocalCluster workers (cluster start included)"
cargo build --release --quiet -p tora-cosim --bin tora-batch
"$VPY" -m tora.tools.sweep_bench

echo
echo "== a sweep's coupling, step and tolerance against a fine reference (README, Robustness maps)"
"$VPY" -m tora.tools.sweep_accuracy --points 40

echo
echo "== the 10^4-point x 300 sweep (examples/grid_10k.toml; goal: under 5 minutes on 2 cores)"
rm -rf results/sweep10k
time "$VPY" -m tora.sweep --grid examples/grid_10k.toml --out results/sweep10k
