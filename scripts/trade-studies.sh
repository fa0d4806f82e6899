#!/usr/bin/env bash
# Regenerates the sweeps behind docs/trade-studies.md: tables and plots in
# docs/trade-studies/<study>/ (runs.csv and PNG plots are committed; logs are not kept).
# Usage: scripts/trade-studies.sh [study...]   (default: all; needs `cargo xtask fmu`)
# Each study is one `uavtrack sweep`; every run goes through the FMUs (FMI 3.0).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -n "${NO_BUILD:-}" ] || cargo build --quiet --locked -p uavtrack --bin uavtrack
UAVTRACK=target/debug/uavtrack
OUT=docs/trade-studies
JOBS=${JOBS:-$(nproc)}
SEEDS="seed=1:5:1"

sweep() {
  local study=$1; shift
  rm -rf "$OUT/$study"
  "$UAVTRACK" sweep "$@" --out "$OUT/$study" --jobs "$JOBS"
  rm -f "$OUT/$study"/plots/*.svg   # PNG is enough for the docs; SVG on request
}

studies=${*:-fov buffer camera-kind rejection mpc-weights noise noise-differences rejection-trigger rejection-weights rejection-weights-ceiling30}
for s in $studies; do
  case $s in
    fov) sweep fov tracking-gimbaled --set duration_s=90 \
           --grid tracker.fov_deg=30:100:10 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    buffer) sweep buffer tracking-gimbaled --set duration_s=90 \
           --grid tracker.buffer_m=0:10:2 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    camera-kind) sweep camera-kind tracking-gimbaled --set duration_s=90 \
           --grid targets.kind=walk,bike,car --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    rejection) sweep rejection tracking-rogue \
           --grid tracker.rejection=on,off --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    mpc-weights) sweep mpc-weights tracking-gimbaled --set duration_s=90 \
           --grid tracker.mpc_weight_scale=0.25,0.5,1,2,4 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    # Issue 13: measurement noise with the tracker's Kalman filter (targets.noise_m sets the
    # targets' noise and the σ the filter assumes) and, for comparison, the same noise with
    # the finite differences (the tracker not told: meas_noise_m stays 0).
    noise) sweep noise tracking-fixed \
           --grid camera=gimbaled,fixed --grid targets.noise_m=0,0.1,0.3,0.5 \
           --set targets.dropout=0.05 --grid "$SEEDS" ;;
    noise-differences) sweep noise-differences tracking-fixed \
           --grid camera=gimbaled,fixed --grid targets.noise_sigma_m=0,0.1,0.3,0.5 \
           --set targets.dropout_prob=0.05 --grid "$SEEDS" ;;
    rejection-trigger) sweep rejection-trigger tracking-rogue \
           --grid tracker.majority_trigger=true,false --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    rejection-weights) sweep rejection-weights tracking-rogue \
           --grid tracker.w_distance=0,1 --grid tracker.w_altitude=0,1 --grid tracker.w_spread=0,0.5 \
           --grid camera=gimbaled,fixed --grid seed=1:3:1 ;;
    rejection-weights-ceiling30) sweep rejection-weights-ceiling30 tracking-gimbaled \
           --set duration_s=90 --set tracker.ceiling_m=30 \
           --grid tracker.w_distance=0,1 --grid tracker.w_altitude=0,1 --grid tracker.w_spread=0,1 \
           --grid camera=gimbaled,fixed --grid seed=1:3:1 ;;
    *) echo "unknown study $s" >&2; exit 2 ;;
  esac
done
