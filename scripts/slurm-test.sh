#!/usr/bin/env bash
# Sweeps on a real Slurm, on demand: brings up a single-node Slurm (Debian's slurm-wlm and
# munge, installed here if missing; needs root) configured in a temporary directory, runs
# the job-array script of README.md ("With a Slurm job array") through `sbatch`, merges the
# shard tables and checks the merge is byte-identical to the same sweep on one machine,
# then cancels one shard of a second array while it runs (`scancel`; the shard is held
# running by a wrapper, see below), shows that `uavtrack merge` names the missing runs,
# reruns that shard and shows the table complete.
#
#   scripts/slurm-test.sh        DURATION_S (default 30: simulated seconds per run),
#                                UAVTRACK_BIN (default: built here)
#
# The README's script is run as written except for its grid: 1,800 runs of 120 s are an
# afternoon on two cores, so the `--grid` arguments are replaced by a 16-run grid (one run
# per array task) and `--set duration_s=$DURATION_S` is added; the #SBATCH lines, the shard
# and jobs arguments and the merge are the README's.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
DURATION_S=${DURATION_S:-30}
GRID='--grid tracker.fov_deg=30:100:10 --grid seed=1:2:1'
t_start=$(date +%s)

if ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
  echo "== apt-get install slurm-wlm munge"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi
t_apt=$(date +%s)

# UAVTRACK_BIN: a `uavtrack` already built (scripts/test.sh passes the one its Python tests
# ran, so that this script compiles nothing); else it is built here.
if [ -n "${UAVTRACK_BIN:-}" ]; then
  BIN=$(realpath "$UAVTRACK_BIN")
else
  cargo build -q --locked -p uavtrack --bin uavtrack
  BIN=$(realpath "${CARGO_TARGET_DIR:-target}/debug/uavtrack")
fi
[ -f "${CARGO_TARGET_DIR:-target}/fmu/fmi3/tracker.fmu" ] || cargo xtask fmu >/dev/null
t_build=$(date +%s)

T=$(mktemp -d /tmp/uavtrack-slurm.XXXXXX)
cleanup() {
  [ -f "$T/slurmctld.pid" ] && kill "$(cat "$T/slurmctld.pid")" 2>/dev/null || true
  [ -f "$T/slurmd.pid" ] && kill "$(cat "$T/slurmd.pid")" 2>/dev/null || true
  [ -f "$T/munged.pid" ] && kill "$(cat "$T/munged.pid")" 2>/dev/null || true
  sleep 1
  rm -rf "$T"
}
trap cleanup EXIT
mkdir -p "$T/state" "$T/spool" "$T/munge" "$T/work" "$T/bin"

echo "== munge and a single-node Slurm in $T"
[ -f /etc/munge/munge.key ] || mungekey --create --keyfile=/etc/munge/munge.key
munged --force --socket="$T/munge/munge.socket" --pid-file="$T/munged.pid" \
  --log-file="$T/munged.log" --seed-file="$T/munge/seed"
HOST=$(hostname -s)
cat >"$T/slurm.conf" <<EOF
ClusterName=uavtrack-test
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
# The README asks for 4 CPUs per task; the node is declared with 4 (SlurmdParameters
# lets the daemon accept the declaration on a smaller machine).
SlurmdParameters=config_overrides
NodeName=$HOST CPUs=4 State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:4
EOF
export SLURM_CONF=$T/slurm.conf
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 50); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^idle' && break
  sleep 0.2
done
sinfo
t_up=$(date +%s)

