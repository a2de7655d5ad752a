#!/usr/bin/env bash
# The sanitizer stage (CI's last, .ci/run): builds the CLI and the two test binaries with
# AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer (XSTIFF_SANITIZE=ON, no
# recovery) into build-asan/, runs the unit tier, an e2e subset and two scenarios under them,
# and fails on any report. Leaks inside the uninstrumented system libraries are suppressed by
# tests/sanitizers/lsan.supp, never ours. Measured from an empty build-asan/ on 2 cores with
# another build running: build 1177 s, unit tier 141 s, e2e subset 310 s, scenarios 7 s.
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
# only what runs below: not the benchmarks, the fuzzers or the installed plugin's consumer
cmake --build "$build" --target xstiff_cli xstiff_unit_tests xstiff_e2e_tests -j"$jobs"
built=$(date +%s)

# The unit tier, all of it (docs/testing.md).
ctest --test-dir "$build" --output-on-failure -j"$jobs" -L unit
unit_done=$(date +%s)

# The e2e tier but these, each with the reason (the paper tier is not run here: its
# Cli.ShippedPaperScenariosPassCheck runs every paper scenario, the Ipopt throws and the
# 12-cell lambda x T sweep included, over 7 min under ASan on two cores; CI's `check scenarios`
# stage runs the same check in Release). What stays covers, among the rest: a batch with worker
# processes (Batch.OptimalControlRunsInWorkerProcessesGiveTheSameOutputsAsInProcess, which the
# sanitizer stage left out before), resume (Batch.Resume*), render to PNG (RenderPngTest.*,
# RenderCli.*), CLI error paths (Cli.BadScenariosFailWithExitCode2AndWriteNothing,
# HostileCli.*), an Ipopt throw on the double pendulum (OcpRun.*, Faults.FailedIpoptSolve...).
#   PluginStress.*: 200 runs on eight threads to catch races: ThreadSanitizer's job, not ASan's;
#     the single-thread plugin paths run in the unit tier.
#   ByoScenarios.*: `xstiff check` of every menagerie arm, 7-DoF runs the Batch and Cli tests
#     already take through the same code.
#   Batch.AKilledWorkerProcessFailsItsRunAloneWithTheSignal: a 40-start throw solved in worker
#     processes until one is killed, Ipopt repeated; the worker path runs in
#     Batch.OptimalControlRunsInWorkerProcesses..., and Faults.SigtermStopsAWorkerProcess... kills one.
#   BadScenarios.EveryFileInTheCorpusFailsWithItsDocumentedError: 153 CLI starts on the corpus;
#     the loader's error paths are what the scenario_loader fuzzer runs under ASan and UBSan
#     (docs/fuzzing.md), and the CLI error paths above stay.
#   RenderNonFinite.*: forked children under a 30 s alarm sized for Release (a regression there
#     is an endless loop, not a memory error); the same figure code runs in RenderFiguresTest.*
#     and the unit tier's axes test.
#   Viewer.UnderXvfb...: an X server and GLX through Mesa's llvmpipe for seconds, uninstrumented
#     system code whose leaks are Mesa's and X's; the session and window code it drives run in
#     the other Viewer.* tests.
exclude="${XSTIFF_SANITIZE_EXCLUDE:-^(PluginStress\..*|ByoScenarios\..*|Batch\.AKilledWorkerProcessFailsItsRunAloneWithTheSignal|BadScenarios\.EveryFileInTheCorpusFailsWithItsDocumentedError|RenderNonFinite\..*|Viewer\.UnderXvfbAScriptedPersonDragsHoldsSwitchesAndTheTrialReplays)$}"
ctest --test-dir "$build" --output-on-failure -j"$jobs" -L e2e -E "$exclude"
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
echo "sanitize: build $((built - start)) s, unit tier $((unit_done - built)) s, e2e subset $((tested - unit_done)) s, scenarios $((done_at - tested)) s, total $((done_at - start)) s"
