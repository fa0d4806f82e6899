#!/usr/bin/env bash
# Memory benchmark of the analyzer: generates a log of at least SIZE_MB (default 2100, i.e.
# ≥ 2 GB), analyzes it with `uavtrack analyze --json`, and prints the peak RSS (must stay
# below 200 MB) and the throughput in MB/s. The big file is deleted afterwards.
#
#   scripts/bench-analyzer.sh [SIZE_MB]      PROFILE=dev|release (default release), DIR=/tmp
set -euo pipefail
cd "$(dirname "$0")/.."
SIZE_MB=${1:-2100}
PROFILE=${PROFILE:-release}
DIR=${DIR:-${TMPDIR:-/tmp}}
LOG="$DIR/uavtrack-bench-$$.mcap"
trap 'rm -f "$LOG"' EXIT

# No `-p`: the features are unified over the workspace as in every other build, so this
# reuses (and never replaces with other features) the binaries the tests and the demo build.
cargo build -q --locked --profile "$PROFILE" --bin uavtrack --bench gen_bench_log
OUT=${CARGO_TARGET_DIR:-target}/$([ "$PROFILE" = dev ] && echo debug || echo "$PROFILE")
GEN=$(ls -t "$OUT"/deps/gen_bench_log-* | grep -v '\.d$' | head -1)

echo "generating $SIZE_MB MB into $LOG ..."
t0=$(date +%s.%N)
"$GEN" "$LOG" "$SIZE_MB"
t1=$(date +%s.%N)
BYTES=$(stat -c %s "$LOG")
printf 'generated %d bytes in %.1f s\n' "$BYTES" "$(echo "$t1 - $t0" | bc)"

echo "analyzing ..."
TIMEFILE=$(mktemp)
t0=$(date +%s.%N)
/usr/bin/time -v -o "$TIMEFILE" "$OUT/uavtrack" analyze --json "$LOG" > "$DIR/uavtrack-bench-$$.json"
t1=$(date +%s.%N)
RSS_KB=$(awk -F: '/Maximum resident set size/ {gsub(/ /,"",$2); print $2}' "$TIMEFILE")
SECS=$(echo "$t1 - $t0" | bc)
python3 - "$DIR/uavtrack-bench-$$.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["tracking"]
print(f"scored {t['samples']} samples, {len(t['targets'])} targets, mean retention {t['mean_retention']:.4f}, messages {r['messages_read']}")
PY
rm -f "$DIR/uavtrack-bench-$$.json" "$TIMEFILE"
printf 'file %.1f MB, analyze %.1f s, throughput %.1f MB/s, peak RSS %.1f MB\n' \
  "$(echo "$BYTES / 1000000" | bc -l)" "$SECS" "$(echo "$BYTES / 1000000 / $SECS" | bc -l)" \
  "$(echo "$RSS_KB / 1024" | bc -l)"
if [ "$RSS_KB" -ge $((200 * 1024)) ]; then
  echo "FAIL: peak RSS ${RSS_KB} kB ≥ 200 MB" >&2
  exit 1
fi
echo "OK: peak RSS below 200 MB"
