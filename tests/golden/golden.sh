#!/usr/bin/env bash
# Golden outputs: each experiment at a few runs, seed 0, hashed (SHA-256) and compared with
# tests/golden/SHA256SUMS, so that a change that alters any result shows up even when every
# claim still passes. After an intended change of the model, regenerate the file and say why
# in the commit:   SOC_BIN=build/soc tests/golden/golden.sh --update
#
# maze-reference and compare-reference are the same runs stepped by the reference engine
# ([run] engine = "reference": soc::MazeEnv and the agents, PCG64, glibc's exp), whose hashes
# are those of the builds before the lockstep engine: it is that engine, bit for bit. maze-double
# compare-double and continuing-double are the engine's double lanes ([run] engine = "double"),
# whose hashes are those of the builds before the float lanes became the default (the double lanes
# are that engine).
set -euo pipefail
soc=$(realpath "${SOC_BIN:?SOC_BIN must name the soc executable}")
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
run() { "$soc" "$@" --quiet --threads 2 >/dev/null; }
run maze --runs 3 --out maze
run reaching --runs 3 --out reaching
run infants --runs 3 --out infants
run helplessness --runs 3 --out helplessness
run compare --runs 2 --out compare
run maze --runs 3 --out maze-reference --set 'run.engine="reference"'
run maze --runs 3 --out maze-double --set 'run.engine="double"'
run compare --runs 2 --out compare-double --set 'run.engine="double"'
run compare --runs 2 --out compare-reference --set 'run.engine="reference"'
run continuing --runs 3 --out continuing
run continuing --runs 3 --out continuing-reference --set 'run.engine="reference"'
run continuing --runs 3 --out continuing-double --set 'run.engine="double"'
files=(maze/steps.csv maze/claims.csv reaching/trials.csv reaching/claims.csv infants/trials.csv
       infants/claims.csv helplessness/epochs.csv helplessness/claims.csv compare/curves.csv compare/metrics.csv
       compare/runs.csv maze-reference/steps.csv maze-reference/claims.csv compare-reference/curves.csv
       compare-reference/metrics.csv maze-double/steps.csv compare-double/curves.csv
       continuing/episodes.csv continuing/cumulative.csv
       continuing-reference/episodes.csv continuing-double/episodes.csv continuing-double/cumulative.csv
       maze-double/claims.csv compare-double/metrics.csv compare-double/runs.csv)
if [ "${1:-}" = --update ]; then
  sha256sum "${files[@]}" > "$here/SHA256SUMS"
  echo "golden: wrote $here/SHA256SUMS"
  exit 0
fi
if sha256sum --quiet -c "$here/SHA256SUMS"; then
  echo "ok   golden outputs: ${#files[@]} files identical to tests/golden/SHA256SUMS"
else
  echo "FAIL golden outputs differ (above); if the change is intended: SOC_BIN=build/soc tests/golden/golden.sh --update"
  exit 1
fi
