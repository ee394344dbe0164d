// Fuzzes the compare experiment's configuration reader (configs/compare.toml is its seed).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::read_config(data, size,
                         [](soc::Config& config) { return soc::parse_compare_config(config); });
  return 0;
}
