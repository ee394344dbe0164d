#pragma once
// Experiments registered by name: `soc <name>` runs one, `soc plot DIR` redraws
// the figures of an output folder from its CSV files. Adding an experiment is one
// new file in experiments/ plus one line in registry.cpp (registration is
// explicit, so a static library cannot drop it).
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "soc/experiments/common.hpp"

namespace soc {

struct ExperimentDef {
  std::string name;
  std::string summary;         ///< one line for --help
  std::string default_config;  ///< relative to the data folder, e.g. configs/maze.toml
  std::function<ExperimentResult(const RunOptions&)> run;
  std::function<bool(const std::filesystem::path&)> plot;
  bool from_paper = true;  ///< false: an experiment beyond the paper (its own section of the report)
  bool in_replicate = true;  ///< run by soc replicate
};

const std::vector<ExperimentDef>& experiments();
/// Throws soc::ConfigError listing the known experiments.
const ExperimentDef& find_experiment(std::string_view name);

}  // namespace soc