# The README's job-array script, extracted from README.md.
python3 - "$ROOT/README.md" "$T/readme-job.sh" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
blocks = re.findall(r"```sh\n(#!/bin/bash\n#SBATCH --array.*?)```", text, re.S)
assert len(blocks) == 1, "README.md: the job-array script was not found"
open(sys.argv[2], "w").write(blocks[0])
PY
echo "== the README's script"
cat "$T/readme-job.sh"
# Its grid replaced (see the header), `uavtrack` on PATH.
python3 - "$T/readme-job.sh" "$T/job.sh" "$GRID --set duration_s=$DURATION_S" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
s2, n = re.subn(r"(--grid \S+\s*(\\\n\s*)?)+", sys.argv[3] + " ", s)
assert n == 1, "the --grid arguments were not found in one place"
open(sys.argv[2], "w").write(s2)
PY
echo "== as run"
cat "$T/job.sh"
# `uavtrack` on PATH is a wrapper that runs the binary, except that the array task named in
# $T/stall-task (if that file exists) first waits, up to 120 s, in a running job: a run of
# this grid takes a second or less, so without the stall a shard can finish between two
# polls of squeue and the cancellation below would be a race with the machine's load.
cat >"$T/bin/uavtrack" <<WRAPPER
#!/bin/bash
if [ -f "$T/stall-task" ] && [ "\${SLURM_ARRAY_TASK_ID:-}" = "\$(cat "$T/stall-task")" ]; then
  touch "$T/stalled"
  sleep 120
fi
exec "$BIN" "\$@"
WRAPPER
chmod +x "$T/bin/uavtrack"
export PATH=$T/bin:$PATH

wait_jobs() { # until no job of the array $1 is left in the queue
  for _ in $(seq 3000); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  echo "the array $1 did not finish" >&2
  return 1
}

cd "$T/work"
echo "== sbatch the array"
JOB=$(sbatch --parsable -o "$T/work/slurm-%A_%a.out" "$T/job.sh")
wait_jobs "$JOB"
t_array=$(date +%s)
ls sweeps/big/
uavtrack merge sweeps/big/runs-shard-*-of-16.csv --out sweeps/big/runs.csv
echo "== the same sweep on one machine"
# shellcheck disable=SC2086
uavtrack sweep tracking-gimbaled $GRID --set duration_s="$DURATION_S" --out one --no-plots >/dev/null 2>&1
if cmp sweeps/big/runs.csv one/runs.csv; then
  echo "merged shard tables: byte-identical to the one-machine table ($(wc -l <one/runs.csv) lines)"
else
  echo "FAIL: the merged table differs from the one-machine table" >&2
  exit 1
fi

echo "== a second array; shard 5 cancelled while it runs"
rm -rf sweeps/big
echo 5 >"$T/stall-task"
JOB=$(sbatch --parsable -o "$T/work/slurm-%A_%a.out" "$T/job.sh")
for _ in $(seq 1800); do
  [ -f "$T/stalled" ] && break
  sleep 0.1
done
[ -f "$T/stalled" ] || { echo "FAIL: shard 5 did not start within 180 s" >&2; exit 1; }
squeue -h -j "${JOB}_5" -t R | grep -q . || { echo "FAIL: shard 5 is not running" >&2; exit 1; }
scancel "${JOB}_5"
rm -f "$T/stall-task"
wait_jobs "$JOB"
ls sweeps/big/
set +e
uavtrack merge sweeps/big/runs-shard-*-of-16.csv --out sweeps/big/runs.csv
rc=$?
set -e
if [ "$rc" = 0 ]; then
  echo "FAIL: merge accepted a table with a cancelled shard" >&2
  exit 1
fi
echo "merge refused (exit $rc), as it must"
echo "== shard 5 again"
JOB=$(sbatch --parsable --array=5 -o "$T/work/slurm-%A_%a.out" "$T/job.sh")
wait_jobs "$JOB"
uavtrack merge sweeps/big/runs-shard-*-of-16.csv --out sweeps/big/runs.csv
cmp sweeps/big/runs.csv one/runs.csv
echo "after the rerun the merged table is complete and byte-identical to the one-machine table"
t_end=$(date +%s)
echo "times: install $((t_apt - t_start)) s, build $((t_build - t_apt)) s, Slurm up $((t_up - t_build)) s, first array $((t_array - t_up)) s, the rest $((t_end - t_array)) s, total $((t_end - t_start)) s"
echo "OK"
