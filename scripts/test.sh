#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust unit/property/closed-loop tests, doc
# tests, then the FMUs built and exercised through fmpy (Python tests in tests/).
# Usage: scripts/test.sh   — installs what it needs: Debian's libclang-dev (bindgen of
# fmi-sys) if missing, and the pinned Python tools of tests/requirements.txt into .venv.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all --check
echo "== cargo clippy -D warnings"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== build the FMUs (cargo xtask fmu)"
cargo xtask fmu >/dev/null
echo "== Rust tests"
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run --workspace --locked --no-fail-fast
else
  cargo test --workspace --locked --no-fail-fast --lib --bins --tests
fi
echo "== doc tests"
cargo test --workspace --locked --doc
echo "== FMUs through fmpy (pytest)"
.venv/bin/python -m pytest
