#!/usr/bin/env bash
# Regenerates the sample flight logs in logs/ (or in the directory given) from the list in
# logs/logs.txt, with `uavtrack simulate` and the FMUs of `cargo xtask fmu --test-hooks`:
# the build the test suite has in target/fmu when cli/tests/record_logs.rs compares (the
# logs' metadata lists every parameter of every FMU, the test-only ones included).
# Usage: scripts/make-logs.sh [OUT_DIR]
# The logs are deterministic: cli/tests/record_logs.rs regenerates them into a
# temporary directory and compares the bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-logs}"
mkdir -p "$out"
cargo xtask fmu --test-hooks >/dev/null
cargo build --quiet --bin uavtrack
while read -r file scenario args; do
  case "$file" in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086  # the arguments are words of the list
  target/debug/uavtrack simulate "$scenario" --out "$out/$file" $args
done < logs/logs.txt
