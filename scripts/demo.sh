#!/usr/bin/env bash
# Build the FMUs and run the paper's two cases in closed loop through them:
# results/case{1,2}.csv and results/case{1,2}.png, final |y - r| printed.
source "$(dirname "$0")/bootstrap.sh"
cargo xtask dist
"$VPY" python/demo.py
