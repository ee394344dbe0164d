#include "soc/experiments/compare.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "soc/core/comparison.hpp"
#include "soc/core/error.hpp"
#include "soc/core/stats.hpp"
#include "soc/io/csv.hpp"
#include "soc/experiments/maze.hpp"

namespace soc {
namespace {

TEST(Recovery, FirstEpochFromWhichEveryWindowPasses) {
  // Switch after epoch 3; shortest 10, so windows must average <= 15.
  const std::vector<int> steps = {10, 10, 10, 500, 100, 20, 12, 12, 14, 11, 13, 12};
  // Windows from epoch 6 (20,12,12,14,11: 13.8) on all pass; from epoch 5 (100,...) not.
  EXPECT_EQ(recovery_epochs(steps, 3, 10.0), std::optional<int>(3));  // epoch 6 - 3
  // A relapse late in the run: no epoch from which every later window passes.
  const std::vector<int> relapse = {10, 10, 10, 12, 12, 12, 12, 12, 12, 90, 90, 12};
  EXPECT_EQ(recovery_epochs(relapse, 3, 10.0), std::nullopt);
  // Never reaching the goal.
  const std::vector<int> stuck = {10, 10, 10, 5001, 5001, 5001, 5001, 5001, 5001};
  EXPECT_EQ(recovery_epochs(stuck, 3, 10.0), std::nullopt);
  // Recovered right away.
  const std::vector<int> fine = {10, 10, 10, 10, 10, 10, 10, 10};
  EXPECT_EQ(recovery_epochs(fine, 3, 10.0), std::optional<int>(1));
}

CompareConfig small(std::int64_t runs) {
  Config c = Config::from_file(find_data_file("configs/compare.toml"));
  c.set("run.runs=" + std::to_string(runs));
  return parse_compare_config(c);
}

TEST(Compare, ConfigurationHasEveryMazeAndAgent) {
  const CompareConfig c = small(1);
  ASSERT_EQ(c.mazes.size(), 4u);
  for (const CompareMaze& m : c.mazes) {
    EXPECT_EQ(m.schedule.layouts.size(), 2u) << m.name;
    EXPECT_GT(m.schedule.layouts[0].shortest_path(), 0) << m.name;
  }
  EXPECT_EQ(c.agents.size(), 7u);
  EXPECT_EQ(c.sweeps.size(), 7u);
  for (const SweepSpec& s : c.sweeps) EXPECT_FALSE(s.values.empty()) << s.agent;
}

TEST(Compare, MainParametersAreSetAndChecked) {
  const CompareConfig c = small(1);
  // Each agent's main parameter, by name, read back from the changed spec.
  const std::map<std::string, std::string> expected_name = {
      {"annealed-0.05", "floor"}, {"frustration", "leak"}, {"epsilon-greedy", "epsilon"}, {"meta", "mu"},
      {"meta-simple", "beta_scale"}, {"vdbe", "sigma"}, {"dyna-q+", "kappa"}};
  // The field behind each name is checked against the configuration reader for every agent type
  // (tests/agents/catalogue_test.cpp, MainParameterIsAKeyOfItsTable).
  const auto read_back = [](const AgentSpec& spec) { return main_value(spec); };
  ASSERT_EQ(c.agents.size(), expected_name.size());
  for (const NamedAgent& a : c.agents) {
    ASSERT_TRUE(expected_name.contains(a.name)) << a.name;
    EXPECT_EQ(main_parameter(a.spec), expected_name.at(a.name)) << a.name;
    EXPECT_NE(read_back(a.spec), 0.5) << a.name << ": pick a test value the configuration does not use";
    EXPECT_EQ(read_back(with_main_value(a.spec, 0.5)), 0.5) << a.name;
  }
  const auto eg = std::find_if(c.agents.begin(), c.agents.end(), [](const NamedAgent& a) { return a.name == "epsilon-greedy"; });
  EXPECT_EQ(std::get<EpsilonGreedySpec>(with_main_value(eg->spec, 0.3)).epsilon, 0.3);
  EXPECT_THROW(with_main_value(eg->spec, 1.5), std::invalid_argument);  // epsilon above 1
}

TEST(Compare, SameSeedSameBytesWhateverTheThreadCount) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("soc_compare_" + std::to_string(::getpid()));
  fs::remove_all(base);
  std::vector<std::string> tables;
  for (int threads : {1, 3}) {
    RunOptions o;
    o.runs = 3;
    o.threads = threads;
    o.quiet = true;
    o.figures = false;
    o.out = base / ("t" + std::to_string(threads));
    compare_experiment(o);
    std::string all;
    for (const char* f : {"curves.csv", "metrics.csv", "ranking.csv", "versus.csv"}) {
      std::ifstream in(o.out / f);
      all += std::string(std::istreambuf_iterator<char>(in), {});
    }
    tables.push_back(all);
  }
  EXPECT_FALSE(tables[0].empty());
  EXPECT_EQ(tables[0], tables[1]);
  fs::remove_all(base);
}

// versus.csv is the comparison statistics (soc/core/comparison.hpp) of runs.csv's post_mean_steps:
// recomputed here from runs.csv, each agent against the baseline, the same numbers.
TEST(Compare, VersusIsTheStatisticsOfThePerRunTable) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("soc_versus_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions o;
  o.runs = 6;
  o.quiet = true;
  o.figures = false;
  o.out = dir;
  o.sets = {"versus.baseline=\"dyna-q+\""};
  compare_experiment(o);
  const CsvTable runs = read_csv(dir / "runs.csv");
  const CsvTable versus = read_csv(dir / "versus.csv");
  std::map<std::pair<std::string, std::string>, std::vector<double>> post;  // (maze, agent) -> runs
  for (const auto& r : runs.rows) {
    post[{r[runs.column("maze")], r[runs.column("agent")]}].push_back(std::stod(r[runs.column("post_mean_steps")]));
  }
  ASSERT_EQ(versus.rows.size(), post.size());
  const auto num = [&](const std::vector<std::string>& r, const char* col) { return std::stod(r[versus.column(col)]); };
  for (const auto& r : versus.rows) {
    const std::string maze = r[versus.column("maze")], agent = r[versus.column("agent")];
    EXPECT_EQ(r[versus.column("baseline")], "dyna-q+");
    const std::vector<double>& x = post.at({maze, agent});
    const std::vector<double>& y = post.at({maze, "dyna-q+"});
    EXPECT_DOUBLE_EQ(num(r, "iqm"), interquartile_mean(x)) << maze << " " << agent;
    EXPECT_DOUBLE_EQ(num(r, "difference"), mean(x) - mean(y)) << maze << " " << agent;
    EXPECT_DOUBLE_EQ(num(r, "p_improvement"), probability_of_improvement(x, y, Better::kLower)) << maze << " " << agent;
    for (const char* s : {"iqm", "difference", "p_improvement"}) {  // an interval, of values the statistic can take
      const std::string lo = std::string(s) + "_low", hi = std::string(s) + "_high";
      EXPECT_LE(num(r, lo.c_str()), num(r, hi.c_str())) << maze << " " << agent << " " << s;
    }
    EXPECT_GE(num(r, "p_improvement_low"), 0.0);
    EXPECT_LE(num(r, "p_improvement_high"), 1.0);
    EXPECT_GE(num(r, "iqm_low"), *std::min_element(x.begin(), x.end()));
    EXPECT_LE(num(r, "iqm_high"), *std::max_element(x.begin(), x.end()));
    if (agent == "dyna-q+") {
      EXPECT_EQ(num(r, "difference"), 0.0);
      EXPECT_EQ(num(r, "p_improvement"), 0.5);
    }
  }
  fs::remove_all(dir);
}

TEST(Compare, BadConfigurationsNameTheKey) {
  for (const char* bad : {"agents.vdbe.sigma=0", "agents.meta.tau_long=10", "agents.epsilon-greedy.epsilon=2",
                          "agents.epsilon-greedy.type=\"boltzmann\"", "sweep.maze=\"nowhere\"",
                          "sweep.values.vdbe=[0.5, -1]", "mazes.blocking.switch_after=5",
                          "versus.baseline=\"nobody\""}) {
    Config c = Config::from_file(find_data_file("configs/compare.toml"));
    c.set(bad);
    try {
      parse_compare_config(c);
      ADD_FAILURE() << bad << ": no error";
    } catch (const ConfigError& e) {
      // The whole key, as the user wrote it.
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << bad << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace soc
