#!/usr/bin/env bash
# Installs the Debian packages soc needs (only those missing; quiet when all are
# there), then configures and builds soc in build/ (Release). Run by run.sh (the
# soc program alone: scripts/setup.sh soc) and test.sh (everything: no arguments);
# safe to run again. Arguments: the CMake targets to build.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  g++ make cmake ninja-build pkg-config     # the toolchain (make runs the parallel LTO link)
  libgtest-dev libbenchmark-dev             # tests and benchmarks
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libpcg-cpp-dev libhwy-dev libssl-dev
  libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin  # soc sweep: its store, its cluster mode
  gnuplot-nox fonts-dejavu-core             # figures
  python3-dev pybind11-dev python3-numpy python3-pandas python3-pytest python3-matplotlib  # the Python module
  python3-tqdm python3-venv python3-setuptools python3-wheel               # its progress bar, pip install .
  python3-nbclient python3-nbformat python3-ipykernel                      # the notebook, run by the tests
)
source scripts/packages.sh
install_missing setup "${packages[@]}"

# Debian's Python, whatever else is first on the PATH: the module is built for it.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=/usr/bin/python3 ${SOC_CMAKE_ARGS:-} >/dev/null
# Ninja says which step of how many it is at; a first build of the soc program takes about 4
# minutes on 2 cores, of everything (tests, benchmarks, fuzz replays, the Python module) about 9.
# (grep -c reads all of ninja's dry run: grep -q would stop early, and under pipefail ninja's broken
# pipe would make the test false.)
steps=$(ninja -C build -n "$@" | grep -c '^\[' || true)
if [ $# -gt 0 ]; then
  [ "$steps" -eq 0 ] || echo "setup: building $* in build/ ($steps steps)" >&2
  cmake --build build --parallel --target "$@"
else
  [ "$steps" -eq 0 ] || echo "setup: building soc, its tests and the Python module in build/ ($steps steps)" >&2
  cmake --build build --parallel
fi
