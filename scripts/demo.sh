#!/usr/bin/env bash
# The main job: builds the FMUs and `uavtrack`, flies tracking-gimbaled, tracking-fixed and
# servo-uncalibrated through the FMUs, writes the logs, scores and plots to target/demo/
# (or --out DIR) and prints the score tables (`cargo xtask demo`, xtask/src/demo.rs).
# Usage: scripts/demo.sh [--out DIR]
# Needs only the Rust toolchain: no apt, no sudo, no Python, no ../shared.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v cargo >/dev/null 2>&1; then
  echo "error: cargo not found; the demo needs the Rust toolchain (https://rustup.rs)" >&2
  exit 1
fi
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
exec cargo xtask demo "$@"
