#pragma once
// The continuing protocol of Sutton & Barto's blocking and shortcut mazes (Reinforcement
// Learning: An Introduction, 2nd ed., Examples 8.2 and 8.3, Figs. 8.4 and 8.5), for any maze soc
// reads: each run is a given number of agent steps; an epoch runs from the start to the goal with
// no cap, and the next begins at once; the layout changes after a given step of the run, inside an
// epoch if that is where it falls. What is measured is the cumulative number of goals reached
// against the step (the cumulative reward, with the book's reward of 1 at the goal and 0
// elsewhere), its mean and 95% band over runs.
//
//   soc continuing --config configs/sutton_barto_blocking.toml
//
// Configuration ([maze] as soc maze's for the layouts, rewards and families):
//   [maze] steps               agent steps of a run (the book: 3000 blocking, 6000 shortcut)
//          switch_after_steps  layout i+1 takes over after step switch_after_steps[i] of the run
//   [output] every             cumulative.csv has a row every `every` steps (and the last step)
//
// Tables: layouts.csv, episodes.csv (every epoch that reached the goal: its steps and the step of
// the run it ended at), runs.csv (per run: goals in all, before and after the first switch),
// cumulative.csv (per agent and step: mean goals so far and its 95% bootstrap interval), versus.csv
// (each agent against [versus] baseline, default "dyna-q+": interquartile mean, difference of mean
// goals and probability of improvement, each with its 95% interval).
// Claim (beyond the paper; skipped without both agents): C1, Dyna-Q+ ends a run with more goals
// than Dyna-Q (the agents named "dyna-q+" and "dyna-q"), as both of the book's figures show.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "soc/agents/catalogue.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/envs/maze.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/experiment.hpp"

namespace soc {

class Progress;

struct ContinuingConfig {
  MazeSchedule schedule;  ///< switching by steps (switch_after_steps)
  std::int64_t steps = 3000;
  MazeRewards rewards{.move = 0.0, .bump = 0.0, .goal = 1.0};
  std::vector<NamedAgent> agents;
  RunSettings run{};
  EngineKind engine = EngineKind::kFloatLanes;  ///< [run] engine (soc::read_engine)
  std::int64_t every = 10;   ///< [output] every: the step between rows of cumulative.csv
  std::string family;        ///< [maze] family, or empty for layout files
  std::string baseline;      ///< [versus] baseline: versus.csv compares every agent with it
};

/// Reads the whole configuration and rejects unknown keys (soc::ConfigError).
ContinuingConfig parse_continuing_config(Config& config);

struct ContinuingResults {
  std::vector<std::vector<MazeRun>> runs;  ///< [agent][run]: the epochs that reached the goal
};

ContinuingResults run_continuing(const ContinuingConfig& config, int threads, Progress* progress = nullptr);

/// Goals of a run reached within its first `step` steps.
std::int64_t goals_by(const MazeRun& run, std::int64_t step);

std::vector<Claim> continuing_claims(const ContinuingConfig& config, const ContinuingResults& results);
void write_continuing_tables(const std::filesystem::path& dir, const ContinuingConfig& config,
                             const ContinuingResults& results, int threads = 1);
/// Draws cumulative.svg and .png (the layout of the book's Figs. 8.4 and 8.5) from dir's
/// cumulative.csv and manifest.json. Returns false when gnuplot is missing.
bool plot_continuing(const std::filesystem::path& dir);

ExperimentResult continuing_experiment(const RunOptions& options);
const ExperimentDef& continuing_definition();

}  // namespace soc
