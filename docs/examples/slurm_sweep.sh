#!/usr/bin/env bash
# One shard of an xstiff batch per Slurm array task:
#   sbatch --array=1-N docs/examples/slurm_sweep.sh SCENARIOS OUT
#SBATCH --job-name=xstiff
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
set -euo pipefail
scenarios=$1 out=$2
k=${SLURM_ARRAY_TASK_ID:?run as a job array} n=${SLURM_ARRAY_TASK_COUNT:?run as a job array}
build/bin/xstiff batch "$scenarios" --jobs "${SLURM_CPUS_PER_TASK:-2}" --shard "$k/$n" --resume \
  --out "$out/shard_$k"
