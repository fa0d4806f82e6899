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
# While a non-test dependency still runs bindgen, the build needs libclang: say so up front
# rather than deep in a build script's output (nothing is installed here).
if cargo tree --workspace --locked -e normal,build -i bindgen --prefix none 2>/dev/null | grep -q . &&
  ! missing=$(scripts/find-libclang.sh 2>&1 >/dev/null); then
  echo "error: this build still runs bindgen, which needs libclang ($missing):" \
    "install Debian's libclang-dev (scripts/setup-tests.sh does)" >&2
  exit 1
fi
exec cargo xtask demo "$@"
