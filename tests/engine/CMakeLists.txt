# soc_engine_tests: the engine foundations and the lockstep maze engine, apart from soc_tests
# (in soc_core, with the scalar engine it is compared with).
#
# The vector tests are compiled for every Highway target (hwy/foreach_target.h) and run, one
# gtest parameter per target, on every target this CPU supports. HWY_WANT_AVX3_DL adds Highway's
# AVX3_DL target (Ice Lake / Zen 4 AVX-512 extensions), which 1.0.3 leaves out by default, so
# that it is tested too on machines that have it.
add_executable(soc_engine_tests
  exp_test.cpp
  exp_vector_test.cpp
  exp_float_test.cpp
  log_test.cpp
  random_test.cpp
  stream_quality_test.cpp
  random_vector_test.cpp
  xoshiro_test.cpp
  maze_engine_test.cpp
  oracle/oracle.cpp
  oracle/oracle_epsilon_greedy.cpp
  oracle/oracle_float.cpp
  oracle/oracle_meta.cpp
  oracle/oracle_q_softmax.cpp
  oracle/oracle_vdbe.cpp
)
target_link_libraries(soc_engine_tests PRIVATE soc::core GTest::gtest_main)
target_include_directories(soc_engine_tests PRIVATE ${PROJECT_SOURCE_DIR})  # for HWY_TARGET_INCLUDE
target_compile_definitions(soc_engine_tests PRIVATE HWY_WANT_AVX3_DL)
target_compile_options(soc_engine_tests PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(soc_engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
