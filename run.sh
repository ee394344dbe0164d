#!/usr/bin/env bash
# Sets up soc on a fresh Debian 12 machine (installs what is missing, builds) and
# reproduces every result of the paper: `soc replicate`. Extra arguments go to
# it, e.g. ./run.sh --runs 100 --out results/quick
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
exec ./build/soc replicate --runs "${SOC_RUNS:-1000}" --out results/replicate "$@"
