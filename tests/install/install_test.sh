#!/usr/bin/env bash
# Installs soc into a temporary prefix, builds examples/cpp/bandit.cpp as a separate project
# with find_package(soc), runs it, and checks that the installed soc command finds its
# configurations and mazes. Run by ctest with SOC_BUILD (the build folder) and SOC_SOURCE set.
set -euo pipefail
build=${SOC_BUILD:?SOC_BUILD must name the build folder}
src=${SOC_SOURCE:?SOC_SOURCE must name the source tree}
cmake=${CMAKE:-cmake}
generator=${CMAKE_GENERATOR:-Ninja}
unset SOC_DATA_DIR  # the installed command must find its data by itself
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cmake" --install "$build" --prefix "$work/prefix" >/dev/null
"$cmake" -S "$src/tests/install" -B "$work/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DSOC_EXAMPLE_SOURCE="$src/examples/cpp/bandit.cpp" >/dev/null
"$cmake" --build "$work/consumer" >/dev/null
"$work/consumer/bandit" >"$work/bandit.out" || { cat "$work/bandit.out"; echo "FAIL the installed library's example"; exit 1; }
echo "ok   find_package(soc): the bandit example builds and runs against the installed library"
# The installed command, run from elsewhere, finds its own data under <prefix>/share/soc.
(cd "$work" && "$work/prefix/bin/soc" maze --runs 2 --quiet --out m >/dev/null) \
  || { echo "FAIL the installed soc maze"; exit 1; }
grep -q "share/soc/configs/maze.toml" "$work/m/manifest.json" \
  || { echo "FAIL the installed soc maze did not use the installed configuration"; grep config_file "$work/m/manifest.json"; exit 1; }
echo "ok   the installed soc command runs with its installed configuration and mazes"
