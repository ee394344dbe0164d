#include "soc/experiments/maze.hpp"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "soc/core/error.hpp"
#include "soc/io/csv.hpp"

namespace soc {
namespace {

MazeExperimentConfig paper(std::int64_t runs, std::uint64_t seed = 0) {
  Config c = Config::from_file(find_data_file("configs/maze.toml"));
  c.set("run.runs=" + std::to_string(runs));
  c.set("run.seed=" + std::to_string(seed));
  return parse_maze_config(c);
}

std::size_t agent_index(const MazeExperimentConfig& c, const std::string& name) {
  for (std::size_t i = 0; i < c.agents.size(); ++i) {
    if (c.agents[i].name == name) return i;
  }
  ADD_FAILURE() << "no agent " << name;
  return 0;
}

TEST(MazeExperiment, PaperConfigurationIsWhatThePaperSays) {
  const MazeExperimentConfig c = paper(1);
  EXPECT_EQ(c.epochs, 140);
  EXPECT_EQ(c.cap, 5000);
  EXPECT_EQ(c.schedule.switch_after, std::vector<int>{80});
  ASSERT_EQ(c.agents.size(), 4u);  // the paper's three and the constant-temperature control
  const auto& low = c.agents[agent_index(c, "annealed-0.001")];
  EXPECT_EQ(low.q_softmax().temperature.floor, 0.001);
  EXPECT_EQ(low.q_softmax().temperature.tau0, 9.0);
  EXPECT_EQ(low.q_softmax().temperature.decay, 0.9);
  EXPECT_EQ(c.agents[agent_index(c, "annealed-0.05")].q_softmax().temperature.floor, 0.05);
  const auto& control = c.agents[agent_index(c, "constant-0.1")];
  EXPECT_EQ(control.q_softmax().temperature.kind, TemperatureKind::kConstant);
  EXPECT_EQ(control.q_softmax().temperature.value, 0.1);
  const auto& f = c.agents[agent_index(c, "frustration")];
  EXPECT_EQ(f.name, "frustration");
  ASSERT_TRUE(f.q_softmax().controller.has_value());
  EXPECT_EQ(f.q_softmax().controller->frustration.leak, 1.0);
  EXPECT_EQ(f.q_softmax().outcomes[0], 0.1);
  EXPECT_EQ(f.q_softmax().outcomes[1], -0.5);
  EXPECT_EQ(f.q_softmax().outcomes[2], 10.0);
  EXPECT_EQ(f.q_softmax().q.gamma, 0.99);
}

// At 6 runs each agent is one task of the engine's pool, so the thread counts here move whole
// agents between threads; runs split between threads and batches within one agent are
// MazeEngine.WidthsAndThreadsGiveTheSameBytes (tests/engine/maze_engine_test.cpp).
TEST(MazeExperiment, SameSeedSameResultsWhateverTheThreadCount) {
  const MazeExperimentConfig c = paper(6);
  const MazeResults one = run_maze(c, 1);
  const MazeResults two = run_maze(c, 2);
  const MazeResults three = run_maze(c, 3);
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (std::size_t r = 0; r < 6; ++r) {
      EXPECT_EQ(one.runs[a][r].steps, two.runs[a][r].steps);
      EXPECT_EQ(one.runs[a][r].steps, three.runs[a][r].steps);
      EXPECT_EQ(one.runs[a][r].frustration_mean, two.runs[a][r].frustration_mean);
    }
  }
  const std::size_t f = agent_index(c, "frustration");
  const MazeResults other = run_maze(paper(6, 1), 2);
  EXPECT_NE(one.runs[f][0].steps, other.runs[f][0].steps);
  // A run does not depend on how many runs there are.
  const MazeResults four = run_maze(paper(5), 2);
  EXPECT_EQ(four.runs[f][4].steps, one.runs[f][4].steps);
  EXPECT_EQ(four.runs[f][4].frustration_mean, one.runs[f][4].frustration_mean);
}

TEST(MazeExperiment, TheReferenceEngineIsTheOneStepLoop) {
  // [run] engine = "reference": every run is soc::run_maze_once with the PCG64 stream of its key.
  MazeExperimentConfig c = paper(3);
  c.engine = EngineKind::kReference;
  const MazeResults r = run_maze(c, 2);
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (std::uint64_t i = 0; i < 3; ++i) {
      const MazeRun once = run_maze_once(c.schedule, c.cap, c.rewards, c.epochs, c.agents[a],
                                         Rng(stream_key(c.run.seed, "maze", c.agents[a].name, i)));
      EXPECT_EQ(once.steps, r.runs[a][i].steps) << c.agents[a].name;
      EXPECT_EQ(once.frustration_mean, r.runs[a][i].frustration_mean) << c.agents[a].name;
    }
  }
  // The engine's runs, in float lanes (the default) and in double lanes, are other runs of the
  // same agents.
  c.engine = EngineKind::kLanes;
  const MazeResults lanes = run_maze(c, 2);
  EXPECT_NE(lanes.runs[0][0].steps, r.runs[0][0].steps);
  EXPECT_EQ(MazeExperimentConfig{}.engine, EngineKind::kFloatLanes);
  c.engine = EngineKind::kFloatLanes;
  const MazeResults floats = run_maze(c, 2);
  EXPECT_NE(floats.runs[0][0].steps, r.runs[0][0].steps);
  EXPECT_NE(floats.runs[0][0].steps, lanes.runs[0][0].steps);
}

