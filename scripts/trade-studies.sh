#!/usr/bin/env bash
# Regenerates the sweeps behind docs/trade-studies.md: tables and plots in
# docs/trade-studies/<study>/ (runs.csv and PNG plots are committed; logs are not kept).
# Usage: scripts/trade-studies.sh [study...]   (default: all; needs `cargo xtask fmu`)
# Each study is one `uavtrack sweep`; every run goes through the FMUs (FMI 3.0), in the
# built-ins' world (rigid-body multirotor, light Dryden turbulence) unless a study says
# otherwise; `mode=paper` is the tracking paper's configuration (scenario key `mode`).
# Sized for a small machine: 3 seeds, coarse grids, 25-120 s runs (~20 min on 2 busy cores).
#
# Recorded targets: the DUT roundabout and the GeoLife walk come from ../shared/data/targets
# (not redistributable; the studies that need them are skipped with a note when it is
# absent); the bike and car tracks from fixtures/targets. The groups are built by
# scripts/make-recorded-group.py into target/recorded-groups/ (not committed).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -n "${NO_BUILD:-}" ] || cargo build --quiet --locked -p uavtrack --bin uavtrack
UAVTRACK=target/debug/uavtrack
OUT=docs/trade-studies
JOBS=${JOBS:-$(nproc)}
SEEDS="seed=1:3:1"
SHARED=../shared/data/targets
GROUP_DIR=target/recorded-groups
DUT_WALKERS=12,13,14,15,16,24,25,26,29,30,31,32,33,34,35,36   # the 16 longest-present walkers
DUT_CARS=1000,1001,1002,1003                                 # every car of the clip

