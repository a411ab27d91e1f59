#!/bin/sh
# Batch retargeting on a real single-node Slurm (label `slurm`): this script starts munge, slurmctld and
# slurmd with a private minimal configuration in a temporary folder (nothing of the machine's own
# Slurm or munge is touched), plans nine targets (eight sample heads of varied identity and tessellation,
# two of them with no landmark file, and one truncated mesh), submits them as one job array with `mien-cli batch submit --slurm`, kills one task
# outright on its way, and checks: the eight good ones finish (the killed one on its second attempt),
# the broken one fails cleanly with its error and no result, a second submit sends only the failed one,
# and the report has every target. Prints the throughput (tasks per minute).
# With the shared data folder, it then runs the six ICT-FaceKit identities as a second job array.
# Usage: slurm_batch_test.sh MIEN_CLI [SHARED_DATA_DIR]
set -eu
cli=$1
data=${2:-}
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
# Waits until no job is queued or running (at most 10 minutes).
drain() {
  for i in $(seq 1 600); do
    [ -z "$(squeue -h 2> /dev/null)" ] && return 0
    sleep 1
  done
  fail "the queue did not drain in 10 minutes"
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

# Nine targets: eight sample heads of varied identity and tessellation (both variants, 2,000 to 5,500
# vertices, each with other proportions; two without landmark files), and a truncated mesh.
job="$T/job"
mkdir -p "$job"
"$cli" sample --out "$job/template.glb" --landmarks "$job/template_landmarks.json" --vertices 2500 > /dev/null ||
  fail "sample template"
targets=""
for spec in 2000:target:headWidth=0.9,chin=1.2 2500:template:noseLength=1.3 3000:target:mouthWidth=1.2,jawWidth=1.1 \
  3500:template:headHeight=1.1,eyeSpacing=0.92 4000:target:headDepth=1.1,noseLength=0.8 \
  4500:template:headWidth=1.15,mouthWidth=0.9 5000:target:chin=0.8,eyeSpacing=1.08 5500:template:jawWidth=0.9,headHeight=0.92; do
  v=${spec%%:*}
  rest=${spec#*:}
  "$cli" sample --out "$job/s$v.obj" --landmarks "$job/s${v}_landmarks.json" --variant "${rest%%:*}" --vertices "$v" \
    --bare --identity "${rest#*:}" > /dev/null || fail "sample $spec"
  # Two targets come without a landmark file: their landmarks are placed automatically.
  marks="s${v}_landmarks.json"
  case $v in 3000 | 5000) marks=auto ;; esac
  targets="$targets{\"name\": \"sample_$v\", \"mesh\": \"s$v.obj\", \"landmarks\": \"$marks\"},"
done
head -c 3000 "$job/s2000.obj" > "$job/broken.obj"
cat > "$job/job.json" <<JOB
{"format": "mien-batch", "version": 1,
 "template": {"mesh": "template.glb", "landmarks": "template_landmarks.json"},
 "targets": [$targets {"name": "broken", "mesh": "broken.obj", "landmarks": "s2000_landmarks.json"}],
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
drain  # the array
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
drain
"$cli" batch status "$plan" | grep -q "8 done, 1 failed" || fail "the second submit changed the outcome"
"$cli" batch collect "$plan" --report "$T/report.json" || fail "collect"
python3 - "$T/report.json" <<'PY' || fail "the report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["done"] == 8 and r["failed"] == 1, r
for t in r["targets"][:8]:
    assert t["quality"]["paired_landmarks"] == 25 and t["quality"]["fold_overs"] == 0, t
for i in (2, 6):  # the targets without landmark files
    assert r["targets"][i]["quality"]["automatic_landmarks"]["placed"] == 25, r["targets"][i]
assert "automatic_landmarks" not in r["targets"][0]["quality"], r["targets"][0]
assert r["targets"][8]["needs_look"], r["targets"][8]
PY
echo "Slurm batch: 8 targets done and 1 failed cleanly in ${seconds} s with 2 tasks at a time on $(nproc) cores:" \
  "$(python3 -c "print(round(8 * 60 / max($seconds, 1), 1))") tasks per minute"

# The ICT-FaceKit identities (when the data folder is given): the generic neutral as the template with
# six of its ARKit shapes and its 68 Multi-PIE landmarks (vertex_indices.json; the rig reads its names
# from them), the six identities as targets (26,719 vertices each).
if [ -z "$data" ]; then
  echo "ICT identities: not run (no data folder given; CMake passes it when ../shared/data exists)"
  exit 0
fi
ict="$data/ict-facekit"
[ -f "$ict/identity005.obj" ] || fail "no ICT-FaceKit identities in $ict"
ijob="$T/ict"
mkdir -p "$ijob"
python3 - "$ict" "$ijob" <<'PYJOB'
import json, os, sys
ict, out = sys.argv[1], sys.argv[2]
ids = json.load(open(os.path.join(ict, "vertex_indices.json")))["idx_to_landmark_verts"]
marks = [{"name": "ict_%d" % k, "vertex": v} for k, v in enumerate(ids)]
json.dump({"schema": "ict-multipie-68", "landmarks": marks}, open(os.path.join(out, "ict_landmarks.json"), "w"))
shapes = ["jawOpen", "mouthSmile_L", "mouthSmile_R", "eyeBlink_L", "eyeBlink_R", "browInnerUp_L"]
job = {"format": "mien-batch", "version": 1,
       "template": {"mesh": os.path.join(ict, "generic_neutral_mesh.obj"), "landmarks": "ict_landmarks.json",
                    "expressions": [os.path.join(ict, s + ".obj") for s in shapes]},
       "targets": [{"name": "ict_identity%03d" % i, "mesh": os.path.join(ict, "identity%03d.obj" % i),
                    "landmarks": "ict_landmarks.json"} for i in range(6)],
       "stages": {"rig": {"bones": 16}, "formats": ["glb", "fbx"]}}
json.dump(job, open(os.path.join(out, "job.json"), "w"), indent=1)
PYJOB
iplan="$T/ict_plan"
"$cli" batch plan "$ijob/job.json" --out "$iplan" || fail "ICT plan"
start=$(date +%s)
"$cli" batch submit "$iplan" --slurm --partition mien --max-parallel 2 || fail "ICT submit"
drain
iseconds=$(($(date +%s) - start))
"$cli" batch status "$iplan" | grep -q "6 tasks: 6 done, 0 failed" || fail "the ICT identities did not all finish"
"$cli" batch collect "$iplan" --report "$T/ict_report.json" || fail "ICT collect"
python3 - "$T/ict_report.json" <<'PYREPORT' || fail "the ICT report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["done"] == 6 and r["failed"] == 0, r
for t in r["targets"]:
    q = t["quality"]
    assert q["paired_landmarks"] == 68 and q["fold_overs"] == 0 and q["expressions"] == 6, t
    assert q["facial_bones"] == 16 and q["unweighted_vertices"] == 0 and not t["needs_look"], t
    assert not q["rig_notes"], t  # eye and jaw bones from the 68 points: nothing left out
PYREPORT
for i in 0 1 2 3 4 5; do
  n=$(printf %03d "$i")
  [ -f "$iplan/tasks/$n/out/ict_identity$n.fbx" ] || fail "ICT identity $i has no FBX"
done
echo "Slurm batch: the 6 ICT-FaceKit identities (26,719 vertices, 6 shapes, 16 facial bones) in ${iseconds} s with" \
  "2 tasks at a time on $(nproc) cores: $(python3 -c "print(round(6 * 60 / max($iseconds, 1), 1))") tasks per minute"
