// Conformance of every registered experiment (soc::experiments()): each definition is complete,
// its configuration reads, prints and reads back, a bad key is named, and a short run writes
// every table its definition names. A new experiment is tested here without being listed.
#include "soc/experiments/registry.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "soc/io/csv.hpp"
#include "support.hpp"

namespace soc {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const ExperimentDef& e : experiments()) out.push_back(e.name);
  return out;
}

class Experiments : public ::testing::TestWithParam<std::string> {
 protected:
  [[nodiscard]] const ExperimentDef& def() const { return find_experiment(GetParam()); }
  [[nodiscard]] std::string printed(const RunOptions& base) const {
    RunOptions o = base;
    o.print_config = true;
    return def().run(o).printed_config;
  }
};

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST_P(Experiments, DefinitionIsComplete) {
  const ExperimentDef& e = def();
  EXPECT_FALSE(e.summary.empty());
  EXPECT_TRUE(e.run && e.plot && e.read_config);
  EXPECT_FALSE(e.tables.runs.empty());
  EXPECT_FALSE(e.tables.summary.empty());
  EXPECT_FALSE(e.metric.column.empty());
  EXPECT_FALSE(e.metric.group.empty());
  EXPECT_FALSE(e.python.summary.empty());
  EXPECT_FALSE(e.python.per_run.empty());
  // Its default configuration is shipped, and the fuzz target's seed corpus has it
  // (fuzz/seed_corpus.sh: regenerate it after adding an experiment).
  EXPECT_TRUE(fs::exists(find_data_file(e.default_config))) << e.default_config;
  const fs::path corpus = fs::path(SOC_SOURCE_DIR) / "fuzz" / "corpus" / "config";
  EXPECT_TRUE(fs::exists(corpus / (e.name + "-shipped.toml"))) << corpus;
}

TEST_P(Experiments, DefaultConfigurationReadsWithEveryKeyKnown) {
  Config config = Config::from_file(find_data_file(def().default_config));
  def().read_config(config);
  EXPECT_NO_THROW(config.check_unknown());
}

TEST_P(Experiments, ABadKeyIsNamed) {
  RunOptions o;
  o.sets = {"run.no_such_key=1"};
  const std::string message = testing::config_error([&] { (void)printed(o); });
  EXPECT_NE(message.find("run.no_such_key"), std::string::npos) << message;
}

TEST_P(Experiments, PrintedConfigReadsBackTheSame) {
  const std::string first = printed({});
  ASSERT_FALSE(first.empty());
  const fs::path dir = testing::scratch_dir("registry_" + GetParam());
  std::ofstream(dir / "printed.toml") << first;
  RunOptions o;
  o.config = dir / "printed.toml";
  EXPECT_EQ(printed(o), first);
  fs::remove_all(dir);
}

// Two runs write every table the definition names (the sweep stores them, Python returns them),
// and the runs table has the report's metric columns.
TEST_P(Experiments, ARunWritesTheTablesItsDefinitionNames) {
  const ExperimentDef& e = def();
  const fs::path dir = testing::scratch_dir("registry_run_" + e.name);
  RunOptions o;
  o.runs = 2;
  o.threads = 2;
  o.quiet = true;
  o.figures = false;
  o.force = true;
  o.out = dir / "out";
  const ExperimentResult r = e.run(o);
  std::vector<std::string> files = {e.tables.runs, e.tables.summary, e.python.summary + ".csv",
                                    e.python.per_run + ".csv", "claims.csv", "manifest.json"};
  if (!e.tables.epochs.empty()) files.push_back(e.tables.epochs);
  for (const std::string& f : files) EXPECT_TRUE(fs::exists(r.out / f)) << f;
  const std::string header = "," + first_line(r.out / e.tables.runs) + ",";
  for (const std::string& column : {e.metric.column, e.metric.group, e.metric.panel}) {
    if (!column.empty()) EXPECT_NE(header.find("," + column + ","), std::string::npos) << column << " in " << header;
  }
  fs::remove_all(dir);
}

TEST(Experiments, NamesAreUnique) {
  std::vector<std::string> n = names();
  std::sort(n.begin(), n.end());
  EXPECT_EQ(std::adjacent_find(n.begin(), n.end()), n.end());
  EXPECT_THROW((void)find_experiment("no-such-experiment"), ConfigError);
}

INSTANTIATE_TEST_SUITE_P(Registry, Experiments, ::testing::ValuesIn(names()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
}  // namespace soc
