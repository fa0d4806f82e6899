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

studies=${*:-fov buffer camera-kind rejection mpc-weights}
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
    *) echo "unknown study $s" >&2; exit 2 ;;
  esac
done
