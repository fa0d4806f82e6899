#!/usr/bin/env bash
# The benchmark harness (docs/performance.md): in one run, uavtrack's figures and the Python
# baselines a user would write instead, on the same problems, into target/bench/bench.json.
#
#   scripts/bench.sh             full run, release builds (~10 min on 2 cores after the build)
#   scripts/bench.sh --smoke     tiny sizes, dev profile, no timing worth reading: proves the
#                                harness runs and bench.json gets every key (tests/bench)
#   scripts/bench.sh --sweep     the full run plus the cost sweep of docs/performance.md
#                                (simulate over targets, particles, horizon) into
#                                target/bench/sweep.csv; each point is the median wall
#                                time of SWEEP_REPS runs (default 3)
#
# What it runs:
#   1. criterion benchmarks of uavtrack-models (cargo bench), read back from
#      target/criterion/<id>/new/estimates.json: predict_10_targets_25_steps/200,
#      tracker_step/10_targets/200, mpc_constrained_warm_next_step,
#      mpc_constrained_cold_json_case, mpc_unconstrained, and the opt-in f32 particle kernel's
#      predict_10_targets_25_steps_f32/200 and tracker_step_f32/10_targets/200;
#   2. numpy closed-form particle prediction, f64 and f32, same 10 × 200 × 25 problem
#      (scripts/bench/bench_numpy_pf.py);
#   3. DAQP called directly on the identical condensed QPs, exported by
#      `cargo run -p uavtrack-models --example export_qp`, answers compared
#      (scripts/bench/bench_daqp.py);
#   4. the 60 s, 10-target tracking run (tracking-gimbaled) through the FMUs: `fmu-master
#      run` against the fmpy master of the tests on the same resolved scenario, the two
#      CSVs compared bit for bit (scripts/bench/bench_fmpy.py);
#   5. `uavtrack simulate` 300 s, 10 targets: real-time factor;
#   6. analyzer throughput (scripts/bench-analyzer.sh, a generated log of BENCH_LOG_MB,
#      default 1000 MB).
# The Python tools are pinned in scripts/bench/requirements.txt and installed into .venv
# here (the one step that downloads); nothing else is fetched.
#
# Environment: FMU_DIR (smoke: the FMUs to use, default target/fmu; full: built here into
# target/bench/fmu by `cargo xtask fmu --release --out`), BENCH_LOG_MB.
set -euo pipefail
cd "$(dirname "$0")/.."

MODE=full
case "${1:-}" in
  "") ;;
  --smoke) MODE=smoke ;;
  --sweep) MODE=sweep ;;
  *) echo "usage: scripts/bench.sh [--smoke | --sweep]" >&2; exit 2 ;;
esac

TARGET=${CARGO_TARGET_DIR:-target}
OUT=$TARGET/bench
mkdir -p "$OUT"
export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"

