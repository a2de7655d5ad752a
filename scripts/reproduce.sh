#!/usr/bin/env bash
# Fresh Debian 12, as root: installs the dependencies, builds, runs every shipped scenario folder
# as a batch into renders/ (CSV, metrics, comparisons, figures), writes renders/report.md|html with a
# verdict per paper figure, and exits non-zero if any run failed its expectations.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh xstiff_cli  # the CLI alone: a reproduction runs no test binary
status=0
# the paper scenarios gate the exit status; the other shipped folders run into the same report:
# scenarios/sensing/ sweeps the torque-estimate noise up to where the claims break (some runs
# abort there, as the robot would: findings, not failures), scenarios/byo/ the Menagerie arms
build/bin/xstiff batch scenarios/ --out renders || status=$?
build/bin/xstiff batch scenarios/sensing/ scenarios/byo/ --out renders ||
  echo "reproduce: some sensing runs abort at high noise by design (renders/summary.md; docs/panda.md)"
build/bin/xstiff report renders --scenarios scenarios/ scenarios/sensing/ scenarios/byo/ || status=$?
echo "report: renders/report.md (and report.html)"
exit $status
