#!/usr/bin/env bash
# Build the FMUs and run the paper's two cases in closed loop through them:
# results/case{1,2}.csv and results/case{1,2}.png, final |y - r| printed.
# Only what the demo needs: the FMI 2.0 FMUs for this machine (cargo xtask dist --quick);
# ./scripts/test.sh (or cargo xtask dist) builds every platform and FMI 3.0.
start=$SECONDS
step() { echo; echo "== [$((SECONDS - start)) s] $*"; }
step "tools and the Python venv"
TORA_DEMO=1 source "$(dirname "$0")/bootstrap.sh"
# The demo's builds: the release profile without LTO (scripts/demo-profile.env says why).
set -a; source "$(dirname "$0")/demo-profile.env"; set +a
step "cargo xtask dist --quick (the FMUs for this machine)"
cargo xtask dist --quick
step "the paper's cases through the FMUs"
"$VPY" -m tora.tools.demo
step "done"
