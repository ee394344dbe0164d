// Fuzzes the reaching experiment's configuration reader (configs/reaching.toml is its seed).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/reaching.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::read_config(data, size,
                         [](soc::Config& config) { return soc::parse_reaching_config(config); });
  return 0;
}
