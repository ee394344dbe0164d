#!/usr/bin/env bash
# The sanitizer stage of CI: soc built with AddressSanitizer and UndefinedBehaviorSanitizer (GCC)
# in build-asan/, then, through CTest, the GoogleTest suites (soc_tests, soc_engine_tests), the
# command-line tests (cli, cli_hostile), the golden outputs, the example, and the replay of every
# fuzz input (fuzz_replay_*: the seed corpora and fuzz/regressions). Any sanitizer report fails
# the test it happens in.
#
# Left out, and why:
#   the Python module   it is loaded into /usr/bin/python3, which is not built with ASan; the
#                       runtime would have to be preloaded into the interpreter, and its own
#                       reports would drown soc's. The module's C++ is soc_core, tested here.
#   the benchmarks      timing programs, not tests: under ASan they would measure ASan.
#   the install test    it checks packaging (find_package, installed data) by building a
#                       separate project with the plain compiler; nothing it runs is not run
#                       here already.
#   soc sweep's MPI     Open MPI is not built with ASan and keeps memory until exit, which
#                       LeakSanitizer would report as soc's; the sweep runs here in one process
#                       (-DSOC_MPI=OFF), and its MPI test in the plain build.
#
# Usage: scripts/sanitize.sh [CTEST ARGS]   CTEST ARGS (e.g. -R cli) replace the selection below
# and run in one pass with every check. SANITIZE_BUILD_DIR changes the folder.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${SANITIZE_BUILD_DIR:-build-asan}

# -O2 with debug information, but without -DNDEBUG: assertions stay on. Undefined behaviour is
# fatal (no recovery), so a report cannot scroll by in a test that passes. GCC leaves
# float-cast-overflow out of -fsanitize=undefined; a double out of an int's range turned into an
# int is exactly what a configuration value can cause, so it is asked for by name.
sanitizers="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow"
flags="-O2 -g -fno-omit-frame-pointer $sanitizers"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=$flags" "-DCMAKE_EXE_LINKER_FLAGS=$sanitizers" \
  -DSOC_BUILD_BENCH=OFF -DSOC_BUILD_PYTHON=OFF -DSOC_FUZZ=OFF -DSOC_MPI=OFF >/dev/null
cmake --build "$build" --parallel

# A report aborts (exit status 134), whichever sanitizer makes it: the default exit status, 1,
# is also soc's "a claim failed", which some tests accept. Leaks are reported too (LeakSanitizer,
# on by default with ASan on x86-64).
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-abort_on_error=1:halt_on_error=1:print_stacktrace=1}
# The engine's byte tests run a short maze here, and its tests of the paper's claims skip: its vector
# code runs about 20 times slower under the sanitizers (tests/engine/maze_engine_test.cpp).
export SOC_SANITIZED=1
asan=abort_on_error=1:check_initialization_order=1:strict_init_order=1
if [ $# -gt 0 ]; then
  ASAN_OPTIONS=${ASAN_OPTIONS:-$asan:detect_stack_use_after_return=1} \
    ctest --test-dir "$build" --output-on-failure --parallel 2 "$@"
  exit
fi
# Two passes over every test but the install test, which together run each test once. The
# stack-use-after-return check (references to the locals of a function that has returned, such as
# a string_view of a temporary) is on for all but the engine's tests: they take most of the
# stage's test time (before their short maze, 1,116 of 1,282 test-seconds; with it, 169 s of wall
# time on 2 cores), and the check made one of them 45% slower. The engine's tests still run under ASan and UBSan; a test whose name the pattern does
# not match runs in the first pass, with every check.
engine='^(Hwy/|MazeEngine[.]|EnginePhilox[.]|EngineExp[.])'
status=0
ASAN_OPTIONS=${ASAN_OPTIONS:-$asan:detect_stack_use_after_return=1} \
  ctest --test-dir "$build" --output-on-failure --parallel 2 -E "^install\$|$engine" || status=$?
ASAN_OPTIONS=${ASAN_OPTIONS:-$asan:detect_stack_use_after_return=0} \
  ctest --test-dir "$build" --output-on-failure --parallel 2 -R "$engine" || status=$?
exit $status
