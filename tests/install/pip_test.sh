#!/usr/bin/env bash
# pip installs soc into a fresh virtual environment, offline, as README shows (Debian's numpy and pandas
# through --system-site-packages), then imports it from another folder and runs it. Run by ctest with
# SOC_BUILD (the build folder, which setup.py brings up to date instead of building anew) and SOC_SOURCE.
set -euo pipefail
build=${SOC_BUILD:?SOC_BUILD must name the build folder}
src=${SOC_SOURCE:?SOC_SOURCE must name the source tree}
unset SOC_DATA_DIR PYTHONPATH  # the installed package must find its module and data by itself
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/v"
(cd "$src" && SOC_BUILD_DIR="$build" "$work/v/bin/pip" install --no-build-isolation --no-index --no-cache-dir --quiet .) \
  >"$work/pip.log" 2>&1 || { cat "$work/pip.log"; echo "FAIL pip install"; exit 1; }
echo "ok   pip install --no-build-isolation . into a virtual environment"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$work/v/bin/python" - "$work/v" <<'PY'
import os
import sys

import soc

venv = os.path.realpath(sys.argv[1])
assert os.path.realpath(soc.__file__).startswith(venv), soc.__file__
assert os.path.realpath(soc.data_file("configs/maze.toml")).startswith(venv), soc.data_file("configs/maze.toml")
summary = soc.run("maze", runs=2, progress=False).summary
assert len(summary) == 4 * 140 and summary["epoch"].dtype == "int64"
env = soc.gym.make("soc/Maze-v0")
assert env.reset(seed=0)[1] == {"epoch": 1, "layout": 0}
print("ok   import soc from another folder: the installed module, its data, soc.run and soc.gym")
PY
# pip's output is read whole first: `pip show | grep -q` closes the pipe at the first match, and pip,
# still writing, then fails with "Pipe to stdout was broken" (pipefail makes that the pipeline's).
info=$("$work/v/bin/pip" show soc)
grep -q "^Requires: numpy, pandas" <<<"$info" && echo "ok   numpy and pandas are declared" \
  || { echo "$info"; echo "FAIL numpy and pandas are not declared"; exit 1; }
