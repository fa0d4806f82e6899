#!/usr/bin/env bash
# On demand, not part of scripts/test.sh or CI (it takes ~15 min on 2 cores: three targets
# built twice in the optimized profile; CI's budget is 20 min and the suite already uses
# most of it; docs/platforms.md): the FMUs for x86_64 Linux, x86_64 Windows and aarch64
# Linux in one archive per FMU and FMI version, then the closed loops on each platform —
# the Windows build of fmu-master under Wine against the Windows DLLs, the aarch64 build
# under qemu-user against the aarch64 .so files, the x86_64 build natively — compared
# value by value (scripts/cross/compare_csv.py), and fmu-check, fmpy validate and the FMU
# probes on the multi-platform archives (on this machine's binary).
# Usage: scripts/cross-test.sh      — installs what it needs (scripts/setup-cross.sh).
# Output: target/cross-test/ (archives, tables, summary.txt).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup-tests.sh
source scripts/setup-cross.sh

tdir=${CARGO_TARGET_DIR:-target}
out=$tdir/cross-test
rm -rf "$out"
mkdir -p "$out/runs" "$out/win"
summary=$out/summary.txt
: > "$summary"
say() { echo "$*" | tee -a "$summary"; }

echo "== FMUs for every platform (cargo xtask fmu --platforms linux,windows,linux-arm)"
cargo xtask fmu --platforms linux,windows,linux-arm --out "$out/fmu" | tee -a "$summary"
echo "== the same with the test hooks, for the probes"
cargo xtask fmu --platforms linux,windows,linux-arm --test-hooks --out "$out/fmu-hooks" >/dev/null

echo "== fmu-master for each platform (profile dist)"
cargo build --locked --quiet --profile dist -p uavtrack --bin fmu-master \
  --target x86_64-unknown-linux-gnu --target x86_64-pc-windows-gnu --target aarch64-unknown-linux-gnu
linux_master=$tdir/x86_64-unknown-linux-gnu/dist/fmu-master
arm_master=$tdir/aarch64-unknown-linux-gnu/dist/fmu-master
cp "$tdir/x86_64-pc-windows-gnu/dist/fmu-master.exe" "$out/win/"
# The test-only ProcessPrng stand-in Wine 8.0 lacks, next to the program (never in an FMU).
x86_64-w64-mingw32-gcc-posix -O2 -shared -o "$out/win/bcryptprimitives.dll" \
  scripts/cross/prng_shim.c -ladvapi32
export WINEPREFIX=$PWD/$out/wineprefix
"$WINE" wineboot --init >/dev/null 2>&1 || true

# Tolerances for values that are not bit-identical: see docs/platforms.md (different libm).
tol="--tol-abs 1e-10 --tol-rel 1e-9"
failed=0
for scenario in tracking-gimbaled tracking-fixed servo-uncalibrated; do
  for fmi in 3 2; do
    base=$out/runs/$scenario-fmi$fmi
    "$linux_master" run "$scenario" --fmi $fmi --fmu-dir "$out/fmu" --csv "$base-linux.csv" >/dev/null
    (cd "$out/win" && "$WINE" fmu-master.exe run "$scenario" --fmi $fmi --fmu-dir ../fmu \
      --csv "../runs/$scenario-fmi$fmi-windows.csv" >/dev/null)
    line=$(python3 scripts/cross/compare_csv.py "$base-linux.csv" "$base-windows.csv" $tol) || failed=1
    say "$scenario FMI $fmi.0  x86_64-windows (Wine) vs x86_64-linux: $line"
    if [ $fmi = 3 ]; then  # FMI 2.0 defines no aarch64 folder
      qemu-aarch64 -L /usr/aarch64-linux-gnu "$arm_master" run "$scenario" --fmi 3 \
        --fmu-dir "$out/fmu" --csv "$base-arm.csv" >/dev/null
      line=$(python3 scripts/cross/compare_csv.py "$base-linux.csv" "$base-arm.csv" $tol) || failed=1
      say "$scenario FMI 3.0  aarch64-linux (qemu-user) vs x86_64-linux: $line"
    fi
  done
done

echo "== fmu-check of the multi-platform archives"
n_fmus=$(ls "$out"/fmu/fmi3/*.fmu "$out"/fmu/fmi2/*.fmu | wc -l)
cargo run --quiet --locked -p uavtrack-fmu-check --bin fmu-check -- --out "$out/fmu-check" \
  "$out"/fmu/fmi3/*.fmu "$out"/fmu/fmi2/*.fmu > "$out/fmu-check.txt" || failed=1
say "fmu-check of the $n_fmus multi-platform archives: $(grep -c '=> ok' "$out/fmu-check.txt") ok;" \
  "checks: $(grep -c '^  PASS' "$out/fmu-check.txt") PASS, $(grep -c '^  WARN' "$out/fmu-check.txt") WARN," \
  "$(grep -c '^  FAIL' "$out/fmu-check.txt") FAIL, $(grep -c '^  SKIP' "$out/fmu-check.txt") SKIP ($out/fmu-check.txt)"
echo "== fmpy validate and the FMU probes on the multi-platform archives (with test hooks)"
rc=0
UAVTRACK_FMU_DIR=$PWD/$out/fmu-hooks .venv/bin/python -m pytest -q -rs --junitxml "$out/pytest.xml" \
  tests/fmu/test_validate.py tests/fmu/probe_fmus.py || rc=$?
[ $rc = 0 ] || failed=1
tests=$(grep -o 'tests="[0-9]*"' "$out/pytest.xml" | head -1 | tr -dc 0-9)
skipped=$(grep -o 'skipped="[0-9]*"' "$out/pytest.xml" | head -1 | tr -dc 0-9)
say "pytest tests/fmu/test_validate.py tests/fmu/probe_fmus.py on the archives (test hooks):" \
  "$tests tests, $skipped skipped, exit code $rc"
echo "== summary ($summary)"
cat "$summary"
[ $failed = 0 ] && echo "cross-test: passed" || echo "cross-test: FAILED"
exit $failed
