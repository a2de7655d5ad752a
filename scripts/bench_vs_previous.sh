#!/usr/bin/env bash
# The throw benchmarks of this tree against a previous commit's, run side by side:
#   bash scripts/bench_vs_previous.sh [REF] [ROUNDS]
# builds REF's xstiff_bench (default: main's first parent of HEAD, HEAD~1) in a throw-away
# worktree under build-prev/, then runs the two binaries in turn ROUNDS times (default 3) on the
# rows both have (ThrowSolve/*: one start of Fig. 10, N = 100, seed 1) and prints the median wall
# time of each and their ratio. Alternating cancels most of the drift of a shared machine
# (docs/optimal_control.md, "Speed").
set -euo pipefail
cd "$(dirname "$0")/.."
ref=${1:-HEAD~1}
rounds=${2:-3}
filter='^ThrowSolve/(coupled|uncoupled)_speed2_exact$|^ThrowSolve/coupled_speed_exact$'
bash scripts/build.sh xstiff_bench > /dev/null
previous=${XSTIFF_PREVIOUS_BENCH:-build-prev/build/bin/xstiff_bench}
if [ -z "${XSTIFF_PREVIOUS_BENCH:-}" ]; then
  prev_src=build-prev/src
  rm -rf "$prev_src"
  git worktree prune
  git worktree add --detach "$prev_src" "$ref" > /dev/null
  cmake -S "$prev_src" -B build-prev/build -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build build-prev/build -j"$(nproc 2>/dev/null || echo 2)" --target xstiff_bench > /dev/null
  git worktree remove --force "$prev_src"
  ref=$(git rev-parse --short "$ref")
fi
times=$(mktemp)
for round in $(seq "$rounds"); do
  for side in previous current; do
    bin=build/bin/xstiff_bench
    [ "$side" = previous ] && bin=$previous
    "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.5 2>/dev/null |
      awk -v side="$side" '$1 ~ /^ThrowSolve\// && $3 == "ms" {print side, $1, $2}' >> "$times"
  done
done
echo "median wall time of one solve over $rounds alternated rounds ($ref against this tree):"
awk '{t[$2" "$1] = t[$2" "$1] " " $3; rows[$2] = 1}
     function median(list,   a, n, i, j, x) {
       n = split(list, a, " ")
       for (i = 2; i <= n; i++) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; j--) a[j + 1] = a[j]; a[j + 1] = x }
       return a[int((n + 1) / 2)]
     }
     END {
       printf "%-36s %12s %12s %8s\n", "row", "previous ms", "current ms", "ratio"
       for (r in rows) {
         p = median(t[r" previous"]); c = median(t[r" current"])
         printf "%-36s %12.1f %12.1f %7.2fx\n", r, p, c, p / c
       }
     }' "$times"
rm -f "$times"
