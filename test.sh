#!/usr/bin/env bash
# Sets up soc on a fresh Debian 12 machine (installs what is missing, builds) and
# runs every test: the GoogleTest suite and the command-line tests, through CTest.
set -euo pipefail
cd "$(dirname "$0")"
scripts/setup.sh
ctest --test-dir build --output-on-failure --parallel 2 "$@"
