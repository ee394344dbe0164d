# The lockstep run engine (include/soc/engine/, src/engine/): many runs stepped together, one per
# SIMD lane, on an exponential and random streams whose bits do not depend on the SIMD target or
# the lane. It is part of soc_core, since the experiments run through it (maze_engine.hpp), and
# its header templates (include/soc/engine/*-inl.hpp) are public for code that writes its own
# vector kernels on the same foundations.
#
# Highway: Debian 12's libhwy-dev (1.0.3) ships a CMake package, hwy-config.cmake, with the
# imported targets hwy::hwy (the shared libhwy.so.1: CPU detection and the dispatch tables),
# hwy::hwy_contrib and hwy::hwy_test, and also a pkg-config file, libhwy.pc, with the same
# -DHWY_SHARED_DEFINE. The CMake package is used.
find_package(hwy 1.0.3 CONFIG REQUIRED)

target_sources(soc_core PRIVATE
  src/engine/dispatch.cpp
  src/engine/exp.cpp
  src/engine/random.cpp
  src/engine/maze_engine.cpp
)
# hwy/foreach_target.h re-includes the file named by HWY_TARGET_INCLUDE ("src/engine/exp.cpp"),
# found through this include path.
target_include_directories(soc_core PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(soc_core PUBLIC hwy::hwy)
# Required by the headers, not a tuning choice: the exponential and the uniform conversion are
# exact sequences of separately rounded operations, and Highway's AVX2 and AVX-512 targets enable
# FMA, so GCC's default -ffp-contract=fast would fuse a multiply and an add there but not on SSE4
# or HWY_SCALAR, and the lanes would no longer match exp_scalar. soc_core passes -ffp-contract=off
# on to everything built in this tree (CMakeLists.txt); code outside it that instantiates the
# -inl.hpp templates must compile with it too.
