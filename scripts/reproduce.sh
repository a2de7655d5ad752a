#!/usr/bin/env bash
# Fresh Debian 12, as root: installs the dependencies, builds, runs every paper scenario as a
# batch into renders/ (CSV, metrics, comparisons, figures), writes renders/report.md|html with a
# verdict per paper figure, and exits non-zero if any run failed its expectations.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
status=0
build/bin/xstiff batch scenarios/ --out renders || status=$?
build/bin/xstiff report renders --scenarios scenarios/ || status=$?
echo "report: renders/report.md (and report.html)"
exit $status
