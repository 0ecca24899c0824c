#!/usr/bin/env bash
# A real one-node SLURM cluster from Debian's slurm-wlm and munge, started under a temporary
# directory (recipe: shared/notes/slurm-single-node.md): its own munged (own key and socket, so
# a munged already running on the machine, or left over from an earlier run, does not matter),
# slurmctld and slurmd on free ports. `hybridbench slurm bench/suites/smoke.yaml --shards 3
# --submit` runs the suite as 3 array tasks plus the merge job (afterok), into a result
# directory whose name needs quoting; the merged trials.csv, summary.csv and tolerance.csv must be
# byte-identical to a local `hybridbench run` of the suite. Then the re-run of a dead
# task: shard 1's journal cut to half (as a task killed part way leaves it), `sbatch --array=1
# array.sbatch` and the merge after it; the run must resume and the files must still be identical.
#
# Everything started here is stopped by its pid file on exit, also on failure. When the cluster
# cannot start (not root, a package missing, a daemon that does not come up) the test FAILS with
# the daemons' logs; it never skips.
#
# usage: test_slurm_cluster.sh HYBRIDBENCH SOURCE_DIR
set -uo pipefail

BIN=$1
SRC=$2
SUITE=$SRC/bench/suites/smoke.yaml
START_TIMEOUT=${HB_SLURM_START_TIMEOUT:-180}  # s until the node is idle
JOB_TIMEOUT=${HB_SLURM_JOB_TIMEOUT:-1500}     # s until the merge job has finished

T=$(mktemp -d /tmp/hb_slurm_cluster.XXXXXX) || { echo "FAIL: mktemp" >&2; exit 1; }
OUT="$T/out dir 'q' \$x"
export SLURM_CONF=$T/slurm.conf
ARRAY="" MERGE=""
JOBS=()  # every job submitted, for the logs and scancel

log() { echo "test_slurm_cluster: $*"; }

dump() {
  for f in "$T/slurmctld.log" "$T/slurmd.log" "$T/munge/munged.log" "$OUT"/slurm/slurm-*.out; do
    [ -f "$f" ] || continue
    echo "----- $f (last 60 lines)"
    tail -n 60 "$f"
  done
  for job in "${JOBS[@]}"; do
    echo "----- scontrol show job $job"
    scontrol show job "$job" 2>&1 | head -n 80
  done
}

fail() {
  echo "test_slurm_cluster: FAIL: $*" >&2
  dump >&2
  echo "test_slurm_cluster: files kept in $T" >&2
  exit 1
}

# Stops a daemon by its pid file: TERM, up to 30 s, then KILL.
stop_pidfile() {
  local f=$1 pid
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  [[ $pid =~ ^[0-9]+$ ]] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 60); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.5
  done
  kill -KILL "$pid" 2>/dev/null || true
}

