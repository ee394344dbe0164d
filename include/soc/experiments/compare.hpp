#pragma once
// `soc compare`: every agent on every changing maze, the same work for each.
//
// For each maze (a schedule of two layouts) and agent, --runs independent runs;
// per run, from its steps per epoch (S = the epoch after which the maze changes,
// sp = the new layout's shortest path):
//
//   pre        mean steps over the 20 epochs up to S
//   recovery   epochs after S until the first epoch e from which every 5-epoch
//              window (e..e+4, e+1..e+5, ...) has a mean <= 1.5 sp; "never" when
//              there is none, counted and reported separately
//   capped     fraction of epochs after S that hit the cap
//   auc        steps summed over the epochs after S (area under the curve)
//
// each with a 95% bootstrap interval over runs; agents are ranked per maze by auc
// (lower is better) and overall by their mean rank. --sweep runs each agent's
// main parameter over a grid on one maze, so that no agent wins by tuning.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "soc/envs/maze.hpp"
#include "soc/agents/catalogue.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/experiment.hpp"

namespace soc {

struct CompareMaze {
  std::string name;
  MazeSchedule schedule;
  int epochs = 140;
  int cap = 5000;
};

struct SweepSpec {
  std::string agent;
  std::string parameter;        ///< the agent type's main parameter
  std::vector<double> values;
};

struct CompareConfig {
  std::vector<CompareMaze> mazes;
  MazeRewards rewards{};
  std::vector<NamedAgent> agents;
  std::string sweep_maze;
  std::int64_t sweep_runs = 50;
  std::vector<SweepSpec> sweeps;
  RunSettings run{};
  EngineKind engine = EngineKind::kFloatLanes;  ///< [run] engine (soc::read_engine)
  /// [versus] baseline: the agent every other is compared with in versus.csv (default: the paper's
  /// frustration agent when the configuration has one, else its first agent).
  std::string baseline;
};

CompareConfig parse_compare_config(Config& config);

ExperimentResult compare_experiment(const RunOptions& options);
/// Everything soc knows of the experiment (experiment.hpp), for the registry.
const ExperimentDef& compare_definition();
bool plot_compare(const std::filesystem::path& dir);

}  // namespace soc
