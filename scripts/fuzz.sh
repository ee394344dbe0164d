#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (ASan + UBSan + libFuzzer, soc_core
# instrumented too) in build-fuzz/, and runs one of them.
#
#   scripts/fuzz.sh list                       the targets
#   scripts/fuzz.sh build                      build them all, run none
#   scripts/fuzz.sh TARGET [LIBFUZZER ARGS]    fuzz TARGET, e.g. -max_total_time=300 -jobs=2
#   scripts/fuzz.sh TARGET FILE...             run TARGET once on each FILE (reproduce a finding)
#
# A campaign starts from fuzz/corpus/TARGET (never written) and grows build-fuzz/corpus/TARGET;
# crashes, timeouts and leaks land in build-fuzz/artifacts/TARGET/. An input worth keeping goes
# to fuzz/regressions/TARGET/ under a name that says what it does; ./test.sh replays that folder
# and the seeds with the normal build (fuzz/CMakeLists.txt). Defaults: -max_len=4096 (store:
# 65536) -timeout=10 -rss_limit_mb=2048 and the target's dictionary if it has one; later arguments
# win. Builds and runs at nice 10 (FUZZ_NICE) so that other work on the machine keeps its share.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
nice=(nice -n "${FUZZ_NICE:-10}")
targets=(config maze_layout csv sweep_file store)

usage() { sed -n '5,8s/^# \{0,1\}//p' "$0" >&2; exit 2; }
[ $# -ge 1 ] || usage
target=$1
shift
case $target in
  list) printf '%s\n' "${targets[@]}"; exit 0 ;;
  build) ;;
  *) printf '%s\n' "${targets[@]}" | grep -qx -- "$target" || { echo "fuzz: no target $target" >&2; usage; } ;;
esac

# clang and its runtimes (libFuzzer, the sanitizers); ./test.sh needs none of them.
source scripts/packages.sh  # the working folder is the source tree (above)
install_missing fuzz clang-14 libclang-rt-14-dev libfuzzer-14-dev

# The rest of soc (tests, benchmarks, the Python module) is left out: only the fuzz programs and
# the library they instrument are built here.
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSOC_FUZZ=ON \
  -DSOC_BUILD_TESTS=OFF -DSOC_BUILD_BENCH=OFF -DSOC_BUILD_PYTHON=OFF >/dev/null
if [ "$target" = build ]; then
  "${nice[@]}" cmake --build "$build" --target fuzz_all
  exit 0
fi
"${nice[@]}" cmake --build "$build" --target "fuzz_$target"

program=$build/fuzz/fuzz_$target
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# Only files after the target: run each once, as the replay test does, with the stack of any finding.
if [ $# -gt 0 ]; then
  all_files=1
  for a in "$@"; do [ -f "$a" ] || all_files=0; done
  if [ $all_files -eq 1 ]; then
    exec "${nice[@]}" "$program" "$@"
  fi
fi

mkdir -p "$build/corpus/$target" "$build/artifacts/$target"
defaults=(-max_len=4096 -timeout=10 -rss_limit_mb=2048 "-artifact_prefix=$build/artifacts/$target/")
[ -f "fuzz/dict/$target.dict" ] && defaults+=("-dict=fuzz/dict/$target.dict")
[ "$target" = store ] && defaults+=(-max_len=65536)  # a store of a few cells is 10-60 KiB
exec "${nice[@]}" "$program" "${defaults[@]}" "$@" "$build/corpus/$target" "fuzz/corpus/$target"
