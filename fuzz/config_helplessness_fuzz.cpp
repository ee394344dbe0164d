// Fuzzes the helplessness experiment's configuration reader (configs/helplessness.toml is its
// seed).
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/helplessness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::read_config(
      data, size, [](soc::Config& config) { return soc::parse_helplessness_config(config); });
  return 0;
}
