#!/usr/bin/env bash
# Spread an xstiff batch over hosts with GNU parallel, then merge:
#   docs/examples/parallel_sweep.sh SCENARIOS OUT SHARDS [HOST,HOST,...]
# Without hosts, the shards run on this machine (each with one job).
set -euo pipefail
scenarios=$1 out=$2 shards=$3 hosts=${4:-}
repo=$(cd "$(dirname "$0")/../.." && pwd)
remote=()
[ -n "$hosts" ] && remote=(--sshlogin "$hosts" --workdir "$repo")
seq 1 "$shards" | parallel "${remote[@]}" --halt never \
  "$repo/build/bin/xstiff batch $scenarios --jobs 1 --shard {}/$shards --resume --out $out/shard_{}"
shard_dirs=()
for k in $(seq 1 "$shards"); do shard_dirs+=("$out/shard_$k"); done
"$repo/build/bin/xstiff" merge "$scenarios" --shards "${shard_dirs[@]}" --out "$out/merged"
