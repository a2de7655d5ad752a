#!/usr/bin/env bash
# Fresh Debian 12, as root: installs the dependencies, builds, and reproduces the paper's
# scenarios into renders/ (CSV, metrics, comparisons), then checks every expectation.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
build/bin/xstiff run scenarios/*.yaml --out renders
build/bin/xstiff check scenarios/*.yaml
