#!/usr/bin/env bash
# The batch speedup of --jobs N over --jobs 1 on the whole paper reproduction (figures, no
# video), both measured in this run on this machine: bash scripts/bench_jobs.sh [N] [DIRS...]
# Prints both wall times and their ratio; the outputs of the two runs are compared byte for
# byte (summary.* holds wall times and is left out). The machine's own ceiling is measured in
# the same run: N independent copies of one fixed job at once against one copy (shared caches,
# memory bandwidth and a VM's vCPUs keep it below N).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${1:-2}
shift || true
inputs=("${@:-scenarios/}")
bin=build/bin/xstiff
[ -x "$bin" ] || bash scripts/build.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seconds() {  # wall seconds of one batch
  local start end
  start=$(date +%s.%N)
  CI=1 "$bin" batch "${inputs[@]}" --jobs "$1" --out "$2" > "$2.log" 2>&1 || { cat "$2.log"; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}
ceiling_job() { "$bin" run scenarios/fig02_gravity.yaml scenarios/fig10_11_double_pendulum_throw.yaml --jobs 1 --out "$1" > /dev/null 2>&1; }
start=$(date +%s.%N); ceiling_job "$tmp/c0"; one=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
start=$(date +%s.%N)
for i in $(seq "$jobs"); do ceiling_job "$tmp/c$i" & done
wait
many=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
printf 'machine: 1 copy %.1f s, %s copies at once %.1f s, ceiling x%.2f\n' "$one" "$jobs" "$many" \
  "$(awk -v a="$one" -v b="$many" -v n="$jobs" 'BEGIN { print n * a / b }')"
t1=$(seconds 1 "$tmp/j1")
tn=$(seconds "$jobs" "$tmp/jn")
if diff -r -q -x 'summary.*' "$tmp/j1" "$tmp/jn" > "$tmp/diff" 2>&1; then same="identical"; else same="DIFFERENT"; cat "$tmp/diff"; fi
printf 'batch %s: --jobs 1 %.1f s, --jobs %s %.1f s, speedup x%.2f, outputs %s\n' \
  "${inputs[*]}" "$t1" "$jobs" "$tn" "$(awk -v a="$t1" -v b="$tn" 'BEGIN { print a / b }')" "$same"
[ "$same" = identical ]
