#!/usr/bin/env bash
# Regenerates the published results: runs `soc replicate --runs 1000` (the paper's
# configurations, seed 0), copies its figures to docs/figures/ and its report to
# docs/report.md with links that work from docs/. The analysis in docs/results.md
# is written by hand from these numbers.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-1000}
out=results/replicate-$runs
./build/soc replicate --runs "$runs" --out "$out" --force
mkdir -p docs/figures
for f in "$out"/*/*.png "$out"/*/*.svg; do cp "$f" docs/figures/; done
sed -E -e 's#\]\([a-z]+/([a-z0-9_]+\.(png|svg))\)#](figures/\1)#g' \
       -e 's#\[([a-z]+)/\]\(([a-z]+)/\)#`\1/`#g' \
       -e 's#\[`([a-z]+/manifest\.json)`\]\([a-z]+/manifest\.json\)#`\1`#g' \
       "$out/report.md" > docs/report.md
echo "update_docs: docs/report.md and docs/figures/ from $out"
