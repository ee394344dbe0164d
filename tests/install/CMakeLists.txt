# A project of a user's own that uses soc through its installed CMake package:
#   find_package(soc) and target_link_libraries(... soc::core).
# Built by tests/install/install_test.sh against a fresh `cmake --install` of soc.
cmake_minimum_required(VERSION 3.20)
project(soc_consumer LANGUAGES CXX)
find_package(soc 0.1 REQUIRED)
add_executable(bandit ${SOC_EXAMPLE_SOURCE})
target_compile_features(bandit PRIVATE cxx_std_20)
target_link_libraries(bandit PRIVATE soc::core)
