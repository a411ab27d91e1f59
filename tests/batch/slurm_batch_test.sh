#!/bin/sh
# Batch retargeting on a real single-node Slurm (label `slurm`): this script starts munge, slurmctld and
# slurmd with a private minimal configuration in a temporary folder (nothing of the machine's own
# Slurm or munge is touched), plans nine targets (eight sample heads of different densities and one
# truncated mesh), submits them as one job array with `mien-cli batch submit --slurm`, kills one task
# outright on its way, and checks: the eight good ones finish (the killed one on its second attempt),
# the broken one fails cleanly with its error and no result, a second submit sends only the failed one,
# and the report has every target. Prints the throughput (tasks per minute).
# Usage: slurm_batch_test.sh MIEN_CLI
set -eu
cli=$1
for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" > /dev/null || { echo "$tool not found: run scripts/install-deps --test (slurm-wlm, munge)" >&2; exit 1; }
done
T=$(mktemp -d /tmp/mien-slurm.XXXXXX)
export SLURM_CONF="$T/slurm.conf"
cleanup() {
  scontrol shutdown > /dev/null 2>&1 || true
  for pidfile in slurmd.pid slurmctld.pid munged.pid; do
    [ -f "$T/$pidfile" ] || continue
    pid=$(cat "$T/$pidfile")
    kill "$pid" 2> /dev/null || true
    for i in $(seq 1 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  done
  rm -rf "$T" 2> /dev/null || { sleep 1; rm -rf "$T" 2> /dev/null; } || true
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$T"/log/*.log; do echo "--- $f" >&2; tail -20 "$f" >&2; done
  exit 1
}
mkdir -p "$T/state" "$T/spool" "$T/log"
dd if=/dev/urandom bs=1 count=1024 of="$T/munge.key" 2> /dev/null
chmod 400 "$T/munge.key"
munged --force --socket="$T/munge.sock" --key-file="$T/munge.key" --pid-file="$T/munged.pid" \
  --log-file="$T/log/munged.log" --seed-file="$T/munged.seed"
host=$(hostname -s)
user=$(id -un)
port=$((20000 + $$ % 20000))
cat > "$SLURM_CONF" <<CONF
ClusterName=mientest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$T/munge.sock
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
SlurmctldPort=$port
SlurmdPort=$((port + 1))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=mien Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld
slurmd
up=0
for i in $(seq 1 30); do
  if sinfo -h -o %T 2> /dev/null | grep -q idle; then up=1; break; fi
  sleep 1
done
[ "$up" = 1 ] || fail "the Slurm node did not come up"

# Nine targets: the sample target at eight densities, and a truncated mesh.
job="$T/job"
mkdir -p "$job"
targets=""
i=0
for v in 2000 2500 3000 3500 4000 4500 5000 5500; do
  "$cli" demo --out "$job/d$v" --vertices "$v" > /dev/null 2>&1 || fail "demo --vertices $v"
  targets="$targets{\"name\": \"sample_$v\", \"mesh\": \"d$v/sample_target.obj\", \"landmarks\": \"d$v/sample_target_landmarks.json\"},"
  i=$((i + 1))
done
head -c 3000 "$job/d2000/sample_target.obj" > "$job/broken.obj"
cat > "$job/job.json" <<JOB
{"format": "mien-batch", "version": 1,
 "template": {"mesh": "d2000/sample_template.glb", "landmarks": "d2000/sample_template_landmarks.json"},
 "targets": [$targets {"name": "broken", "mesh": "broken.obj", "landmarks": "d2000/sample_target_landmarks.json"}],
 "stages": {"rig": {"bones": 16}, "formats": ["glb", "fbx"]}}
JOB
plan="$T/plan"
"$cli" batch plan "$job/job.json" --out "$plan" || fail "plan"
start=$(date +%s)
"$cli" batch submit "$plan" --slurm --partition mien --max-parallel 2 --attempts 2 || fail "submit"
# Kill task 3 outright on its way (its work folder names the process).
killed=0
for i in $(seq 1 600); do
  for w in "$plan"/tasks/003/.work-*; do
    [ -d "$w" ] || continue
    kill -KILL "${w##*.work-}" 2> /dev/null && killed=1
  done
  [ "$killed" = 1 ] && break
  [ -f "$plan/tasks/003/out/done.json" ] && break
  sleep 0.1
done
[ "$killed" = 1 ] || fail "task 3 finished before it could be killed"
# Wait for the array to drain.
for i in $(seq 1 600); do
  [ -z "$(squeue -h 2> /dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h)" ] || fail "the array did not finish in 10 minutes"
seconds=$(($(date +%s) - start))
status=$("$cli" batch status "$plan") || fail "status"
echo "$status"
echo "$status" | grep -q "9 tasks: 8 done, 1 failed, 0 running, 0 pending" || fail "expected 8 done and 1 failed"
echo "$status" | grep -q "failed 8 (broken) in transfer" || fail "the broken target's failure is not reported"
[ -d "$plan/tasks/008/out" ] && fail "the broken target left a result"
[ -f "$plan/tasks/008/error.json" ] || fail "the broken target left no error.json"
[ "$(grep -c '^== task 3 ' "$plan/tasks/003/log.txt")" -ge 2 ] || fail "the killed task was not run again"
grep -q "attempt 2" "$plan/tasks/slurm-3.out" || fail "the killed task's Slurm log does not show its second attempt"
for v in 2000 2500 3000 3500 4000 4500 5000 5500; do
  n=$(printf %03d $(( (v - 2000) / 500 )))
  [ -f "$plan/tasks/$n/out/sample_$v.fbx" ] || fail "target sample_$v has no FBX"
done
# A second submit sends only what is not done: the broken one, which fails again.
again=$("$cli" batch submit "$plan" --slurm --partition mien) || fail "second submit"
echo "$again"
echo "$again" | grep -q "Submitted 1 tasks" || fail "the second submit should send only the failed task"
for i in $(seq 1 120); do
  [ -z "$(squeue -h 2> /dev/null)" ] && break
  sleep 1
done
"$cli" batch status "$plan" | grep -q "8 done, 1 failed" || fail "the second submit changed the outcome"
"$cli" batch collect "$plan" --report "$T/report.json" || fail "collect"
python3 - "$T/report.json" <<'PY' || fail "the report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["done"] == 8 and r["failed"] == 1, r
for t in r["targets"][:8]:
    assert t["quality"]["paired_landmarks"] == 25 and t["quality"]["fold_overs"] == 0, t
assert r["targets"][8]["needs_look"], r["targets"][8]
PY
echo "Slurm batch: 8 targets done and 1 failed cleanly in ${seconds} s with 2 tasks at a time on $(nproc) cores:" \
  "$(python3 -c "print(round(8 * 60 / max($seconds, 1), 1))") tasks per minute"