TEST(MazeExperiment, EveryAgentLearnsTheFirstMaze) {
  const MazeExperimentConfig c = paper(10);
  const MazeResults r = run_maze(c, 2);
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    // Early epochs are long, the last epochs before the switch near the shortest path (12).
    EXPECT_GT(mean_steps(r, a, 1, 3), 60.0) << c.agents[a].name;
    EXPECT_LT(mean_steps(r, a, 61, 80), 18.0) << c.agents[a].name;
  }
}

TEST(MazeExperiment, FrustrationAgentRelearnsAfterTheSwitch) {
  const MazeExperimentConfig c = paper(10);
  const MazeResults r = run_maze(c, 2);
  const std::size_t f = agent_index(c, "frustration");
  const std::size_t low = agent_index(c, "annealed-0.001");
  // The switch blocks the learned path: the first epochs after it are long ...
  EXPECT_GT(mean_steps(r, f, 81, 83), 1000.0);
  // ... and the frustration agent finds the new path, near the shortest (12).
  EXPECT_LT(mean_steps(r, f, 121, 140), 24.0);
  // The almost greedy annealed agent stays stuck.
  EXPECT_GT(capped_fraction(r, low, 81, 140, c.cap), 0.9);
}

TEST(MazeExperiment, ClaimsAtAReducedRunCount) {
  const MazeExperimentConfig c = paper(30);
  const std::vector<Claim> claims = maze_claims(c, run_maze(c, 2));
  ASSERT_EQ(claims.size(), 8u);  // M1 for each of the 4 agents, M2, M3, M4, M5
  // The paper's maze statements this model reproduces, and the two it does not (docs/results.md):
  // annealed-0.05 stays stuck after the switch (M5), so the frustration agent is far more than
  // "slightly" faster (M4, a ratio of about 0.2 against the band [0.5, 1]).
  for (const Claim& claim : claims) {
    EXPECT_EQ(claim.kind, ClaimKind::kTest) << claim.id;
    EXPECT_FALSE(claim.paper.empty()) << claim.id;
    const bool finding = claim.id == "M4" || claim.id == "M5";
    EXPECT_EQ(claim.pass(), !finding) << claim.id << ": measured " << claim.value << ", threshold " << claim.threshold;
    if (claim.id == "M4") {
      EXPECT_EQ(claim.comparison, Comparison::kWithin);
      EXPECT_EQ(claim.threshold, 0.5);
      EXPECT_EQ(claim.threshold_high, 1.0);
      EXPECT_LT(claim.value, 0.5);
    }
  }
}

TEST(MazeExperiment, TablesHaveOneRowPerObservation) {
  const MazeExperimentConfig c = paper(3);
  const MazeResults r = run_maze(c, 2);
  const auto dir = std::filesystem::temp_directory_path() / ("soc_tables_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_maze_tables(dir, c, r);
  const CsvTable steps = read_csv(dir / "steps.csv");
  EXPECT_EQ(steps.header, (std::vector<std::string>{"agent", "run", "epoch", "steps", "reached", "frustration_mean",
                                                    "regime"}));
  EXPECT_EQ(steps.rows.size(), 4u * 3u * 140u);
  const CsvTable summary = read_csv(dir / "summary.csv");
  EXPECT_EQ(summary.header, (std::vector<std::string>{"agent", "epoch", "mean", "ci_low", "ci_high", "median",
                                                      "capped_fraction"}));
  EXPECT_EQ(summary.rows.size(), 4u * 140u);
  for (const auto& row : summary.rows) {
    const double mean = std::stod(row[2]);
    EXPECT_LE(std::stod(row[3]), mean);
    EXPECT_GE(std::stod(row[4]), mean);
  }
  std::filesystem::remove_all(dir);
}

TEST(MazeExperiment, ConfigErrorsNameTheKey) {
  Config c = Config::from_file(find_data_file("configs/maze.toml"));
  c.set("agents.frustration.laek=0.5");
  try {
    parse_maze_config(c);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key agents.frustration.laek"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leak"), std::string::npos) << e.what();
  }
  Config d = Config::from_file(find_data_file("configs/maze.toml"));
  d.set("agents.frustration.floor=0");
  EXPECT_THROW(parse_maze_config(d), ConfigError);
  Config e = Config::from_file(find_data_file("configs/maze.toml"));
  e.set("maze.switch_after=[200]");
  EXPECT_THROW(parse_maze_config(e), ConfigError);
}

}  // namespace
}  // namespace soc
