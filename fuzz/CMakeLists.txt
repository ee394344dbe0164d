# Fuzz targets: the readers of what a user hands soc (docs/robustness.md).
#
# With SOC_FUZZ=ON (clang only; scripts/fuzz.sh configures it in build-fuzz) each target is a
# libFuzzer program, fuzz_<target>, and soc_core (and soc_sweep) is built with the same sanitizers
# and with coverage for libFuzzer. Otherwise, when the tests are built, each target is linked with
# replay_main.cpp into fuzz_replay_<target>, and ctest runs it over the target's seed corpus and
# every input that ever failed (corpus/<target>, regressions/<target>): no clang, no libFuzzer.
set(SOC_FUZZ_TARGETS
  config
  maze_layout
  csv
  sweep_file
  store
)
# The targets that read what soc sweep reads also link soc_sweep (instrumented as soc_core is).
set(SOC_FUZZ_SWEEP_TARGETS sweep_file store)

if(SOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SOC_FUZZ needs clang and libFuzzer: configure with CXX=clang++-14 (scripts/fuzz.sh does)")
  endif()
  # Undefined behaviour aborts like a memory error does, so libFuzzer keeps the input.
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(soc_core PRIVATE ${sanitizers} -fsanitize=fuzzer-no-link)
  # Whatever links the instrumented library needs the sanitizer runtimes; not part of an install.
  target_link_options(soc_core INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)
  target_compile_options(soc_sweep PRIVATE ${sanitizers} -fsanitize=fuzzer-no-link)
  set(programs)
  foreach(target IN LISTS SOC_FUZZ_TARGETS)
    list(APPEND programs fuzz_${target})
    add_executable(fuzz_${target} ${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE soc::core)
    if(target IN_LIST SOC_FUZZ_SWEEP_TARGETS)
      target_link_libraries(fuzz_${target} PRIVATE soc_sweep)
    endif()
    target_compile_definitions(fuzz_${target} PRIVATE SOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(fuzz_${target} PRIVATE ${sanitizers} -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  add_custom_target(fuzz_all DEPENDS ${programs})
elseif(SOC_BUILD_TESTS)
  foreach(target IN LISTS SOC_FUZZ_TARGETS)
    add_executable(fuzz_replay_${target} ${target}_fuzz.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${target} PRIVATE soc::core)
    if(target IN_LIST SOC_FUZZ_SWEEP_TARGETS)
      target_link_libraries(fuzz_replay_${target} PRIVATE soc_sweep)
    endif()
    target_compile_definitions(fuzz_replay_${target} PRIVATE SOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(fuzz_replay_${target} PRIVATE -Wall -Wextra -Wpedantic)
    add_test(NAME fuzz_replay_${target}
             COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  endforeach()
endif()
