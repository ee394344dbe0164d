// Fuzzes the configuration reader of every registered experiment (soc::experiments()): each input
// is read by each experiment as its command reads it (configs/<experiment>.toml are the seeds).
// A new experiment is fuzzed without an edit here.
#include <cstddef>
#include <cstdint>

#include "fuzz_common.hpp"
#include "soc/experiments/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const soc::ExperimentDef& e : soc::experiments()) {
    soc::fuzz::read_config(data, size, [&](soc::Config& config) { e.read_config(config); });
  }
  return 0;
}
