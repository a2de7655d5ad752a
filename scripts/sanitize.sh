#!/usr/bin/env bash
# The sanitizer stage: builds the tests and the CLI with AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer (XSTIFF_SANITIZE=ON, no recovery) into build-asan/, runs the unit
# tests and a short scenario batch under them, and fails on any report. Leaks inside the
# uninstrumented system libraries are suppressed by tests/sanitizers/lsan.supp, never ours.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=build-asan
jobs=$(nproc 2>/dev/null || echo 2)

# Reports fail the process: ASan and UBSan abort (no recovery), LSan exits non-zero at exit.
# The same options hold while building, since gtest_discover_tests runs the test binary.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=1:${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"

start=$(date +%s)
# -O1 -g1: the level the sanitizers recommend, and faster to build than -O2 -g (line tables
# are enough for their stack traces); -Wno-maybe-uninitialized: GCC 12 false positives in <regex> under -fsanitize.
flags="-O1 -g1 -DNDEBUG"
[ "$(c++ -dumpversion 2>/dev/null | cut -d. -f1)" -ge 12 ] 2>/dev/null && flags="$flags -Wno-maybe-uninitialized"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DXSTIFF_SANITIZE=ON > "$build.cmake.log" 2>&1 \
  || { cat "$build.cmake.log"; exit 1; }
rm -f "$build.cmake.log"
cmake --build "$build" --target xstiff_cli xstiff_tests -j"$jobs"
built=$(date +%s)

# Excluded, with the reason:
#   Cli.ShippedPaperScenariosPassCheck runs `xstiff check` on every paper scenario, Ipopt
#   throws and the 12-cell lambda x T sweep included: over 7 min under ASan on two cores (it
#   was stopped there), past this stage's budget. CI's Release stage runs the same check.
#   PluginStress.* (51 s here) repeats 200 runs on eight threads to catch races, which is
#   ThreadSanitizer's job, not ASan's; Batch.OptimalControlRunsInWorkerProcesses... (25 s) and
#   ByoScenarios.* (16 s) repeat Ipopt solves and 7-DoF runs the other tests already cover
#   under ASan. All three run in the Release stage; without them the sanitizer stage keeps CI
#   under its 30 minutes (1692 s with them, on a clean clone of this machine kind).
#   Viewer.UnderXvfb... starts an X server and draws through GLX and Mesa's llvmpipe for
#   seconds: uninstrumented system code, software GL under ASan is slow, and its leaks are
#   Mesa's and X's; the session and window code it drives run under ASan in the other
#   Viewer.* tests, and the Release stage runs this one.
exclude="${XSTIFF_SANITIZE_EXCLUDE:-^(Cli\.ShippedPaperScenariosPassCheck|PluginStress\..*|Batch\.OptimalControlRunsInWorkerProcessesGiveTheSameOutputsAsInProcess|ByoScenarios\..*|Viewer\.UnderXvfbAScriptedPersonDragsHoldsSwitchesAndTheTrialReplays)$}"
ctest --test-dir "$build" --output-on-failure -j"$jobs" -E "$exclude"
tested=$(date +%s)

# Real scenarios through the instrumented CLI, into a temporary folder: Fig. 2 with gravity
# checked against its expectations, and Fig. 2's eight variants as a batch on two worker
# threads (the thread pool, CSV, JSON and comparison writers under ASan).
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/xstiff" check scenarios/fig02_gravity.yaml
"$build/bin/xstiff" batch scenarios/fig02_free_oscillation.yaml --out "$out/batch" --jobs 2 > "$out/batch.log" 2>&1 \
  || { cat "$out/batch.log"; exit 1; }
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, ctest $((tested - built)) s, scenarios $((done_at - tested)) s, total $((done_at - start)) s"
