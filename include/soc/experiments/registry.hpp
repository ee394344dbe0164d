#pragma once
// Experiments registered by name: `soc <name>` runs one, `soc plot DIR` redraws
// the figures of an output folder from its CSV files. Each experiment's source defines its
// soc::ExperimentDef (experiment.hpp); registry.cpp lists them, one line each (registration is
// explicit, so a static library cannot drop it).
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "soc/experiments/common.hpp"
#include "soc/experiments/experiment.hpp"

namespace soc {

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
