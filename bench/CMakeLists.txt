find_package(benchmark REQUIRED)
add_executable(soc_bench maze_bench.cpp)
target_link_libraries(soc_bench PRIVATE soc::core benchmark::benchmark)

# The engine foundations: exponential and random streams, scalar and per Highway target.
add_executable(soc_engine_bench engine_bench.cpp)
target_link_libraries(soc_engine_bench PRIVATE soc::core benchmark::benchmark)
# The project root for HWY_TARGET_INCLUDE ("bench/engine_bench.cpp"); pcg-cpp for the PCG64 baseline.
target_include_directories(soc_engine_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(soc_engine_bench SYSTEM PRIVATE ${PCG_INCLUDE_DIR})

# The lockstep maze engine (maze_engine.hpp) against the scalar soc::run_maze_once.
add_executable(soc_maze_engine_bench maze_engine_bench.cpp)
target_link_libraries(soc_maze_engine_bench PRIVATE soc::core benchmark::benchmark)

# soc sweep: a cell against the store's transaction for it.
add_executable(soc_sweep_bench sweep_bench.cpp)
target_link_libraries(soc_sweep_bench PRIVATE soc_sweep SQLite::SQLite3 benchmark::benchmark)
