#!/usr/bin/env bash
# The main job: builds the FMUs and `uavtrack`, flies tracking-gimbaled, tracking-fixed and
# servo-uncalibrated through the FMUs, writes the logs, scores and plots to target/demo/
# (or --out DIR) and prints the score tables (`cargo xtask demo`, xtask/src/demo.rs).
# Usage: scripts/demo.sh [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo xtask demo "$@"
