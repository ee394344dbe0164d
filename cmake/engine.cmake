# soc_engine: the lockstep run engine (one run per SIMD lane) and its foundations: an exponential
# and random streams whose bits do not depend on the SIMD target or the lane, and the maze engine
# built on them (maze_engine.hpp). Header templates for Highway code
# (include/soc/engine/*-inl.hpp) plus a few dynamically dispatched entry points.
#
# Highway: Debian 12's libhwy-dev (1.0.3) ships a CMake package, hwy-config.cmake, with the
# imported targets hwy::hwy (the shared libhwy.so.1: CPU detection and the dispatch tables),
# hwy::hwy_contrib and hwy::hwy_test, and also a pkg-config file, libhwy.pc, with the same
# -DHWY_SHARED_DEFINE. The CMake package is used.
find_package(hwy 1.0.3 CONFIG REQUIRED)

add_library(soc_engine STATIC
  src/engine/dispatch.cpp
  src/engine/exp.cpp
  src/engine/random.cpp
  src/engine/maze_engine.cpp
)
add_library(soc::engine ALIAS soc_engine)
set_target_properties(soc_engine PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME engine)
target_compile_features(soc_engine PUBLIC cxx_std_20)
target_include_directories(soc_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# hwy/foreach_target.h re-includes the file named by HWY_TARGET_INCLUDE ("src/engine/exp.cpp"),
# found through this include path.
target_include_directories(soc_engine PRIVATE ${PROJECT_SOURCE_DIR})
# soc_core for the types the maze engine shares with the scalar engine (MazeSchedule, QSoftmaxSpec,
# MazeRun, stream_key, parallel_for). No cycle: soc_core does not link soc_engine.
target_link_libraries(soc_engine PUBLIC hwy::hwy soc::core)
target_compile_options(soc_engine PRIVATE -fno-math-errno -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${SOC_WARNINGS_AS_ERRORS}>:-Werror>)
# Required by the headers, not a tuning choice: the exponential and the uniform conversion are
# exact sequences of separately rounded operations, and Highway's AVX2 and AVX-512 targets enable
# FMA, so GCC's default -ffp-contract=fast would fuse a multiply and an add there but not on SSE4
# or HWY_SCALAR, and the lanes would no longer match exp_scalar. PUBLIC: the vector code is
# templates instantiated in the code that uses them.
target_compile_options(soc_engine PUBLIC -ffp-contract=off)
