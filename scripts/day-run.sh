#!/usr/bin/env bash
# A day-long run, on demand (not in CI): `uavtrack simulate` of the tracking scenario with
# 16 targets for 1 h and for HOURS (default 24) simulated, release build; prints the peak
# RSS of both (they must agree within 10 %: nothing grows with the run), then
#  - analyzes the long log and prints the analyzer's peak RSS (bounded memory: it streams),
#  - kills a third `simulate` with SIGKILL part-way and shows that the `.partial` it leaves
#    is read by `info --scan` as far as it goes and that no final log was written.
# Logs go to DIR (default target/day-run; a 24 h log is a few GB) and are deleted at the
# end unless KEEP=1.
#
#   scripts/day-run.sh [HOURS]        DIR=…, KEEP=1, KILL_AFTER_S (default 60)
#
# Note: it builds the release FMUs with `cargo xtask fmu --release`, which replaces
# target/fmu (the test suites want `cargo xtask fmu --test-hooks` again afterwards); the
# run itself loads a copy in DIR/fmu.
set -euo pipefail
cd "$(dirname "$0")/.."
HOURS=${1:-24}
DIR=${DIR:-target/day-run}
KILL_AFTER_S=${KILL_AFTER_S:-60}
mkdir -p "$DIR"
[ "${KEEP:-0}" = 1 ] || trap 'rm -f "$DIR"/*.mcap "$DIR"/*.partial' EXIT

cargo build -q --release -p uavtrack --bin uavtrack
cargo xtask fmu --release >/dev/null
rm -rf "$DIR/fmu" && cp -r target/fmu "$DIR/fmu"
BIN=target/release/uavtrack
SETS=(--set targets.count=16 --fmu-dir "$DIR/fmu")

peak_rss() { # peak RSS in MB of the command "$@" (GNU time), its wall time in s
  local tf
  tf=$(mktemp)
  /usr/bin/time -f '%M %e' -o "$tf" "$@" >/dev/null
  awk '{printf "%.1f MB  %.0f s", $1 / 1024, $2}' "$tf"
  rm -f "$tf"
}

echo "== simulate tracking, 16 targets"
for h in 1 "$HOURS"; do
  s=$(python3 -c "print(int($h * 3600))")
  r=$(peak_rss "$BIN" simulate tracking-gimbaled "${SETS[@]}" --set duration_s="$s" --out "$DIR/day-$h.mcap")
  printf '%6s h simulated: peak RSS %s wall, log %s bytes\n' "$h" "$r" "$(stat -c %s "$DIR/day-$h.mcap")"
  echo "$r" >"$DIR/rss-$h.txt"
done
python3 - "$DIR/rss-1.txt" "$DIR/rss-$HOURS.txt" <<'PY'
import sys
a, b = (float(open(p).read().split()[0]) for p in sys.argv[1:3])
print(f"peak RSS {a:.1f} MB at 1 h, {b:.1f} MB at the end: {100 * (b - a) / a:+.1f} %")
sys.exit(0 if abs(b - a) <= 0.1 * a else 1)
PY

echo "== analyze the long log (streams: bounded memory)"
r=$(peak_rss "$BIN" analyze --json "$DIR/day-$HOURS.mcap")
echo "analyze: peak RSS $r wall"
r=$(peak_rss "$BIN" info "$DIR/day-1.mcap")
echo "info of the 1 h log: peak RSS $r wall"

echo "== SIGKILL a simulate after ${KILL_AFTER_S} s"
KILLED="$DIR/killed.mcap"
rm -f "$KILLED" "$KILLED.partial"
"$BIN" simulate tracking-gimbaled "${SETS[@]}" --set duration_s=86400 --out "$KILLED" >/dev/null 2>&1 &
PID=$!
sleep "$KILL_AFTER_S"
kill -KILL "$PID"
wait "$PID" 2>/dev/null || true
ls -l "$DIR" | grep killed || true
if [ -e "$KILLED" ]; then
  echo "FAIL: a final log exists after SIGKILL" >&2
  exit 1
fi
echo "no final log; the partial: $(stat -c %s "$KILLED.partial") bytes"
"$BIN" info --scan "$KILLED.partial" | head -40
echo "OK"
