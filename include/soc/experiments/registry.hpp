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

/// `soc plot DIR`: redraws the figures of a soc output folder (an experiment's, or a
/// replicate folder's experiments). It reads only what soc writes, under names it
/// derives (the manifest's experiment, the CSV files of the folder), never a path
/// from the manifest; it draws in a private folder of its own and moves the figure
/// files into DIR by rename, so it never writes through a symlink or outside DIR.
/// Returns false when a figure could not be drawn (gnuplot missing or failing);
/// soc::ConfigError when DIR is not a soc output or its files are malformed.
bool redraw_figures(const std::filesystem::path& dir);

}  // namespace soc
