// Fuzzes the infants experiment's configuration reader (configs/infants.toml is its seed).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/infants.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::read_config(data, size,
                         [](soc::Config& config) { return soc::parse_infants_config(config); });
  return 0;
}
