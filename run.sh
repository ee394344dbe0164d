#!/usr/bin/env bash
# Sets up soc on a fresh Debian 12 machine (installs what is missing, builds) and
# reproduces every result of the paper: `soc replicate --runs 1000 --out
# results/replicate`. Arguments go to soc replicate and take the place of these
# defaults, e.g. ./run.sh --runs 100 --out results/quick
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh soc  # the program alone; ./test.sh builds the rest
defaults=()
have() { local a; for a in "${@:2}"; do [[ $a == "$1" || $a == "$1="* ]] && return 0; done; return 1; }
have --runs "$@" || defaults+=(--runs "${SOC_RUNS:-1000}")
have --out "$@" || defaults+=(--out results/replicate)
exec ./build/soc replicate "${defaults[@]}" "$@"
