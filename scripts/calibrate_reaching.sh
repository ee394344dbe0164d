#!/usr/bin/env bash
# The calibration grid of the reaching experiment (docs/model.md, section 8): the claims
# R1-R3 over the failure outcome, the leak and the initial frustration, 200 runs each.
# Usage: scripts/calibrate_reaching.sh [RUNS] > grid.csv
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-200}
soc=./build/soc
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "failure,leak,initial,R1,R2,R2_over_R1,R3a_last,R3a_first,R3b,all_pass"
for a in 0.1 0.15 0.2 0.3 0.5 1.0; do
  for l in 0.002 0.005 0.01 0.02; do
    for i in 0.5 1.0 1.5; do
      out="$tmp/run"
      "$soc" reaching --runs "$runs" --quiet --out "$out" --set frustration.outcomes.failure=$a \
        --set frustration.leak=$l --set frustration.initial=$i >/dev/null 2>&1 || true
      awk -F, -v a=$a -v l=$l -v i=$i 'NR > 1 { v[$1] = $(NF-3); t[$1] = $(NF-1); if ($NF != "true") bad = 1 }
        END { printf "%s,%s,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%s\n", a, l, i, v["R1"], v["R2"], v["R2"] / v["R1"],
              v["R3a"], t["R3a"], v["R3b"], bad ? "false" : "true" }' "$out/claims.csv"
    done
  done
done
