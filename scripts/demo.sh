#!/usr/bin/env bash
# The main job: a closed-loop tracking run (gimbaled and fixed camera) with the
# pure-Rust models, printing the scores. Usage: scripts/demo.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo run --release --locked -p uavtrack-models --example closed_loop
