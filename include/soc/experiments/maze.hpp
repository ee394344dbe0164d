#pragma once
// The paper's changing-maze experiment (Grzyb et al. 2011, "Frustration and
// exploration", Figs. 4 and 5).
//
// Each agent learns a maze for `epochs` epochs; an epoch ends at the goal or
// after `cap` steps, recorded as cap + 1. The layout switches by the schedule
// (paper: M1, then M2 after epoch 80; 140 epochs; cap 5000). Every (agent, run)
// is an independent task with its own random stream, derived from
// (seed, "maze", agent name, run index).
//
// Claims (checked from the data; shortest paths from the maze files):
//   M1  every agent's mean steps over the 20 epochs before the switch <= 1.5 x shortest(M1)
//   M2  annealed-0.001 hits the cap in >= 90% of the epochs after the switch
//   M3  frustration's mean steps over the last 20 epochs <= 2 x shortest(M2)
//   M4  frustration's mean steps after the switch <= annealed-0.05's
#include <filesystem>
#include <string>
#include <vector>

#include "soc/core/regime.hpp"
#include "soc/envs/maze.hpp"
#include "soc/agents/catalogue.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/experiment.hpp"

namespace soc {

class Progress;

struct MazeExperimentConfig {
  MazeSchedule schedule;
  int epochs = 140;
  int cap = 5000;
  MazeRewards rewards{};
  std::vector<NamedAgent> agents;
  RunSettings run{};
  EngineKind engine = EngineKind::kFloatLanes;  ///< [run] engine (soc::read_engine)
  int trace_runs = 0;      ///< [output] trace_runs: every step of runs 0..N-1 of each agent (trace.csv)
  std::string family;      ///< [maze] family: a generated maze (maze_seed, rows, cols) instead of layouts
};

/// [run] engine of the maze, compare and continuing configurations: "float" (the engine's float
/// lanes, soc::engine::EngineOptions::float_lanes, the default), "double" (its double lanes, which
/// the engine's oracle tests check bit for bit) or "reference" (every run through the one-step API,
/// soc::run_maze_once); "lanes", the double lanes' name before the float lanes, is read as "double".
EngineKind read_engine(ConfigSection run);

/// Reads the whole configuration and rejects unknown keys (soc::ConfigError).
MazeExperimentConfig parse_maze_config(Config& config);

/// The layouts of a [maze] section, as soc maze and soc continuing read them: `layouts` (files,
/// `default_files` when absent) or a generated changing maze (`family`, `maze_seed`, `rows`,
/// `cols`; `family` is set to its name, or empty), checked to be of one size.
void read_maze_layouts(ConfigSection maze, const std::vector<std::string>& default_files, MazeSchedule& schedule,
                       std::string& family);

struct MazeResults {
  std::vector<std::vector<MazeRun>> runs;  ///< [agent][run]
  std::vector<std::vector<std::vector<MazeTraceStep>>> traces;  ///< [agent][run < trace_runs][step]
};

MazeResults run_maze(const MazeExperimentConfig& config, int threads, Progress* progress = nullptr);

/// Mean steps of one agent over epochs [first, last] (1-based, inclusive), over all runs.
double mean_steps(const MazeResults& r, std::size_t agent, int first, int last);
/// Fraction of (run, epoch) pairs in [first, last] that hit the cap.
double capped_fraction(const MazeResults& r, std::size_t agent, int first, int last, int cap);

std::vector<Claim> maze_claims(const MazeExperimentConfig& config, const MazeResults& results);

/// Writes layouts.csv, steps.csv and summary.csv into `dir` (the bootstrap intervals on
/// `threads` threads; the bytes do not depend on it).
void write_maze_tables(const std::filesystem::path& dir, const MazeExperimentConfig& config,
                       const MazeResults& results, int threads = 1);

/// Draws fig5.svg and fig5.png from dir/summary.csv and dir/manifest.json (or
/// from `config` when given). Returns false when gnuplot is missing.
bool plot_maze(const std::filesystem::path& dir);

/// The `soc maze` command.
ExperimentResult maze_experiment(const RunOptions& options);
/// Everything soc knows of the experiment (experiment.hpp), for the registry.
const ExperimentDef& maze_definition();

}  // namespace soc
