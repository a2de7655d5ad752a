#!/usr/bin/env bash
# Regenerates the committed copy of the report, docs/reproduction.md, and its images under
# docs/reproduction/, from a fresh batch of every paper scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh > /dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# scenarios/sensing/: the Panda claims under a noisy torque estimate, swept up to where they
# break (some runs abort there, as a real robot would: findings, not CI failures)
build/bin/xstiff batch scenarios/ scenarios/sensing/ scenarios/byo/ --out "$out" || true   # failures are findings in the report
build/bin/xstiff report "$out" --scenarios scenarios/ scenarios/sensing/ scenarios/byo/
# the README's results table is the report's (lib/report/results_table.h; checked by scripts/readme_check.sh)
python3 - "$out/results_table.md" <<'PY'
import sys
table = open(sys.argv[1]).read()
begin, end = table.splitlines()[0], "<!-- end of the results table -->"
readme = open("README.md").read()
i, j = readme.index(begin), readme.index(end) + len(end) + 1
open("README.md", "w").write(readme[:i] + table + readme[j:])
PY
rm -rf docs/reproduction
mkdir -p docs/reproduction
# only the images the report shows inline (the paper-layout figures, phase_compare.png, the
# sweep plots); each run's own figures are links in the batch's report, not copied (size:
# docs/reproduction/ about 4.5 MB, most of it the dense phase_compare.png at 144 dpi), and in
# docs/ they become plain file names
(cd "$out" && grep -oE '!\[[^]]*\]\([^)#]+\.png\)' report.md | sed -E 's/^.*\]\((.*)\)$/\1/' | sort -u |
  while read -r png; do cp --parents "$png" "$OLDPWD/docs/reproduction/"; done)
# image links are relative to the batch folder; in docs/ they live under reproduction/
sed -E -e 's#(^|[^!])\[([^]]*)\]\(([^)#]+\.png)\)#\1`\2`#g' -e 's#\]\(([^)#]+\.png)\)#](reproduction/\1)#g' \
  -e "s#^Each run's own figures:#Each run's own figures (in the batch folder, not copied here):#" \
  "$out/report.md" > docs/reproduction.md
# the fair-comparison tables span two scenario files: kept by hand in docs/fair_comparisons.md
printf '\n' >> docs/reproduction.md
cat docs/fair_comparisons.md >> docs/reproduction.md
echo "docs/reproduction.md and the README's results table updated"
