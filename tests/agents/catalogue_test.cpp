// Conformance of every agent type of the catalogue (agents/catalogue.hpp), OpenSpiel-style: the
// suite is typed over soc::AgentSpec's alternatives, so a type added to the catalogue is tested
// here without being listed.
#include "soc/agents/catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "soc/engine/maze_run.hpp"
#include "soc/envs/maze.hpp"
#include "soc/experiments/common.hpp"
#include "support.hpp"

namespace soc {
namespace {

template <class V>
struct TypesOf;
template <class... T>
struct TypesOf<std::variant<T...>> {
  using type = ::testing::Types<T...>;
};

struct TypeName {
  template <class S>
  static std::string GetName(int /*index*/) {
    std::string n(AgentType<S>::name);
    std::replace_if(n.begin(), n.end(), [](char c) { return c == '-' || c == '+'; }, '_');
    return n;
  }
};

template <class S>
class Catalogue : public ::testing::Test {
 protected:
  using Type = AgentType<S>;
  // The table [agents.x] with `type` and the given lines.
  static std::string table(const std::string& lines = "") {
    return fmt::format("[agents.x]\ntype = \"{}\"\n{}", Type::name, lines);
  }
  // The spec the text's [agents.x] gives, every key checked; with `printed`, the resolved
  // configuration (--print-config's text).
  static AgentSpec read(const std::string& text, std::string* printed = nullptr) {
    Config config = Config::from_string(text, "catalogue_test.toml");
    const AgentSpec spec = parse_agent(config.root().section("agents").section("x"), maze_outcome_events());
    config.check_unknown();
    if (printed != nullptr) *printed = config.resolved_toml();
    return spec;
  }
};
TYPED_TEST_SUITE(Catalogue, TypesOf<AgentSpec>::type, TypeName);

TYPED_TEST(Catalogue, ReadsItsTypeAndBuilds) {
  const AgentSpec spec = TestFixture::read(TestFixture::table());
  EXPECT_TRUE(std::holds_alternative<TypeParam>(spec));
  EXPECT_EQ(agent_type(spec), TestFixture::Type::name);
  EXPECT_NE(std::find(agent_types().begin(), agent_types().end(), TestFixture::Type::name), agent_types().end());
  const auto agent = make_agent(spec, 7, 4);
  EXPECT_EQ(agent->q().states(), 7);
  EXPECT_EQ(agent->q().actions(), 4);
  EXPECT_GE(work_per_step(spec), 1.0);
}

TYPED_TEST(Catalogue, ABadKeyIsNamed) {
  const std::string message =
      testing::config_error([] { (void)TestFixture::read(TestFixture::table("no_such_key = 1\n")); });
  EXPECT_NE(message.find("agents.x.no_such_key"), std::string::npos) << message;
  EXPECT_NE(message.find("catalogue_test.toml:3"), std::string::npos) << message;
}

// --print-config writes what was read, defaults included; read back, it prints the same.
TYPED_TEST(Catalogue, PrintedConfigReadsBackTheSame) {
  std::string printed;
  (void)TestFixture::read(TestFixture::table(), &printed);
  EXPECT_NE(printed.find(fmt::format("type = '{}'", TestFixture::Type::name)), std::string::npos) << printed;
  std::string again;
  (void)TestFixture::read(printed, &again);
  EXPECT_EQ(again, printed);
}

// The main parameter `soc compare --sweep` varies is a key of the agent's table and the field
// main_value reads and with_main_value sets.
TYPED_TEST(Catalogue, MainParameterIsAKeyOfItsTable) {
  const AgentSpec defaults = TestFixture::read(TestFixture::table());
  const std::string key(main_parameter(defaults));
  const double v = main_value(defaults) > 0.0 ? main_value(defaults) / 2.0 : 0.25;
  const AgentSpec set = TestFixture::read(TestFixture::table(fmt::format("{} = {}\n", key, v)));
  EXPECT_EQ(main_value(set), v) << key;
  EXPECT_EQ(main_value(with_main_value(defaults, v)), v) << key;
  EXPECT_THROW((void)with_main_value(defaults, -1.0), std::invalid_argument) << key << " = -1";
}

TYPED_TEST(Catalogue, EveryAliasIsThisTypeWithAKeyOfItsTable) {
  for (const AgentAlias& alias : TestFixture::Type::aliases) {
    const auto found = find_agent_name(alias.name);
    ASSERT_TRUE(found) << alias.name;
    EXPECT_EQ(found->type, TestFixture::Type::name);
    const AgentSpec spec = TestFixture::read(TestFixture::table(fmt::format("{} = {}\n", alias.key, alias.value)));
    EXPECT_TRUE(std::holds_alternative<TypeParam>(spec)) << alias.name;
  }
  const auto self = find_agent_name(TestFixture::Type::name);
  ASSERT_TRUE(self);
  EXPECT_EQ(self->type, TestFixture::Type::name);
}

// With its defaults, every agent learns a static maze: over its last 10 of 60 epochs, 5 runs, the
// mean is within twice the shortest path (12 steps on M1).
TYPED_TEST(Catalogue, LearnsAStaticMazeWithItsDefaults) {
  MazeSchedule maze;
  maze.layouts.push_back(MazeLayout::load(find_data_file("data/mazes/m1.txt")));
  const NamedAgent agent{"x", TestFixture::read(TestFixture::table())};
  double last = 0.0;
  for (std::uint64_t run = 0; run < 5; ++run) {
    const MazeRun r = run_maze_once(maze, 5000, {}, 60, agent, Rng(run));
    for (int e = 50; e < 60; ++e) last += r.steps[static_cast<std::size_t>(e)];
  }
  const double mean = last / 50.0;
  EXPECT_LT(mean, 2.0 * 12) << TestFixture::Type::name << ": mean steps " << mean << " over the last 10 epochs";
}

// A checkpoint (Agent::state) continues exactly: an agent restored from one takes the same actions
// and learns the same values as the original from there on, for the type's defaults and each alias
// (the frustration agent's controller, the deterministic meta-learner, Dyna-Q). A checkpoint of
// the wrong length or with a non-finite value is refused and changes nothing.
TYPED_TEST(Catalogue, ACheckpointContinuesExactly) {
  MazeSchedule maze;
  maze.layouts.push_back(MazeLayout::load(find_data_file("data/mazes/m1.txt")));
  std::vector<std::string> tables = {TestFixture::table()};
  for (const AgentAlias& a : TestFixture::Type::aliases) {
    tables.push_back(TestFixture::table(fmt::format("{} = {}\n", a.key, a.value)));
  }
  for (const std::string& text : tables) {
    const AgentSpec spec = TestFixture::read(text);
    MazeEnv env(maze, 200, {});
    const auto a = make_agent(spec, env.states(), env.actions());
    Rng rng(3);
    int s = env.reset().observation;
    auto step = [](Agent& agent, MazeEnv& e, Rng& r, int& at) {
      const int action = agent.act(at, r);
      const MazeStep st = e.step(action);
      agent.observe({at, action, st.reward, st.observation, st.terminated, static_cast<int>(st.event)});
      at = st.terminated || st.truncated ? e.reset().observation : st.observation;
      return action;
    };
    for (int i = 0; i < 400; ++i) step(*a, env, rng, s);
    const std::vector<double> saved = a->state();
    const auto b = make_agent(spec, env.states(), env.actions());
    b->restore(saved);
    EXPECT_EQ(b->state(), saved) << text;
    MazeEnv env_b = env;
    Rng rng_b = rng;
    int s_b = s;
    for (int i = 0; i < 400; ++i) {
      ASSERT_EQ(step(*a, env, rng, s), step(*b, env_b, rng_b, s_b)) << text << " step " << i;
    }
    EXPECT_EQ(a->state(), b->state()) << text;

    const auto c = make_agent(spec, env.states(), env.actions());
    const std::vector<double> fresh = c->state();
    std::vector<double> shorter(saved.begin(), saved.end() - 1);
    std::vector<double> longer = saved;
    longer.push_back(0.0);
    std::vector<double> not_finite = saved;
    not_finite.front() = std::nan("");
    for (const auto* bad : {&shorter, &longer, &not_finite}) {
      EXPECT_THROW(c->restore(*bad), std::invalid_argument) << text;
      EXPECT_EQ(c->state(), fresh) << text << ": a refused checkpoint changed the agent";
    }
  }
}

TEST(Catalogue, NamesAreUniqueAcrossTypesAndAliases) {
  std::vector<std::string> names = agent_names();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end());
  EXPECT_FALSE(find_agent_name("no-such-agent"));
}

}  // namespace
}  // namespace soc
