#!/usr/bin/env bash
# Builds the scenario-loader fuzzer with clang into build-fuzz/ and runs it for SECONDS
# (default 600) on one core, seeded with scenarios/*.yaml and tests/bad_scenarios/*.yaml.
# Prints executions, coverage, corpus size and findings; exits 1 if there is any finding.
# Usage: scripts/fuzz.sh [SECONDS]     (docs/fuzzing.md)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
root=$(pwd)
build=build-fuzz
work=$root/$build/fuzz-run          # seeds, corpus, findings and log; all inside the build dir

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DXSTIFF_FUZZ=ON > "$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 1; }
  rm -f "$build.cmake.log"
fi
cmake --build "$build" --target scenario_loader_fuzzer -j"${XSTIFF_FUZZ_BUILD_JOBS:-2}"
fuzzer=$root/$build/bin/scenario_loader_fuzzer

# Seeds are copied fresh each run, not kept in git twice. The fuzzer's input poses as a file in
# scenarios/, so the corpus's model paths are rewritten to resolve from there.
rm -rf "$work/seeds" "$work/cwd"
mkdir -p "$work/seeds" "$work/corpus" "$work/findings" "$work/cwd"
cp scenarios/*.yaml "$work/seeds/"
for f in tests/bad_scenarios/*.yaml; do
  sed -e 's#\.\./\.\./models#../models#g' -e 's#^model: models/#model: ../tests/bad_scenarios/models/#' \
    "$f" > "$work/seeds/bad_$(basename "$f")"
done
findings_before=$(find "$work/findings" -type f | wc -l)

# Leaks are findings (detect_leaks is on by default under libFuzzer); the suppressions name
# only uninstrumented system libraries (tests/sanitizers/lsan.supp says which and why).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

# One job, so the machine stays usable. Runs in an empty folder: anything that appears in it
# is an output the loader must not write. -max_len: scenarios are a few kB; the 1 MiB limit
# itself is tested in tests/bad_scenarios_test.cc. -timeout: a load takes milliseconds.
log=$work/fuzz.log
set +e
(cd "$work/cwd" && "$fuzzer" -dict="$root/fuzz/scenario.dict" -max_len=65536 -timeout=10 -rss_limit_mb=2560 \
  -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/findings/" \
  "$work/corpus" "$work/seeds") > "$log" 2>&1
status=$?
set -e

# Summary: libFuzzer's final stats, its last status line, and what it left behind.
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
grep -E '^#[0-9]+' "$log" | tail -1 || true
echo "fuzz: ${seconds} s, corpus $(find "$work/corpus" -type f | wc -l) files in $work/corpus"
new_findings=$(( $(find "$work/findings" -type f | wc -l) - findings_before ))
stray=$(find "$work/cwd" -mindepth 1 | wc -l)
[ "$stray" -eq 0 ] || { echo "fuzz: FINDING: the loader wrote into its working folder:"; find "$work/cwd" -mindepth 1; }
if [ "$status" -ne 0 ] || [ "$new_findings" -gt 0 ] || [ "$stray" -gt 0 ]; then
  echo "fuzz: FINDING (exit $status, $new_findings new file(s) in $work/findings); the report:"
  grep -E 'ERROR: |SUMMARY: |runtime error|==[0-9]+==|Test unit written|terminate called|what\(\)' "$log" | head -20
  echo "fuzz: full log in $log"
  exit 1
fi
echo "fuzz: no findings"