# Python: the tests' .venv plus the bench tools (--smoke, run by the tests, installs nothing:
# tests/requirements.txt has the same pins and scripts/setup-tests.sh installed them).
if [ "$MODE" != smoke ] && [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
if [ "$MODE" != smoke ] && ! cmp -s scripts/bench/requirements.txt .venv/bench-requirements.installed; then
  echo "== Python bench tools into .venv (scripts/bench/requirements.txt)"
  .venv/bin/python -m pip install -q --disable-pip-version-check -r scripts/bench/requirements.txt
  cp scripts/bench/requirements.txt .venv/bench-requirements.installed
fi
PY=.venv/bin/python

if [ "$MODE" = smoke ]; then
  PROFILE=dev BIN=$TARGET/debug
  FMU_DIR=${FMU_DIR:-target/fmu}
  CRIT_ARGS=(--warm-up-time 0.01 --measurement-time 0.05 --sample-size 10)
  COSIM_S=1 SIM_S=2 TARGETS=2 PF_REPEATS=3 QP_REPEATS=3 LOG_MB=${BENCH_LOG_MB:-3}
else
  PROFILE=release BIN=$TARGET/release
  FMU_DIR=$OUT/fmu
  CRIT_ARGS=()
  COSIM_S=60 SIM_S=300 TARGETS=10 PF_REPEATS=300 QP_REPEATS=3000 LOG_MB=${BENCH_LOG_MB:-1000}
fi
profile_flag=(--profile "$PROFILE")

# --smoke (run by the Python tests) builds the binaries with the feature resolution of
# `cargo nextest run --workspace` (`--workspace --bins --tests`: dev-dependencies
# included), so after the Rust tests it compiles nothing; `--bin uavtrack --bin fmu-master`
# alone resolves four dependencies (zip, getrandom, syn 2 and syn 3) differently and rebuilt ~50 crates
# in CI. The example and the benches below resolve as the tests do already.
echo "== building ($PROFILE)"
if [ "$MODE" != smoke ]; then
  cargo xtask fmu --release --out "$FMU_DIR" >/dev/null
  cargo build -q --locked "${profile_flag[@]}" --bin uavtrack --bin fmu-master
else
  cargo build -q --locked "${profile_flag[@]}" --workspace --bins --tests
fi
cargo build -q --locked "${profile_flag[@]}" --example export_qp

echo "== criterion benchmarks (uavtrack-models)"
FILTER='^(predict_10_targets_25_steps(_f32)?/200|tracker_step(_f32)?/10_targets/200|mpc_constrained_warm_next_step|mpc_constrained_cold_json_case|mpc_unconstrained)$'
for id in predict_10_targets_25_steps/200 predict_10_targets_25_steps_f32/200 tracker_step/10_targets/200 \
  tracker_step_f32/10_targets/200 mpc_constrained_warm_next_step mpc_constrained_cold_json_case mpc_unconstrained; do
  rm -rf "$TARGET/criterion/$id/new"
done
cargo bench -q --locked "${profile_flag[@]}" --bench particles --bench tracker --bench mpc -- "$FILTER" "${CRIT_ARGS[@]}" \
  > "$OUT/criterion.txt" 2>&1 || { cat "$OUT/criterion.txt" >&2; exit 1; }
grep -E '^[a-z_/0-9]+ +time:|^[a-z_/0-9]+$|^ +time:' "$OUT/criterion.txt" || true

echo "== numpy particle prediction"
"$PY" scripts/bench/bench_numpy_pf.py --repeats "$PF_REPEATS" > "$OUT/numpy_pf.json"
cat "$OUT/numpy_pf.json"

echo "== DAQP on the same condensed QP"
"$BIN/examples/export_qp" "$OUT/qp.json"
"$PY" scripts/bench/bench_daqp.py "$OUT/qp.json" --repeats "$QP_REPEATS" > "$OUT/daqp.json"
cat "$OUT/daqp.json"

echo "== co-simulation: fmu-master and the fmpy master, ${COSIM_S} s, ${TARGETS} targets"
SETS=(--set "duration_s=$COSIM_S" --set "targets.count=$TARGETS")
"$BIN/fmu-master" show tracking-gimbaled "${SETS[@]}" > "$OUT/cosim.toml"
t0=$(date +%s.%N)
"$BIN/fmu-master" run "$OUT/cosim.toml" --fmu-dir "$FMU_DIR" --csv "$OUT/cosim-rust.csv" >/dev/null
t1=$(date +%s.%N)
COSIM=$(echo "$t1 - $t0" | bc -l)
echo "fmu-master: $COSIM s"
"$PY" scripts/bench/bench_fmpy.py "$OUT/cosim.toml" --fmu-dir "$FMU_DIR" \
  --out "$OUT/cosim-fmpy.csv" --rust "$OUT/cosim-rust.csv" > "$OUT/fmpy.json"
cat "$OUT/fmpy.json"
rm -f "$OUT/cosim-rust.csv" "$OUT/cosim-fmpy.csv"

echo "== uavtrack simulate ${SIM_S} s, ${TARGETS} targets"
t0=$(date +%s.%N)
"$BIN/uavtrack" simulate tracking-gimbaled --set "duration_s=$SIM_S" --set "targets.count=$TARGETS" \
  --fmu-dir "$FMU_DIR" --out "$OUT/simulate.mcap" >/dev/null 2>&1
t1=$(date +%s.%N)
SIM=$(echo "$t1 - $t0" | bc -l)
rm -f "$OUT/simulate.mcap"
echo "simulate: $SIM s"

echo "== analyzer throughput (${LOG_MB} MB log)"
PROFILE=$PROFILE scripts/bench-analyzer.sh "$LOG_MB" > "$OUT/analyzer.txt" 2>&1 \
  || { cat "$OUT/analyzer.txt" >&2; exit 1; }
tail -2 "$OUT/analyzer.txt"
MBS=$(sed -n 's/.*throughput \([0-9.]*\) MB\/s.*/\1/p' "$OUT/analyzer.txt")

if [ "$MODE" = sweep ]; then
  echo "== cost sweep: uavtrack simulate 60 s over targets, particles, horizon"
  echo "targets,n_particles,horizon_steps,wall_s,rtf" > "$OUT/sweep.csv"
  for point in 1,200,25 5,200,25 10,200,25 16,200,25 10,100,25 10,500,25 10,1000,25 \
               10,200,10 10,200,15 10,200,40; do
    IFS=, read -r nt np k <<< "$point"
    walls=()
    for _ in $(seq "${SWEEP_REPS:-3}"); do
      t0=$(date +%s.%N)
      "$BIN/uavtrack" simulate tracking-gimbaled --set duration_s=60 --set "targets.count=$nt" \
        --set "tracker.n_particles=$np" --set "tracker.horizon_steps=$k" \
        --fmu-dir "$FMU_DIR" --out "$OUT/sweep.mcap" >/dev/null 2>&1
      t1=$(date +%s.%N)
      walls+=("$(echo "$t1 - $t0" | bc -l)")
    done
    # The median of the repetitions (a shared machine: single runs are noisy).
    w=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
    printf '%s,%s,%s,%.3f,%.1f\n' "$nt" "$np" "$k" "$w" "$(echo "60 / $w" | bc -l)" | tee -a "$OUT/sweep.csv"
  done
  rm -f "$OUT/sweep.mcap"
fi

"$PY" scripts/bench/collect.py --mode "$MODE" --out "$OUT/bench.json" \
  --cosim-s "$COSIM" --simulate-s "$SIM" --simulate-duration "$SIM_S" --analyze-mb-s "$MBS" \
  --parts "$OUT/numpy_pf.json" "$OUT/daqp.json" "$OUT/fmpy.json"
