#!/usr/bin/env bash
# Fresh Debian 12, as root: installs the dependencies, builds, and runs the unit and e2e tiers
# (docs/testing.md). The paper tier, Cli.ShippedPaperScenariosPassCheck (every paper scenario
# through `xstiff check`), is left to CI's `check scenarios` stage, which runs the same check
# once; run it here with `ctest --test-dir build -L paper`. XSTIFF_TEST_LABELS overrides the
# tiers: XSTIFF_TEST_LABELS='unit|e2e|paper' runs all three.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" -L "${XSTIFF_TEST_LABELS:-unit|e2e}"
