#!/usr/bin/env bash
# Builds a libFuzzer target with clang into build-fuzz/ and runs it for SECONDS (default 600)
# on one core. Prints executions, coverage, corpus size and findings; exits 1 if there is any
# finding. TARGET (default scenario_loader):
#   scenario_loader  scenario files; seeds scenarios/*.yaml, tests/bad_scenarios/*.yaml
#   mjcf_model       MJCF models through LoadModel and `modes`; seeds models/, tests/menagerie/,
#                    tests/bad_scenarios/models/
#   cli              command lines run in-process; seeds fuzz/cli_seeds.txt
# Usage: scripts/fuzz.sh [SECONDS] [TARGET]     (docs/fuzzing.md)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
target=${2:-scenario_loader}
root=$(pwd)
build=build-fuzz
case "$target" in
  scenario_loader) work=$root/$build/fuzz-run ;;  # seeds, corpus, findings and log; all inside the build dir
  mjcf_model|cli) work=$root/$build/fuzz-run-$target ;;
  *) echo "fuzz: unknown target '$target'; expected scenario_loader | mjcf_model | cli" >&2; exit 2 ;;
esac

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DXSTIFF_FUZZ=ON > "$build.cmake.log" 2>&1 || { cat "$build.cmake.log"; exit 1; }
  rm -f "$build.cmake.log"
fi
cmake --build "$build" --target "${target}_fuzzer" -j"${XSTIFF_FUZZ_BUILD_JOBS:-2}"
fuzzer=$root/$build/bin/${target}_fuzzer

# Seeds are copied fresh each run, not kept in git twice.
rm -rf "$work/seeds" "$work/cwd"
mkdir -p "$work/seeds" "$work/corpus" "$work/findings" "$work/cwd"
case "$target" in
  scenario_loader)
    # The fuzzer's input poses as a file in scenarios/, so the corpus's model paths are
    # rewritten to resolve from there.
    dict=$root/fuzz/scenario.dict; max_len=65536; timeout=10
    cp scenarios/*.yaml "$work/seeds/"
    for f in tests/bad_scenarios/*.yaml; do
      sed -e 's#\.\./\.\./models#../models#g' -e 's#^model: models/#model: ../tests/bad_scenarios/models/#' \
        "$f" > "$work/seeds/bad_$(basename "$f")"
    done ;;
  mjcf_model)
    # the largest seed is 16 kB; the size limits themselves are tested in tests/e2e/mjcf_files_test.cc
    dict=$root/fuzz/mjcf.dict; max_len=65536; timeout=10
    for f in models/*.xml models/menagerie/*.xml tests/menagerie/*/*.xml tests/bad_scenarios/models/*.xml; do
      cp "$f" "$work/seeds/$(echo "$f" | tr / _)"
    done ;;
  cli)
    # one command line a file; a run of the fixtures takes about a second under ASan
    dict=$root/fuzz/cli.dict; max_len=512; timeout=30
    n=0
    grep -v '^#' fuzz/cli_seeds.txt | while IFS= read -r line; do
      n=$((n + 1)); printf '%s' "$line" > "$work/seeds/seed_$n"
    done ;;
esac
findings_before=$(find "$work/findings" -type f | wc -l)
if [ "$target" != scenario_loader ]; then
  # the folder these fuzzers make their input files and run folders in: checked below
  export TMPDIR=$work/tmp
  rm -rf "$TMPDIR"; mkdir -p "$TMPDIR"
fi

# Leaks are findings (detect_leaks is on by default under libFuzzer); the suppressions name
# only uninstrumented system libraries (tests/sanitizers/lsan.supp says which and why).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

# One job, so the machine stays usable. Runs in an empty folder: anything that appears in it
# is an output the fuzzer's code must not write (the cli fuzzer runs each input in its own
# folder under TMPDIR). -max_len: scenarios are a few kB; the 1 MiB limit itself is tested in
# tests/e2e/bad_scenarios_test.cc. -timeout: a load takes milliseconds.
log=$work/fuzz.log
set +e
(cd "$work/cwd" && "$fuzzer" -dict="$dict" -max_len="$max_len" -timeout="$timeout" -rss_limit_mb=2560 \
  -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/findings/" \
  "$work/corpus" "$work/seeds") > "$log" 2>&1
status=$?
set -e

# Summary: libFuzzer's final stats, its last status line, and what it left behind.
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
grep -E '^#[0-9]+' "$log" | tail -1 || true
echo "fuzz: $target, ${seconds} s, corpus $(find "$work/corpus" -type f | wc -l) files in $work/corpus"
new_findings=$(( $(find "$work/findings" -type f | wc -l) - findings_before ))
stray=$(find "$work/cwd" -mindepth 1 | wc -l)
if [ "$target" != scenario_loader ] && [ "$status" -eq 0 ]; then
  # a clean exit removes the fuzzer's own folder; anything left in TMPDIR came from the code
  [ -z "$(find "$TMPDIR" -mindepth 1 -maxdepth 1)" ] || { echo "fuzz: FINDING: left in TMPDIR:"; find "$TMPDIR" -mindepth 1 -maxdepth 2; stray=$((stray + 1)); }
fi
[ "$stray" -eq 0 ] || { echo "fuzz: FINDING: the fuzzer wrote into its working folder:"; find "$work/cwd" -mindepth 1; }
if [ "$status" -ne 0 ] || [ "$new_findings" -gt 0 ] || [ "$stray" -gt 0 ]; then
  echo "fuzz: FINDING (exit $status, $new_findings new file(s) in $work/findings); the report:"
  grep -E 'ERROR: |SUMMARY: |runtime error|==[0-9]+==|==cli_fuzzer==|invariant failed|Test unit written|terminate called|what\(\)' "$log" | head -20
  echo "fuzz: full log in $log"
  exit 1
fi
echo "fuzz: no findings"
