#!/usr/bin/env bash
# The whole test suite: formatting, lints, unit/property/closed-loop tests, doc tests.
# Usage: scripts/test.sh            (run from anywhere; installs nothing it does not need)
set -euo pipefail
cd "$(dirname "$0")/.."

# Tests read the shared data set beside the checkout (../shared/data).
if [ ! -d ../shared/data ]; then
  echo "error: ../shared/data not found beside the checkout ($(pwd)/..)" >&2
  exit 1
fi

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy -D warnings"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== tests"
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run --workspace --locked --no-fail-fast
else
  cargo test --workspace --locked --no-fail-fast --lib --bins --tests
fi
echo "== doc tests"
cargo test --workspace --locked --doc