sweep() {
  local study=$1; shift
  rm -rf "${OUT:?}/$study"
  "$UAVTRACK" sweep "$@" --out "$OUT/$study" --jobs "$JOBS"
  rm -f "$OUT/$study"/plots/*.svg   # PNG is enough for the docs; SVG on request
}

need_shared() {
  if [ ! -f "$SHARED/$1" ]; then
    echo "skipping $2: needs $SHARED/$1 (../shared/data beside the checkout)" >&2
    return 1
  fi
}

# Five members of 60 s each (docs/trade-studies.md "Recorded groups").
group() {
  mkdir -p "$GROUP_DIR"
  case $1 in
    walk) python3 scripts/make-recorded-group.py "$SHARED/gps_walk_geolife010.csv" "$GROUP_DIR/walk.csv" \
            --count 5 --duration 60 --radius 15 --min-speed 0.5 --max-gap 2.5 --min-shift 15 ;;
    bike) python3 scripts/make-recorded-group.py fixtures/targets/gps_bike_fit_edge810.csv "$GROUP_DIR/bike.csv" \
            --count 5 --duration 60 --radius 20 --min-speed 2 --speed-tolerance 0.1 ;;
    car) python3 scripts/make-recorded-group.py fixtures/targets/gps_car_bus304_limerick.csv "$GROUP_DIR/car.csv" \
            --count 5 --duration 60 --radius 20 --min-speed 3 --speed-tolerance 0.1 ;;
  esac
}

csv() { echo "--set targets.source=csv --set targets.path=$PWD/$1"; }

studies=${*:-fov buffer camera-kind rejection mpc-weights noise noise-differences rejection-trigger rejection-trigger-kinds rejection-weights rejection-weights-ceiling30 recorded-dut-walk recorded-dut-car recorded-group-walk recorded-group-bike recorded-group-car fov-dut-walk fov-group-walk}
for s in $studies; do
  case $s in
    # Synthetic targets (the paper's motion model), kept for comparison with the recorded ones.
    fov) sweep fov tracking-gimbaled --set duration_s=90 \
           --grid tracker.fov_deg=30:90:20 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    buffer) sweep buffer tracking-gimbaled --set duration_s=90 \
           --grid tracker.buffer_m=0:8:2 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    camera-kind) sweep camera-kind tracking-gimbaled --set duration_s=90 \
           --grid targets.kind=walk,bike,car --grid mode=project,paper --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    rejection) sweep rejection tracking-rogue \
           --grid tracker.rejection=on,off --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    mpc-weights) sweep mpc-weights tracking-gimbaled --set duration_s=90 \
           --grid tracker.mpc_weight_scale=0.25,1,4 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    # Measurement noise with the tracker's Kalman filter (targets.noise_m sets the targets'
    # noise and the σ the filter assumes; the fixed camera's noise margin follows it) and,
    # for comparison, the same noise with the finite differences (meas_noise_m stays 0).
    noise) sweep noise tracking-fixed \
           --grid camera=gimbaled,fixed --grid targets.noise_m=0,0.1,0.3,0.5 \
           --set targets.dropout=0.05 --grid "$SEEDS" ;;
    noise-differences) sweep noise-differences tracking-fixed \
           --grid camera=gimbaled,fixed --grid targets.noise_sigma_m=0,0.1,0.3,0.5 \
           --set targets.dropout_prob=0.05 --grid "$SEEDS" ;;
    rejection-trigger) sweep rejection-trigger tracking-rogue \
           --grid tracker.majority_trigger=true,false --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    # The majority trigger's ż_max with fast targets (1000 m/s: never fires, = trigger off).
    rejection-trigger-kinds) sweep rejection-trigger-kinds tracking-gimbaled --set duration_s=90 \
           --grid targets.kind=walk,bike,car --grid tracker.climb_rate_max_m_s=4,8,1000 --grid "$SEEDS" ;;
    rejection-weights) sweep rejection-weights tracking-rogue \
           --grid tracker.w_distance=0,1 --grid tracker.w_altitude=0,1 --grid tracker.w_spread=0,0.5 \
           --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    rejection-weights-ceiling30) sweep rejection-weights-ceiling30 tracking-gimbaled \
           --set duration_s=90 --set tracker.ceiling_m=30 \
           --grid tracker.w_distance=0,1 --grid tracker.w_altitude=0,1 --grid tracker.w_spread=0,1 \
           --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    # Recorded targets: camera kind x the paper's mode.
    recorded-dut-walk) need_shared dut_roundabout_07_peds_cars.csv "$s" || continue
         # shellcheck disable=SC2046
         sweep "$s" tracking-gimbaled --set duration_s=25 $(csv "$SHARED/dut_roundabout_07_peds_cars.csv") \
           --set targets.ids=$DUT_WALKERS --set targets.count=16 \
           --grid mode=project,paper --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    recorded-dut-car) need_shared dut_roundabout_07_peds_cars.csv "$s" || continue
         # shellcheck disable=SC2046
         sweep "$s" tracking-gimbaled --set duration_s=25 $(csv "$SHARED/dut_roundabout_07_peds_cars.csv") \
           --set targets.ids=$DUT_CARS --set targets.count=4 \
           --grid mode=project,paper --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    recorded-group-walk|recorded-group-bike|recorded-group-car)
         kind=${s#recorded-group-}
         [ "$kind" != walk ] || need_shared gps_walk_geolife010.csv "$s" || continue
         group "$kind"
         # shellcheck disable=SC2046
         sweep "$s" tracking-gimbaled --set duration_s=60 $(csv "$GROUP_DIR/$kind.csv") --set targets.count=5 \
           --grid mode=project,paper --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    # Recorded walkers: field of view.
    fov-dut-walk) need_shared dut_roundabout_07_peds_cars.csv "$s" || continue
         # shellcheck disable=SC2046
         sweep "$s" tracking-gimbaled --set duration_s=25 $(csv "$SHARED/dut_roundabout_07_peds_cars.csv") \
           --set targets.ids=$DUT_WALKERS --set targets.count=16 \
           --grid tracker.fov_deg=40,60,80 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    fov-group-walk) need_shared gps_walk_geolife010.csv "$s" || continue
         group walk
         # shellcheck disable=SC2046
         sweep "$s" tracking-gimbaled --set duration_s=60 $(csv "$GROUP_DIR/walk.csv") --set targets.count=5 \
           --grid tracker.fov_deg=40,60,80 --grid camera=gimbaled,fixed --grid "$SEEDS" ;;
    *) echo "unknown study $s" >&2; exit 2 ;;
  esac
done
