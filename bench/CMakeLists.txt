find_package(benchmark REQUIRED)
add_executable(soc_bench maze_bench.cpp)
target_link_libraries(soc_bench PRIVATE soc::core benchmark::benchmark)
