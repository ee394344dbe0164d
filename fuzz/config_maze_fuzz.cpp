// Fuzzes the maze experiment's configuration reader (configs/maze.toml is its seed).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/maze.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::read_config(data, size,
                         [](soc::Config& config) { return soc::parse_maze_config(config); });
  return 0;
}
