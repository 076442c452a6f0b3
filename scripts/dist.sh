#!/usr/bin/env bash
# Build the FMUs: dist/tora_plant.fmu, dist/tora_ctrl.fmu, dist/tora_loop.ssp.
source "$(dirname "$0")/bootstrap.sh"
cargo xtask dist
