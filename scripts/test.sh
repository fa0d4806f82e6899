#!/usr/bin/env bash
# The whole test suite: formatting, lints, Rust unit/property/closed-loop tests, doc
# tests, then the FMUs built and exercised through fmpy (Python tests in tests/), then the
# README's Slurm job array on a single-node Slurm (scripts/slurm-test.sh, as root).
# Usage: scripts/test.sh   — first installs what the tests need (scripts/setup-tests.sh):
# the pinned Python tools of tests/requirements.txt into .venv, and Debian's libclang-dev
# while a dependency still runs bindgen.
# ../shared/data beside the checkout is optional: the tests that read its recordings (not
# redistributable, fixtures/README.md) are skipped without it, and listed at the end.
# UAVTRACK_REQUIRE_SHARED=1 (set by .ci/run) makes them fail instead.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup-tests.sh

# Every skipped test, Rust (uavtrack_fixtures) and pytest (tests/conftest.py), is appended
# here: one line `<test>: <reason>`.
UAVTRACK_SKIP_LOG=$(mktemp)
export UAVTRACK_SKIP_LOG
skip_summary() {
  echo "== skipped"
  if [ ! -s "$UAVTRACK_SKIP_LOG" ]; then
    echo "skipped: nothing"
    return
  fi
  local n shared
  n=$(wc -l < "$UAVTRACK_SKIP_LOG")
  shared=$(grep -c 'needs ../shared/data' "$UAVTRACK_SKIP_LOG" || true)
  echo "skipped: $n tests, $shared of them because they need ../shared/data (not present beside the checkout; fixtures/README.md):"
  sed 's/^/  /' "$UAVTRACK_SKIP_LOG"
}
trap 'rm -f "$UAVTRACK_SKIP_LOG"' EXIT
# Each step's heading with the seconds since the start, so a slow run shows where it went.
section() { echo "== $* (t+${SECONDS} s)"; }

section "cargo fmt --check"
cargo fmt --all --check
section "cargo clippy -D warnings"
cargo clippy --workspace --all-targets --locked -- -D warnings
section "build the published FMUs (cargo xtask fmu)"
cargo xtask fmu >/dev/null
section "FMU compliance check of every built FMU, both versions (fmu-check; docs/fmu-check.md)"
fmu_dir=${CARGO_TARGET_DIR:-target}/fmu
cargo run --quiet --locked -p uavtrack-fmu-check --bin fmu-check -- \
  --junit "$fmu_dir/fmu-check.xml" --out "$fmu_dir/fmu-check-results" \
  "$fmu_dir"/fmi3/*.fmu "$fmu_dir"/fmi2/*.fmu
section "build the FMUs with their test hooks (cargo xtask fmu --test-hooks)"
cargo xtask fmu --test-hooks >/dev/null
section "Rust tests"
if cargo nextest --version >/dev/null 2>&1; then
  cargo nextest run --workspace --locked --no-fail-fast
else
  cargo test --workspace --locked --no-fail-fast --lib --bins --tests
fi
section "doc tests"
cargo test --workspace --locked --doc
section "FMUs through fmpy (pytest)"
rc=0
# -n auto: pytest-xdist, one worker per core (most tests wait on a subprocess or run an FMU
# in-process on one core; tests/conftest.py builds the FMUs once for all workers).
.venv/bin/python -m pytest -rs -n auto || rc=$?
if [ "$rc" -eq 5 ]; then
  echo "error: pytest collected no tests (exit code 5)" >&2
fi
section "the README's Slurm job array on a single-node Slurm (scripts/slurm-test.sh)"
if [ "$(id -u)" -eq 0 ]; then
  slurm_log=$(mktemp)
  # The `uavtrack` the Python tests built (tests/conftest.py, `binaries`): nothing to compile.
  if UAVTRACK_BIN="${CARGO_TARGET_DIR:-target}/debug/uavtrack" bash scripts/slurm-test.sh >"$slurm_log" 2>&1; then
    tail -3 "$slurm_log"
  else
    cat "$slurm_log"
    rc=1
  fi
  rm -f "$slurm_log"
else
  echo "scripts/slurm-test.sh: needs root (it runs slurmctld, slurmd and munged)" >>"$UAVTRACK_SKIP_LOG"
fi
skip_summary
echo "== total ${SECONDS} s"
exit "$rc"
