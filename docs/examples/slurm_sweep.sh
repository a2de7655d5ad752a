#!/usr/bin/env bash
# One shard of an xstiff batch per Slurm array task, then one merge after all of them:
#   id=$(sbatch --parsable --array=1-N docs/examples/slurm_sweep.sh 'scenarios/*.yaml' OUT)
#   sbatch --dependency=afterok:$id --wrap "build/bin/xstiff merge scenarios/*.yaml --shards OUT/shard_* --out OUT/merged"
# The array may start at 0 or 1 (--array=0-3 is shards 1/4..4/4). SCENARIOS is split into words
# and globbed here, so quote it at submission. To rerun one killed shard K of N alone, give the
# shape: sbatch --array=K --export=ALL,XSTIFF_FIRST=1,XSTIFF_SHARDS=N docs/examples/slurm_sweep.sh ...
# (--resume: the runs it already completed are kept). Tested by scripts/slurm_check.sh.
#SBATCH --job-name=xstiff
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail
scenarios=$1 out=$2
: "${SLURM_ARRAY_TASK_ID:?run as a job array}"
k=$(( SLURM_ARRAY_TASK_ID - ${XSTIFF_FIRST:-$SLURM_ARRAY_TASK_MIN} + 1 ))
n=${XSTIFF_SHARDS:-$SLURM_ARRAY_TASK_COUNT}
# shellcheck disable=SC2086 # SCENARIOS is a list of files, folders or globs
build/bin/xstiff batch $scenarios --jobs "${SLURM_CPUS_PER_TASK:-2}" --shard "$k/$n" --resume \
  --out "$out/shard_$k"