cleanup() {
  local rc=$?
  # Our jobs first (slurmd leaves running steps alone when it stops).
  if [ ${#JOBS[@]} -gt 0 ]; then
    scancel "${JOBS[@]}" 2>/dev/null
    sleep 1
  fi
  stop_pidfile "$T/slurmd.pid"
  stop_pidfile "$T/slurmctld.pid"
  stop_pidfile "$T/munge/munged.pid"
  if [ "$rc" -eq 0 ]; then rm -rf "$T"; fi
  exit "$rc"
}
# Waits until job $1 completed; fails when it ended otherwise or after JOB_TIMEOUT.
wait_for_job() {
  local job=$1 state="" waited
  for ((waited = 0; waited < JOB_TIMEOUT; waited += 2)); do
    state=$(scontrol -o show job "$job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
    case "$state" in
      COMPLETED) return 0 ;;
      FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY | BOOT_FAIL | DEADLINE | PREEMPTED)
        fail "job $job ended $state" ;;
    esac
    sleep 2
  done
  fail "job $job not finished after ${JOB_TIMEOUT} s (state '$state')"
}

trap cleanup EXIT
trap 'fail "interrupted"' INT TERM

[ "$(id -u)" -eq 0 ] || fail "must run as root (the test cluster's SlurmUser is root)"
for tool in munged munge unmunge slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$tool" >/dev/null ||
    fail "$tool not found: install slurm-wlm and munge (scripts/setup.sh)"
done
[ -x "$BIN" ] || fail "no executable $BIN"

# ---- munge: a private daemon with its own key and socket -----------------------------------
mkdir -m 700 "$T/munge" "$T/state" "$T/spool"
dd if=/dev/urandom of="$T/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$T/munge/munge.key"
SOCK=$T/munge/munge.sock
munged --force --socket="$SOCK" --key-file="$T/munge/munge.key" \
  --log-file="$T/munge/munged.log" --pid-file="$T/munge/munged.pid" \
  --seed-file="$T/munge/munged.seed" || fail "munged did not start"
ok=""
for _ in $(seq 30); do
  if munge -S "$SOCK" -n 2>/dev/null | unmunge -S "$SOCK" >/dev/null 2>&1; then ok=1; break; fi
  sleep 1
done
[ -n "$ok" ] || fail "munge -n | unmunge does not succeed on $SOCK"

# ---- slurm.conf with two free ports --------------------------------------------------------
read -r CTLD_PORT SLURMD_PORT < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])') || fail "no free ports"
HOST=$(hostname -s)
cat > "$SLURM_CONF" <<EOF
ClusterName=hbtest
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCK
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
SlurmdTimeout=300
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
state=""
for _ in $(seq "$START_TIMEOUT"); do
  state=$(sinfo -h -o %T 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || fail "the node is not idle after ${START_TIMEOUT} s (sinfo: '$state')"
log "cluster up (slurmctld port $CTLD_PORT, slurmd port $SLURMD_PORT)"

# ---- the local reference run ---------------------------------------------------------------
"$BIN" run "$SUITE" --out "$T/local" --no-progress >"$T/local.log" 2>&1 ||
  fail "local run failed: $(tail -n 5 "$T/local.log")"

# ---- the suite as 3 array tasks plus the merge ----------------------------------------------
"$BIN" slurm "$SUITE" --out "$OUT" --shards 3 --submit >"$T/submit.log" 2>&1 ||
  fail "hybridbench slurm --submit failed: $(cat "$T/submit.log")"
cat "$T/submit.log"
ARRAY=$(sed -n 's/^array job \([0-9]*\) .*/\1/p' "$T/submit.log")
MERGE=$(sed -n 's/.*, merge job \([0-9]*\) .*/\1/p' "$T/submit.log")
[ -n "$ARRAY" ] && [ -n "$MERGE" ] || fail "no job ids in: $(cat "$T/submit.log")"
JOBS+=("$ARRAY" "$MERGE")

wait_for_job "$MERGE"

# Every array task completed with exit 0, as shard I of 3 in OUT/shard-I.
tasks=$(scontrol -o show job "$ARRAY" | grep -c 'JobState=COMPLETED .*ExitCode=0:0') || true
tasks=${tasks:-0}
[ "$tasks" -eq 3 ] || fail "$tasks of 3 array tasks of job $ARRAY completed with exit 0"
for i in 0 1 2; do
  [ "$(cat "$OUT/shard-$i/shard.txt" 2>/dev/null)" = "$i/3" ] ||
    fail "$OUT/shard-$i/shard.txt is not '$i/3'"
  rows=$(wc -l <"$OUT/shard-$i/trials.csv")
  [ "$rows" -gt 1 ] || fail "shard $i ran no trial"
done
same_as_local() {
  for f in trials.csv summary.csv tolerance.csv; do
    cmp "$T/local/$f" "$OUT/merged/$f" || fail "$1: merged $f differs from the local run's"
  done
}
same_as_local "3 array tasks + merge"
log "3 array tasks + merge on a real cluster: trials.csv, summary.csv, tolerance.csv identical" \
  "to the local run ($(($(wc -l <"$OUT/merged/trials.csv") - 1)) trials)"

# ---- a task that died part way, re-run as README.md says -----------------------------------
# Shard 1's journal cut to its first half (what a task killed part way leaves), the merged
# results gone; then `sbatch --array=1 array.sbatch` and the merge after it, from DIR/slurm.
journal=$OUT/shard-1/journal.csv
lines=$(wc -l <"$journal")
head -n $((lines / 2)) "$journal" >"$T/half.csv" && mv "$T/half.csv" "$journal"
rm -rf "$OUT/merged"
RERUN=$(cd "$OUT/slurm" && sbatch --parsable --array=1 array.sbatch) || fail "sbatch --array=1 failed"
RERUN=${RERUN%%;*}
JOBS+=("$RERUN")
MERGE2=$(cd "$OUT/slurm" && sbatch --parsable --dependency=afterok:"$RERUN" merge.sbatch) ||
  fail "sbatch merge.sbatch failed"
MERGE2=${MERGE2%%;*}
JOBS+=("$MERGE2")
wait_for_job "$MERGE2"
grep -q "resumed" "$OUT/slurm/slurm-${RERUN}_1.out" ||
  fail "the re-run of shard 1 did not resume its journal: $(cat "$OUT/slurm/slurm-${RERUN}_1.out")"
same_as_local "shard 1 re-run + merge"
log "shard 1 cut to half its journal, re-run with sbatch --array=1 and merged again: identical" \
  "($(grep -o '[0-9]* resumed' "$OUT/slurm/slurm-${RERUN}_1.out"))"
