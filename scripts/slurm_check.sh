#!/usr/bin/env bash
# The cluster path, tested for real (issue 14): a one-node Slurm on this machine (munged,
# slurmctld and slurmd on localhost, every file under one temporary folder, nothing in /etc),
# then
#   1. the paper batch (scenarios/*.yaml) as an array job of shards plus a merge job that waits
#      for it (--dependency=afterok), array indices from 1; merged outputs byte-identical to a
#      one-machine batch (REFERENCE, or one run here);
#   2. the same with array indices from 0, on Fig. 2's eight variants;
#   3. a killed array task: `merge` exits non-zero naming the missing shard, and rerunning only
#      that index with --resume completes the merge, byte-identical again;
#   4. docs/examples/parallel_sweep.sh (GNU parallel, local) on Fig. 2, byte-identical.
# Usage: scripts/slurm_check.sh [REFERENCE]   REFERENCE: `xstiff batch scenarios/*.yaml` output
# Needs slurm-wlm, munge and parallel (scripts/install_deps.sh --cluster installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
xstiff="$repo/build/bin/xstiff"
work=$(mktemp -d /tmp/xstiff_slurm.XXXXXX)
export SLURM_CONF="$work/slurm.conf"
host=$(hostname -s)

cleanup() {
  scancel --quiet --user="$(id -un)" 2>/dev/null || true
  [ -f "$work/slurmd.pid" ] && kill "$(cat "$work/slurmd.pid")" 2>/dev/null || true
  [ -f "$work/slurmctld.pid" ] && kill "$(cat "$work/slurmctld.pid")" 2>/dev/null || true
  [ -f "$work/munged.pid" ] && kill "$(cat "$work/munged.pid")" 2>/dev/null || true
  sleep 1
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "slurm_check: FAILED: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -20 "$f" >&2; done; exit 1; }

# --- a one-node cluster ---------------------------------------------------------------------
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge.key"
munged --force --key-file="$work/munge.key" --socket="$work/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munged.seed"
cpus=$(nproc)
# the node by address, so that a host name missing from /etc/hosts does not matter
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
mkdir -p "$work/state" "$work/spool"
cat > "$SLURM_CONF" <<EOF
ClusterName=xstiff
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=$(( 20000 + RANDOM % 20000 ))
SlurmdPort=$(( 40000 + RANDOM % 20000 ))
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=xstiff Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -i || fail "slurmctld did not start"
slurmd -N "$host" || fail "slurmd did not start"
for _ in $(seq 1 30); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 1
done
sinfo -h -o %T | grep -qE '^(idle|mixed|allocated)' || fail "the node did not come up: $(sinfo 2>&1)"
echo "slurm_check: one-node cluster up ($host, $cpus CPUs)"

# sbatch_wait ARGS...: submits, waits for the job (and its array) to end, prints the job id
sbatch_wait() {
  local id
  id=$(sbatch --parsable --chdir="$repo" --output="$work/job_%A_%a.log" "$@") || fail "sbatch $*"
  id=${id%%;*}
  while squeue -h -j "$id" 2>/dev/null | grep -q .; do sleep 1; done
  echo "$id"
}

# compare A B: byte-identical apart from the summary (it carries wall times)
compare() {
  diff -r --exclude=summary.json --exclude=summary.md --exclude=shard.json "$1" "$2" > "$work/diff.txt" \
    || fail "$3: outputs differ from the one-machine batch: $(head -20 "$work/diff.txt")"
  echo "slurm_check: $3: byte-identical to the one-machine batch"
}

# run_array SCENARIOS OUT FIRST SHARDS: the array job and the merge job after it
run_array() {
  local scenarios=$1 out=$2 first=$3 shards=$4 array merge
  array=$(sbatch --parsable --chdir="$repo" --output="$work/job_%A_%a.log" --cpus-per-task=1 \
    --array="$first-$(( first + shards - 1 ))" docs/examples/slurm_sweep.sh "$scenarios" "$out") \
    || fail "sbatch of the array"
  merge=$(sbatch_wait --dependency=afterok:"$array" \
    --wrap "build/bin/xstiff merge $scenarios --shards $out/shard_* --out $out/merged")
  [ -f "$out/merged/summary.json" ] || fail "the merge job ($merge) wrote no summary"
}

# --- 1. the paper batch, array from 1 ---------------------------------------------------------
reference=${1:-}
if [ -z "$reference" ]; then
  reference="$work/reference"
  "$xstiff" batch scenarios/*.yaml --jobs "$cpus" --out "$reference" > "$work/reference.log" 2>&1 \
    || fail "the one-machine batch"
fi
run_array "scenarios/*.yaml" "$work/paper" 1 "$cpus"
compare "$reference" "$work/paper/merged" "paper batch, array 1-$cpus, merge after afterok"

# --- 2. array from 0 --------------------------------------------------------------------------
fig2=scenarios/fig02_free_oscillation.yaml
"$xstiff" batch $fig2 --jobs 1 --out "$work/fig2_reference" > "$work/fig2_reference.log" 2>&1 || fail "Fig. 2 batch"
run_array "$fig2" "$work/zero" 0 3
compare "$work/fig2_reference" "$work/zero/merged" "Fig. 2, array 0-2"

# --- 3. a killed array task -------------------------------------------------------------------
array=$(sbatch --parsable --hold --chdir="$repo" --output="$work/job_%A_%a.log" --cpus-per-task=1 \
  --array=1-3 docs/examples/slurm_sweep.sh "$fig2" "$work/killed") || fail "sbatch (held)"
scancel "${array}_2"
scontrol release "$array"
while squeue -h -j "$array" 2>/dev/null | grep -q .; do sleep 1; done
if "$xstiff" merge $fig2 --shards "$work"/killed/shard_* --out "$work/killed/merged" > "$work/killed_merge.log" 2>&1; then
  fail "merge succeeded with shard 2/3 killed"
fi
grep -q "shard 2/3 is missing" "$work/killed_merge.log" || fail "merge did not name shard 2/3: $(cat "$work/killed_merge.log")"
echo "slurm_check: killed task: merge names it ($(grep -m1 -o 'shard 2/3 is missing[^;]*' "$work/killed_merge.log"))"
# index 2 alone, told the array's shape (alone it would be shard 1/1)
sbatch_wait --cpus-per-task=1 --export=ALL,XSTIFF_FIRST=1,XSTIFF_SHARDS=3 --array=2 \
  docs/examples/slurm_sweep.sh "$fig2" "$work/killed" > /dev/null
[ -f "$work/killed/shard_2/shard.json" ] || fail "the rerun of shard 2/3 wrote nothing"
"$xstiff" merge $fig2 --shards "$work"/killed/shard_* --out "$work/killed/merged" > "$work/killed_merge2.log" 2>&1 \
  || fail "merge after the rerun: $(cat "$work/killed_merge2.log")"
compare "$work/fig2_reference" "$work/killed/merged" "Fig. 2 after rerunning the killed shard"

# --- 4. GNU parallel --------------------------------------------------------------------------
bash docs/examples/parallel_sweep.sh "$fig2" "$work/parallel" 3 > "$work/parallel.log" 2>&1 || fail "parallel_sweep.sh"
compare "$work/fig2_reference" "$work/parallel/merged" "GNU parallel, 3 shards"
echo "slurm_check: ok"
