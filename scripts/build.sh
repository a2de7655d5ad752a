#!/usr/bin/env bash
# Configures and builds xstiff into build/ (binary: build/bin/xstiff). With arguments, builds
# only those CMake targets: `bash scripts/build.sh xstiff_cli` is the CLI alone, what
# scripts/reproduce.sh runs (the test and bench binaries are scripts/test.sh's).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${XSTIFF_CMAKE_ARGS:-} > build.cmake.log 2>&1 || { cat build.cmake.log; exit 1; }
rm -f build.cmake.log
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j"$jobs" "${targets[@]}"
