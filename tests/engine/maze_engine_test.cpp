// The lockstep maze engine (soc/engine/maze_engine.hpp):
//   - against an independent per-run loop written from the equations (the oracle: the maze and
//     the backup in oracle/oracle.cpp, each lane agent's choice and updates in its own
//     oracle/oracle_<name>.cpp, none of it the engine's code), bit for bit, for every temperature kind, the
//     frustration learning rate, the signal's variants (prediction error, minimum, two
//     integrators), every branch of the regime classifier, epsilon-greedy,
//     VDBE-Softmax and both meta-learners;
//   - the same bytes at widths 1, 4, 8 and 16, on 1 and 2 threads, and on every Highway target
//     compiled in and supported by this CPU (each against the best target), for 37 runs (odd,
//     so lanes refill unevenly); under the sanitizers a short maze and 13 runs;
//   - the paper's claims on the changing maze (M1-M3 of include/soc/experiments/maze.hpp);
//   - the same distribution as the scalar engine, soc::run_maze_once, at 200 runs per agent;
//   - the float lanes: against their own oracle (oracle/oracle_float.cpp, binary32 and
//     xoshiro128++) bit for bit, the same bytes at every width, thread count and target, the
//     paper's claims, and the double lanes' distribution.
#include "soc/engine/maze_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "soc/core/error.hpp"
#include "soc/core/random.hpp"
#include "soc/engine/dispatch.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/log.hpp"
#include "soc/engine/random.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/config.hpp"
#include "soc/io/progress.hpp"
#include "tests/engine/hwy_targets.hpp"
#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

MazeExperimentConfig paper(std::int64_t runs = 1) {
  Config c = Config::from_file(find_data_file("configs/maze.toml"));
  c.set("run.runs=" + std::to_string(runs));
  return parse_maze_config(c);
}

const NamedAgent& agent_named_in(const std::vector<NamedAgent>& agents, std::string_view name) {
  for (const NamedAgent& a : agents) {
    if (a.name == name) return a;
  }
  throw std::runtime_error("no agent " + std::string(name));
}
const NamedAgent& agent_named(const MazeExperimentConfig& c, std::string_view name) {
  return agent_named_in(c.agents, name);
}

// The paper's four agents and two more: frustration with learning_rate = "frustration", and
// epsilon-greedy.
// Under the sanitizers (scripts/sanitize.sh sets SOC_SANITIZED=1) the engine runs about 20 times
// slower than in the plain build (its vector code instrumented load by load), so the byte tests
// there run a short maze (see fixture()), and the tests of the paper's claims and of the scalar
// engine's distribution, which need the whole paper maze, run in the plain build only. The
// sanitizers look for memory and undefined-behaviour errors, and the short maze takes every agent,
// every kind of lane, the switch and the cap through the same code.
bool sanitized() { return std::getenv("SOC_SANITIZED") != nullptr; }

std::vector<NamedAgent> test_agents(const MazeExperimentConfig& c) {
  std::vector<NamedAgent> agents = c.agents;
  NamedAgent lr = agent_named(c, "frustration");
  lr.name = "frustration-lr";
  auto& spec = std::get<QSoftmaxSpec>(lr.spec);
  spec.controller->learning_rate.kind = LearningRateKind::kFrustration;
  spec.controller->learning_rate.alpha = 0.8;
  spec.controller->learning_rate.k = 2.0;
  agents.push_back(lr);
  // Thresholds around the integrator's working level (0.1 on moves), so that every regime is
  // the regime of some epochs (the one with the most steps, all the output shows of the
  // classifier) and the bitwise comparisons cover every branch of the vectorised classifier:
  // the paper's thresholds keep the maze agent in control. "a": elation from the fall at the
  // end of each goal spike, for the rest of a short epoch; control in long ones. "b": frustrated
  // while bumps keep f below 0.0999, helpless once it stays above.
  NamedAgent ra = agent_named(c, "frustration");
  ra.name = "frustration-regimes-a";
  std::get<QSoftmaxSpec>(ra.spec).controller->regimes = {.optimal_low = 0.12,
                                                         .frustrated_above = 0.12,
                                                         .helpless_above = 0.3,
                                                         .helpless_after = 2,
                                                         .elation_drop = 0.02,
                                                         .elation_after = 3,
                                                         .elation_max = 50};
  agents.push_back(ra);
  NamedAgent rb = agent_named(c, "frustration");
  rb.name = "frustration-regimes-b";
  std::get<QSoftmaxSpec>(rb.spec).controller->regimes = {.optimal_low = 0.01,
                                                         .frustrated_above = 0.05,
                                                         .helpless_above = 0.0999,
                                                         .helpless_after = 5,
                                                         .elation_drop = 1.0,
                                                         .elation_after = 10,
                                                         .elation_max = 1000};
  agents.push_back(rb);
  // The signal's variants (soc::SignalParams): a prediction error with a minimum, prolonged
  // non-reward (f falls to its minimum 0 at the goal), and two integrators.
  auto variant = [&](const char* name, double leak, const SignalParams& signal,
                     const std::array<double, kMaxEvents>& outcomes) -> QSoftmaxSpec& {
    NamedAgent v = agent_named(c, "frustration");
    v.name = name;
    auto& spec = std::get<QSoftmaxSpec>(v.spec);
    spec.controller->frustration.leak = leak;
    spec.controller->signal = signal;
    spec.outcomes = outcomes;
    agents.push_back(std::move(v));
    return std::get<QSoftmaxSpec>(agents.back().spec);
  };
  variant("frustration-prediction-error", 0.3, {.prediction_error = 1.5, .minimum = -0.2}, {0.02, 0.1, -0.5});
  variant("frustration-nonreward", 0.001, {.minimum = 0.0}, {0.003, 0.03, -1e6});
  // A minimum of -2 binds for both integrators (the goals' -10 pull them below it); the slow one
  // starts at 0.2 * 0.5 / 0.01. A floor of 0.3 with scale 3: the temperature is the signal's in
  // some steps and the floor's in the others.
  QSoftmaxSpec& two = variant("frustration-two-integrators", 0.5,
                              {.prediction_error = 0.5, .minimum = -2.0, .slow_leak = 0.01}, {0.0, 0.5, -10.0});
  two.controller->frustration.initial = 0.2;
  two.controller->learning_rate = {.kind = LearningRateKind::kFrustration, .alpha = 0.9, .k = 0.5};
  two.controller->temperature.floor = 0.3;
  two.controller->temperature.scale = 3.0;
  agents.push_back({"epsilon-greedy", EpsilonGreedySpec{.q = {}, .epsilon = 0.1}});
  agents.push_back({"vdbe", VdbeSpec{}});
  // hold 7 and noise 1: a perturbation every few steps, and both clamps of b reached.
  agents.push_back({"meta", MetaSpec{.q = {}, .perturb = true, .beta0 = 10.0, .mu = 0.5, .noise = 1.0, .hold = 7,
                                     .beta_min = 0.5, .beta_max = 50.0}});
  agents.push_back({"meta-simple", MetaSpec{.q = {}, .perturb = false, .beta_scale = 20.0}});
  return agents;
}

// --- Helpers ------------------------------------------------------------------------------------

// A run's bytes: steps, the bit patterns of the frustration means, the regimes.
std::string bytes(const MazeRun& r) {
  std::string b;
  auto put = [&](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), n); };
  const std::size_t sizes[3] = {r.steps.size(), r.frustration_mean.size(), r.regime.size()};
  put(sizes, sizeof sizes);
  put(r.steps.data(), r.steps.size() * sizeof(int));
  put(r.frustration_mean.data(), r.frustration_mean.size() * sizeof(double));
  put(r.regime.data(), r.regime.size() * sizeof(Regime));
  return b;
}
std::vector<std::string> bytes(const std::vector<MazeRun>& runs) {
  std::vector<std::string> out;
  for (const MazeRun& r : runs) out.push_back(bytes(r));
  return out;
}

std::vector<std::uint64_t> run_indices(std::size_t n, std::uint64_t first = 0) {
  std::vector<std::uint64_t> v(n);
  std::iota(v.begin(), v.end(), first);
  return v;
}

// The paper's maze (140 epochs, the switch after 80, the cap 5000 steps).
struct Fixture {
  explicit Fixture(MazeExperimentConfig c) : config(std::move(c)) {}
  MazeExperimentConfig config;
  MazeTables maze{config.schedule, config.cap, config.rewards, config.epochs};
  std::vector<NamedAgent> agents = test_agents(config);
};
const Fixture& paper_fixture() {
  static const Fixture f{paper()};
  return f;
}
// What the byte tests run: the paper's maze, or under the sanitizers the paper's two layouts
// shortened to 30 epochs, the switch after 15 and the cap at 1000 steps (the annealed agents still
// reach it after the switch).
const Fixture& fixture() {
  if (!sanitized()) return paper_fixture();
  static const Fixture f{[] {
    MazeExperimentConfig c = paper();
    c.epochs = 30;
    c.schedule.switch_after = {15};
    c.cap = 1000;
    return c;
  }()};
  return f;
}
// The tests of the paper's claims skip under the sanitizers (see sanitized()).
#define SKIP_UNDER_SANITIZERS()                                                                  \
  if (sanitized()) GTEST_SKIP() << "runs the whole paper maze: the plain build's test (about 20 " \
                                   "times slower under the sanitizers)"

// Odd, so lanes refill unevenly; under the sanitizers fewer than the 16 lanes of the widest
// vector, and three batches of 5.
const std::size_t kRuns = sanitized() ? 13 : 37;

// The kRuns runs of a test agent at width 1, one thread, on the best target of this CPU (whatever
// target a test has restricted dispatch to), in double or float lanes: the reference bytes the
// other widths, threads and targets must reproduce. Made when first asked for.
const std::vector<std::string>& width1(const std::string& name, bool float_lanes = false) {
  static std::map<std::pair<std::string, bool>, std::vector<std::string>> made;
  auto it = made.find({name, float_lanes});
  if (it == made.end()) {
    const std::int64_t restricted = hwy::SupportedTargets();
    hwy::SetSupportedTargetsForTest(0);
    const Fixture& fx = fixture();
    const NamedAgent& a = agent_named_in(fx.agents, name);
    it = made.emplace(std::pair{name, float_lanes},
                      bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, run_indices(kRuns),
                                            {.width = 1, .threads = 1, .float_lanes = float_lanes})))
             .first;
    hwy::SetSupportedTargetsForTest(restricted);
  }
  return it->second;
}

// --- Tests --------------------------------------------------------------------------------------

TEST(MazeEngine, MatchesThePerRunReferenceBitForBit) {
  const Fixture& fx = fixture();
  for (const NamedAgent& a : fx.agents) {
    for (std::uint64_t run : {0u, 1u, 29u}) {
      const std::uint64_t key = stream_key(0, "maze", a.name, run);
      const std::vector<std::uint64_t> one{run};
      const auto engine =
          run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, one, {.width = 1});
      EXPECT_EQ(bytes(engine.at(0)), bytes(oracle_run(fx.config.schedule, fx.config.cap, fx.config.rewards,
                                                      fx.config.epochs, a.spec, key)))
          << a.name << " run " << run;
    }
  }
}

// The continuing protocol (Sutton & Barto's blocking and shortcut mazes): the paper's two layouts
// switched after a step of the run, not an epoch, so that the switch falls inside epochs; the run
// ends inside one. Every lane agent against the oracle, bit for bit, at width 1 and in a batch of 5
// lanes that refill at other steps.
struct Continuing {
  MazeSchedule schedule;
  MazeRewards rewards;
  std::int64_t steps = 0;
  MazeTables maze;
  static Continuing make() {
    const MazeExperimentConfig c = paper();
    MazeSchedule s{.layouts = c.schedule.layouts, .switch_after = {}, .switch_after_steps = {}};
    s.switch_after_steps = {sanitized() ? 700 : 2500};
    const std::int64_t steps = sanitized() ? 1500 : 6000;
    return {s, c.rewards, steps, MazeTables(s, c.rewards, steps)};
  }
};

TEST(MazeEngine, ContinuingMatchesTheOracleBitForBit) {
  const Continuing ct = Continuing::make();
  const Fixture& fx = fixture();
  for (const NamedAgent& a : fx.agents) {
    const auto batch = run_maze_engine(ct.maze, a.spec, {.experiment = "continuing", .agent = a.name},
                                       run_indices(kRuns), {.width = 5, .threads = 2});
    for (std::uint64_t run : {0u, 1u, 6u, 29u}) {
      if (run >= kRuns) continue;
      const std::uint64_t key = stream_key(0, "continuing", a.name, run);
      const std::string want = bytes(oracle_run_continuing(ct.schedule, ct.rewards, ct.steps, a.spec, key));
      const std::vector<std::uint64_t> one{run};
      EXPECT_EQ(bytes(run_maze_engine(ct.maze, a.spec, {.experiment = "continuing", .agent = a.name}, one,
                                      {.width = 1})
                          .at(0)),
                want)
          << a.name << " run " << run;
      EXPECT_EQ(bytes(batch.at(run)), want) << a.name << " run " << run << " in a batch of 5";
    }
  }
}

TEST(MazeEngine, AContinuingRunIsItsStepsLong) {
  const Continuing ct = Continuing::make();
  const Fixture& fx = fixture();
  const NamedAgent& f = agent_named(fx.config, "frustration");
  std::size_t goals = 0;
  for (const auto& run : run_maze_engine(ct.maze, f.spec, {.experiment = "continuing", .agent = f.name},
                                         run_indices(8), {.width = 4})) {
    const auto used = std::accumulate(run.steps.begin(), run.steps.end(), std::int64_t{0});
    EXPECT_LE(used, ct.steps);  // the goals fall within the run
    goals += run.steps.size();  // a run may end before its first goal (the sanitizers' 1500 steps)
    EXPECT_EQ(run.frustration_mean.size(), run.steps.size());
    EXPECT_EQ(run.regime.size(), run.steps.size());
    for (const int n : run.steps) EXPECT_GE(n, 1);
  }
  EXPECT_GE(goals, 8U);  // the eight runs reach the goal (dozens of times in 6000 steps)
  // The reference stepper: the same protocol, its own stream (PCG64).
  const MazeRun ref = run_maze_continuing(ct.schedule, ct.rewards, ct.steps, f, Rng(3));
  EXPECT_LE(std::accumulate(ref.steps.begin(), ref.steps.end(), std::int64_t{0}), ct.steps);

  // A continuing maze is one switching by steps, and a run of at least one step.
  EXPECT_THROW(MazeTables(paper().schedule, ct.rewards, ct.steps), std::invalid_argument);
  EXPECT_THROW(MazeTables(ct.schedule, ct.rewards, 0), std::invalid_argument);
  EXPECT_THROW(run_maze_continuing(ct.schedule, ct.rewards, 0, f, Rng(3)), std::invalid_argument);
}

// Each agent type of the catalogue that runs in lanes has an oracle of its own, and the test
// agents cover every such type.
TEST(MazeEngine, EveryLaneAgentTypeHasAnOracle) {
  const Fixture& fx = fixture();
  int lane_types = 0;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (
        [&] {
          using S = std::variant_alternative_t<I, AgentSpec>;
          const std::string_view name = AgentType<S>::name;
          if (!has_lane_kernel(AgentSpec{S{}})) {
            EXPECT_FALSE(has_oracle(name)) << name << " has an oracle but no lane kernel";
            return;
          }
          ++lane_types;
          EXPECT_TRUE(has_oracle(name)) << name << " runs in lanes: tests/engine/oracle/oracle_<name>.cpp is missing";
          const bool tested = std::any_of(fx.agents.begin(), fx.agents.end(),
                                          [&](const NamedAgent& a) { return agent_type(a.spec) == name; });
          EXPECT_TRUE(tested) << name << " is not among the engine test's agents (test_agents)";
        }(),
        ...);
  }(std::make_index_sequence<std::variant_size_v<AgentSpec>>{});
  EXPECT_GE(lane_types, 4);
}

TEST(MazeEngine, OutputsHaveTheShapeOfMazeRun) {
  const Fixture& fx = fixture();
  const std::vector<std::uint64_t> one{0};
  for (const NamedAgent& a : fx.agents) {
    const MazeRun r = run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, one).at(0);
    const auto epochs = static_cast<std::size_t>(fx.config.epochs);
    ASSERT_EQ(r.steps.size(), epochs);
    const bool frustration = a.name.starts_with("frustration");
    EXPECT_EQ(r.frustration_mean.size(), frustration ? epochs : 0u) << a.name;
    EXPECT_EQ(r.regime.size(), frustration ? epochs : 0u) << a.name;
    for (int s : r.steps) {
      EXPECT_GE(s, 12);
      EXPECT_LE(s, fx.config.cap + 1);
    }
  }
}

// The two regime agents of test_agents between them have epochs in every regime.
TEST(MazeEngine, TheRegimeTestAgentsSeeEveryRegime) {
  const Fixture& fx = fixture();
  std::array<int, 4> seen{};
  for (const NamedAgent& a : fx.agents) {
    if (!a.name.starts_with("frustration-regimes")) continue;
    const auto out =
        run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, run_indices(kRuns));
    for (const MazeRun& r : out) {
      for (Regime g : r.regime) ++seen[static_cast<std::size_t>(g)];
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_GT(seen[k], 0) << to_string(static_cast<Regime>(k));
    std::printf("  %-10s %d epochs\n", std::string(to_string(static_cast<Regime>(k))).c_str(),
                seen[k]);
  }
}

TEST(MazeEngine, WidthsAndThreadsGiveTheSameBytes) {
  const Fixture& fx = fixture();
  const auto runs = run_indices(kRuns);
  for (const NamedAgent& a : fx.agents) {
    const auto& expected = width1(a.name);
    // Under the sanitizers two widths on two threads (odd, so lanes refill unevenly; and wide).
    const std::vector<std::size_t> widths = sanitized() ? std::vector<std::size_t>{5, 16}
                                                        : std::vector<std::size_t>{4, 8, 16, 5};
    const std::vector<int> thread_counts = sanitized() ? std::vector<int>{2} : std::vector<int>{1, 2};
    for (std::size_t width : widths) {
      for (int threads : thread_counts) {
        const auto got = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name},
                                               runs, {.width = width, .threads = threads}));
        EXPECT_EQ(got, expected) << a.name << " width " << width << " threads " << threads;
      }
    }
    // Tasks of 3 runs on 2 threads: other batch compositions, other lanes.
    const auto small = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                             {.width = 8, .threads = 2, .runs_per_task = 3}));
    EXPECT_EQ(small, expected) << a.name << " tasks of 3";
  }
}

TEST(MazeEngine, ARunDoesNotDependOnTheOtherRunsOfItsBatch) {
  const Fixture& fx = fixture();
  const NamedAgent& a = agent_named(fx.config, "frustration");
  // The last runs alone (20..36 of 37), in reverse order, against their place among all.
  const std::size_t first = kRuns / 2 + 2;
  std::vector<std::uint64_t> runs = run_indices(kRuns - first, first);
  std::reverse(runs.begin(), runs.end());
  const auto got =
      bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs, {.width = 4}));
  const auto& all = width1(a.name);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(got[i], all[runs[i]]) << runs[i];
}

TEST(MazeEngine, RejectsWhatItCannotRun) {
  const Fixture& fx = fixture();
  EXPECT_TRUE(has_lane_kernel(VdbeSpec{}));
  EXPECT_TRUE(has_lane_kernel(MetaSpec{}));
  EXPECT_FALSE(has_lane_kernel(DynaSpec{}));
  EXPECT_THROW(run_maze_engine(fx.maze, DynaSpec{}, {}, std::vector<std::uint64_t>{0}), std::invalid_argument);
  const std::vector<std::uint64_t> one{0};
  const AgentSpec frustration = agent_named(fx.config, "frustration").spec;
  EXPECT_THROW(run_maze_engine(fx.maze, frustration, {}, one, {.width = 0}), std::invalid_argument);
  EXPECT_THROW(
      run_maze_engine(fx.maze, AgentSpec{EpsilonGreedySpec{.q = {}, .epsilon = 2.0}}, {}, one),
      std::invalid_argument);
  EXPECT_TRUE(run_maze_engine(fx.maze, frustration, {}, {}).empty());
}

// run_maze_jobs, the engine's entry point for soc maze and soc compare: several jobs on one pool,
// each run what run_maze_lanes (or, for Dyna-Q+ and on request, soc::run_maze_once with the PCG64
// stream of the same key) gives it; a job that cannot run is refused before any run starts.
TEST(MazeEngine, JobsRunEachAgentWhereItBelongs) {
  const Fixture& fx = fixture();
  const NamedAgent& frustration = agent_named(fx.config, "frustration");
  const NamedAgent dyna{"dyna-q+", DynaSpec{}};
  constexpr int kEpochs = 12, kCap = 400;
  const MazeTables short_maze(fx.config.schedule, kCap, fx.config.rewards, kEpochs);
  std::vector<std::uint64_t> keys(9);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = stream_key(3, "jobs", "x", i);
  std::vector<MazeRun> a(keys.size()), b(keys.size());
  const MazeJob base{.schedule = &fx.config.schedule, .cap = kCap, .rewards = &fx.config.rewards,
                     .epochs = kEpochs, .agent = nullptr, .keys = {}, .out = {}};
  std::vector<MazeJob> jobs(2, base);
  jobs[0].agent = &frustration;
  jobs[0].keys = keys;
  jobs[0].out = a;
  jobs[1].agent = &dyna;
  jobs[1].keys = keys;
  jobs[1].out = b;
  const EngineOptions options{.width = 4, .threads = 2, .runs_per_task = 2};
  EXPECT_EQ(stepper_of(frustration.spec, options), Stepper::kLanes);
  EXPECT_EQ(stepper_of(dyna.spec, options), Stepper::kReference);
  EXPECT_EQ(stepper_of(frustration.spec, {.reference = true}), Stepper::kReference);
  run_maze_jobs(jobs, options);
  std::vector<MazeRun> lanes(keys.size());
  run_maze_lanes(short_maze, frustration.spec, keys, 8, lanes);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(bytes(a[i]), bytes(lanes[i])) << i;
    const MazeRun once = run_maze_once(fx.config.schedule, kCap, fx.config.rewards, kEpochs, dyna, Rng(keys[i]));
    EXPECT_EQ(bytes(b[i]), bytes(once)) << i;
  }
  // The reference engine for every agent on request.
  std::vector<MazeRun> ref(keys.size());
  jobs[0].out = ref;
  run_maze_jobs(std::span(jobs).first(1), {.width = 4, .threads = 2, .reference = true});
  for (std::size_t i = 0; i < keys.size(); ++i) {
    EXPECT_EQ(bytes(ref[i]), bytes(run_maze_once(fx.config.schedule, kCap, fx.config.rewards, kEpochs, frustration,
                                                 Rng(keys[i]))));
  }
  // The progress line counts runs and agent steps job by job, and a cancelled monitor stops the
  // jobs with soc::Cancelled.
  {
    ProgressMonitor monitor;
    Progress progress("jobs", 2 * keys.size(), false, &monitor);
    std::vector<MazeRun> c(keys.size()), d(keys.size());
    jobs[0].out = c;
    jobs[1].out = d;
    run_maze_jobs(jobs, options, &progress);
    const ProgressState s = monitor.latest();
    EXPECT_EQ(s.runs_done, 2 * keys.size());
    double steps = 0.0;
    for (const auto* runs : {&c, &d}) {
      for (const MazeRun& r : *runs) {
        for (int n : r.steps) steps += std::min(n, kCap);
      }
    }
    EXPECT_DOUBLE_EQ(s.steps_done, steps);
    for (std::size_t i = 0; i < keys.size(); ++i) EXPECT_EQ(bytes(c[i]), bytes(a[i])) << i;
    monitor.cancel();
    Progress stopped("jobs", 2 * keys.size(), false, &monitor);
    EXPECT_THROW(run_maze_jobs(jobs, options, &stopped), Cancelled);
    EXPECT_LE(monitor.latest().runs_done, 2 * options.runs_per_task * 2);
  }
  // A traced run is the run itself, step for step: for the lanes and for the reference stepper.
  for (std::size_t j = 0; j < 2; ++j) {
    std::vector<MazeTraceStep> trace;
    const MazeRun again = trace_maze_run(jobs[j], 3, options, trace);
    EXPECT_EQ(bytes(again), bytes(j == 0 ? a[3] : b[3])) << j;
    std::size_t expected = 0;
    for (int n : again.steps) expected += static_cast<std::size_t>(std::min(n, kCap));
    ASSERT_EQ(trace.size(), expected) << j;
    // Steps count 1, 2, ... within each epoch; an epoch's last step reached the goal, or it was capped.
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const bool first = k == 0 || trace[k].epoch != trace[k - 1].epoch;
      EXPECT_EQ(trace[k].step, first ? 1 : trace[k - 1].step + 1) << j << " " << k;
      const bool last = k + 1 == trace.size() || trace[k + 1].epoch != trace[k].epoch;
      if (last) {
        const int n = again.steps[static_cast<std::size_t>(trace[k].epoch - 1)];
        EXPECT_EQ(trace[k].event == MazeEvent::kGoal, n <= kCap) << j << " " << k;
      }
    }
  }
  {
    // The frustration agent's trace is its controller's: the temperature before each step, the
    // frustration and the regime after the step's outcome.
    std::vector<MazeTraceStep> trace;
    trace_maze_run(jobs[0], 1, options, trace);
    const auto& spec = std::get<QSoftmaxSpec>(frustration.spec);
    FrustrationController ctl(*spec.controller);
    for (std::size_t k = 0; k < trace.size(); ++k) {
      EXPECT_EQ(trace[k].temperature, ctl.temperature()) << k;
      ctl.observe(spec.outcomes[static_cast<std::size_t>(trace[k].event)]);
      EXPECT_EQ(trace[k].frustration, ctl.frustration()) << k;
      EXPECT_EQ(trace[k].regime, static_cast<int>(ctl.regime())) << k;
    }
  }
  EXPECT_THROW(
      {
        std::vector<MazeTraceStep> t;
        trace_maze_run(jobs[0], keys.size(), options, t);
      },
      std::invalid_argument);
  // The annealing clock: with clock = "steps" the temperature falls over the whole run; with
  // clock = "epochs" it restarts at tau0 at every epoch. Both steppers, step by step.
  for (const bool per_epoch : {false, true}) {
    NamedAgent annealed = agent_named(fx.config, "annealed-0.05");
    auto& temp = std::get<QSoftmaxSpec>(annealed.spec).temperature;
    temp.per_epoch = per_epoch;
    MazeJob job = jobs[0];
    job.agent = &annealed;
    for (const bool reference : {false, true}) {
      EngineOptions o = options;
      o.reference = reference;
      std::vector<MazeTraceStep> trace;
      trace_maze_run(job, 0, o, trace);
      double t = temp.tau0;
      for (std::size_t k = 0; k < trace.size(); ++k) {
        if (per_epoch && trace[k].step == 1) t = temp.tau0;
        ASSERT_EQ(trace[k].temperature, std::max(temp.floor, t)) << per_epoch << reference << " step " << k;
        if (t > temp.floor) t *= temp.decay;
      }
      EXPECT_GT(trace.size(), static_cast<std::size_t>(kEpochs));
    }
  }
  // A bad second job: nothing of the first runs.
  const NamedAgent broken{"broken", EpsilonGreedySpec{.q = {}, .epsilon = 2.0}};
  std::vector<MazeRun> untouched(keys.size());
  jobs[0].out = untouched;
  jobs[1].agent = &broken;
  EXPECT_THROW(run_maze_jobs(jobs, options), std::invalid_argument);
  for (const MazeRun& r : untouched) EXPECT_TRUE(r.steps.empty());
  // One output slot per key.
  jobs[1].agent = &dyna;
  jobs[1].out = std::span(b).first(3);
  EXPECT_THROW(run_maze_jobs(jobs, options), std::invalid_argument);
}

// "dispatched" records the target soc_core's dispatch actually picked: a parameter that
// soc_core does not compile (AVX3_DL, which only this test executable asks for) runs the
// best target soc_core has within the mock, HWY_SCALAR.
class MazeEngineTargets : public TargetTest {};

TEST_P(MazeEngineTargets, EveryTargetGivesTheSameBytes) {
  const Fixture& fx = fixture();
  const auto runs = run_indices(kRuns);
  RecordProperty("dispatched", dispatch_target_name());
  for (const NamedAgent& a : fx.agents) {
    if (a.name == "annealed-0.001") continue;  // capped epochs: slow, and no different here
    // Under the sanitizers one width per target (the widths are compared on one target above).
    for (std::size_t width : sanitized() ? std::vector<std::size_t>{16} : std::vector<std::size_t>{1, 8, 16}) {
      const auto got = bytes(
          run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs, {.width = width}));
      EXPECT_EQ(got, width1(a.name))
          << a.name << " width " << width << " on " << dispatch_target_name();
    }
  }
}

SOC_INSTANTIATE_FOR_TARGETS(MazeEngineTargets);

double mean_over(const std::vector<MazeRun>& runs, int first, int last) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const MazeRun& r : runs) {
    for (int e = first; e <= last; ++e, ++n) sum += r.steps[static_cast<std::size_t>(e - 1)];
  }
  return sum / static_cast<double>(n);
}

// The fraction of the runs' epochs after the switch (81-140) that hit the paper's cap of 5000.
double capped_after_switch(const std::vector<MazeRun>& runs) {
  std::size_t capped = 0;
  for (const MazeRun& r : runs) {
    for (int e = 81; e <= 140; ++e) capped += r.steps[static_cast<std::size_t>(e - 1)] > 5000;
  }
  return static_cast<double>(capped) / (static_cast<double>(runs.size()) * 60.0);
}

// The claims M1-M3 of include/soc/experiments/maze.hpp on 50 runs stepped with `options`.
void expect_the_papers_changing_maze(const EngineOptions& options) {
  const Fixture& fx = paper_fixture();
  const auto runs = run_indices(50);
  const auto fru = run_maze_engine(fx.maze, agent_named(fx.config, "frustration").spec,
                                   {.experiment = "maze", .agent = "frustration"}, runs, options);
  EXPECT_LE(mean_over(fru, 61, 80), 1.5 * 12);    // M1: the path of M1 learned
  EXPECT_LE(mean_over(fru, 121, 140), 2.0 * 12);  // M3: the path of M2 learned
  const auto low =
      run_maze_engine(fx.maze, agent_named(fx.config, "annealed-0.001").spec,
                      {.experiment = "maze", .agent = "annealed-0.001"}, runs, options);
  EXPECT_LE(mean_over(low, 61, 80), 1.5 * 12);
  EXPECT_GE(capped_after_switch(low), 0.9);  // M2
}

// Welch's t of two samples, with their means and standard deviations; 0 when both are constant
// and equal, infinite when constant and different.
struct Welch {
  double mean_x, sd_x, mean_y, sd_y, t;
};
Welch welch(const std::vector<double>& x, const std::vector<double>& y) {
  auto mean_var = [](const std::vector<double>& v) {
    const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double ss = 0.0;
    for (double e : v) ss += (e - m) * (e - m);
    return std::pair{m, ss / static_cast<double>(v.size() - 1)};
  };
  const auto [mx, vx] = mean_var(x);
  const auto [my, vy] = mean_var(y);
  const double se = std::sqrt(vx / static_cast<double>(x.size()) + vy / static_cast<double>(y.size()));
  const double t = se == 0.0 ? (mx == my ? 0.0 : INFINITY) : (mx - my) / se;
  return {mx, std::sqrt(vx), my, std::sqrt(vy), t};
}

// Per run, the mean steps over epochs first..last.
std::vector<double> run_means(const std::vector<MazeRun>& runs, int first, int last) {
  std::vector<double> v;
  for (const MazeRun& r : runs) v.push_back(mean_over({r}, first, last));
  return v;
}

// The claims M1-M3 of include/soc/experiments/maze.hpp on 50 runs of the batched engine.
TEST(MazeEngine, ReproducesThePapersChangingMaze) {
  SKIP_UNDER_SANITIZERS();
  expect_the_papers_changing_maze({.width = 16, .threads = 2});
}

// Prolonged non-reward (docs/model.md 12): frustration that grows while no goal comes and falls to
// 0 on the goal. The agent learns M1's path, and after the switch it hardly ever hits the cap: the
// longer the old path fails, the more it explores, until it finds M2's.
TEST(MazeEngine, TheNonRewardVariantRelearnsAfterTheSwitch) {
  SKIP_UNDER_SANITIZERS();
  const Fixture& fx = paper_fixture();
  const NamedAgent& nr = agent_named_in(fx.agents, "frustration-nonreward");
  const auto runs = run_indices(50);
  const auto out = run_maze_engine(fx.maze, nr.spec, {.experiment = "maze", .agent = nr.name}, runs, {.width = 16, .threads = 2});
  EXPECT_LE(mean_over(out, 61, 80), 1.5 * 12);    // M1's path
  EXPECT_LE(mean_over(out, 121, 140), 1.5 * 12);  // M2's path
  // Rarely capped (f saturates at a / L = 3 here, a temperature at which a walk of 5000 steps can
  // still miss the goal): 1 of the 3000 epochs after the switch in these runs, the paper's agent
  // about 17%.
  EXPECT_LE(capped_after_switch(out), 0.01);
  // The paper's agent, on the same runs' keys, needs more steps after the switch.
  const auto paper = run_maze_engine(fx.maze, agent_named(fx.config, "frustration").spec,
                                     {.experiment = "maze", .agent = "frustration"}, runs, {.width = 16, .threads = 2});
  EXPECT_LT(mean_over(out, 81, 140), mean_over(paper, 81, 140));
}

// The batched engine and the scalar one (soc::run_maze_once, PCG64 and glibc's exp) draw from
// the same distribution: per run, the mean steps over the 60 epochs after the switch; per agent,
// Welch's t of the two samples of 200 runs. The threshold, |t| <= 3.5 (two-sided p ~ 5e-4 for
// one agent under the null, about 0.7% for any of the 14 test agents), was fixed before the first
// comparison.
// An agent whose runs all have the same value in both engines (every epoch capped) passes when
// the two means are equal.
TEST(MazeEngine, SameDistributionAsTheScalarEngine) {
  SKIP_UNDER_SANITIZERS();
  const Fixture& fx = paper_fixture();
  const std::size_t kN = 200;  // the test holds at any n; 200 gives it power
  const auto runs = run_indices(kN);
  for (const NamedAgent& a : fx.agents) {
    const auto batched = run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                         {.width = 16, .threads = 2});
    std::vector<MazeRun> scalar(kN);
    parallel_for(kN, 2, [&](std::size_t i) {
      scalar[i] = run_maze_once(fx.config.schedule, fx.config.cap, fx.config.rewards,
                                fx.config.epochs, a, make_stream(0, "maze", a.name, i));
    });
    const Welch w = welch(run_means(batched, 81, 140), run_means(scalar, 81, 140));
    std::printf(
        "  %-16s post-switch mean steps: batched %.2f (sd %.2f), scalar %.2f (sd %.2f), Welch t = "
        "%.2f\n",
        a.name.c_str(), w.mean_x, w.sd_x, w.mean_y, w.sd_y, w.t);
    EXPECT_LE(std::fabs(w.t), 3.5) << a.name;
  }
}

// --- The float lanes (EngineOptions::float_lanes) -------------------------------------------------
// Every agent type with a float kernel: the same bytes at every width, thread count and target
// (the determinism contract of the double lanes), the paper's claims, and the double lanes'
// distribution; the others run in double lanes, byte for byte.

bool in_float_lanes(const NamedAgent& a) {
  return stepper_of(a.spec, {.float_lanes = true}) == Stepper::kFloatLanes;
}

// Every float agent against the float oracle (oracle/oracle_float.cpp), bit for bit: alone in a
// batch of one lane, and among the 37 runs of a batch of 16 lanes that refill.
TEST(FloatLanes, MatchTheFloatOracleBitForBit) {
  const Fixture& fx = fixture();
  for (const NamedAgent& a : fx.agents) {
    if (!in_float_lanes(a)) continue;
    const auto& batch = width1(a.name, true);
    const auto wide = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name},
                                            run_indices(kRuns), {.width = 16, .float_lanes = true}));
    for (std::uint64_t run : {0u, 1u, 29u}) {
      if (run >= kRuns) continue;
      const std::string expected = bytes(float_oracle_run(fx.config.schedule, fx.config.cap, fx.config.rewards,
                                                          fx.config.epochs, a.spec, stream_key(0, "maze", a.name, run)));
      EXPECT_EQ(batch[run], expected) << a.name << " run " << run << " width 1";
      EXPECT_EQ(wide[run], expected) << a.name << " run " << run << " width 16";
    }
  }
}

// The continuing protocol in float lanes against the float oracle, alone and in a batch of 5
// lanes, and the same bytes at width 17 on every thread count.
TEST(FloatLanes, ContinuingMatchesTheFloatOracleBitForBit) {
  const Continuing ct = Continuing::make();
  const Fixture& fx = fixture();
  for (const NamedAgent& a : fx.agents) {
    if (!in_float_lanes(a)) continue;
    const auto batch = run_maze_engine(ct.maze, a.spec, {.experiment = "continuing", .agent = a.name},
                                       run_indices(kRuns), {.width = 5, .threads = 2, .float_lanes = true});
    const auto wide = run_maze_engine(ct.maze, a.spec, {.experiment = "continuing", .agent = a.name},
                                      run_indices(kRuns), {.width = 17, .threads = 1, .float_lanes = true});
    EXPECT_EQ(bytes(batch), bytes(wide)) << a.name;
    for (std::uint64_t run : {0u, 1u, 6u, 29u}) {
      if (run >= kRuns) continue;
      const std::uint64_t key = stream_key(0, "continuing", a.name, run);
      const std::string want = bytes(float_oracle_run_continuing(ct.schedule, ct.rewards, ct.steps, a.spec, key));
      const std::vector<std::uint64_t> one{run};
      EXPECT_EQ(bytes(run_maze_engine(ct.maze, a.spec, {.experiment = "continuing", .agent = a.name}, one,
                                      {.width = 1, .float_lanes = true})
                          .at(0)),
                want)
          << a.name << " run " << run;
      EXPECT_EQ(bytes(batch.at(run)), want) << a.name << " run " << run << " in a batch of 5";
    }
  }
}

// The epoch's mean frustration in float lanes is a compensated sum. A random walk (Q frozen at
// alpha = 0) on an open 200 x 200 maze from one corner to the other makes one epoch of hundreds of
// thousands of steps; its mean against the traced signal summed in double.
TEST(FloatLanes, TheMeanOfALongEpochIsAccurate) {
  SKIP_UNDER_SANITIZERS();
  std::string text;
  for (int r = 0; r < 200; ++r) {
    for (int col = 0; col < 200; ++col) text += r == 199 && col == 0 ? 'S' : r == 0 && col == 199 ? 'G' : '.';
    text += '\n';
  }
  const MazeSchedule open{.layouts = {MazeLayout::parse(text, "open")}, .switch_after = {}, .switch_after_steps = {}};
  NamedAgent walker = agent_named(fixture().config, "frustration");
  std::get<QSoftmaxSpec>(walker.spec).q.alpha = 0.0;
  const std::vector<std::uint64_t> keys{stream_key(0, "maze", walker.name, 0)};
  std::vector<MazeRun> out(1);
  const MazeRewards rewards = fixture().config.rewards;
  const MazeJob job{.schedule = &open, .cap = 50'000'000, .rewards = &rewards, .epochs = 1, .agent = &walker,
                    .keys = keys, .out = out};
  std::vector<MazeTraceStep> trace;
  const MazeRun run = trace_maze_run(job, 0, {.width = 1, .float_lanes = true}, trace);
  ASSERT_GE(trace.size(), 100'000u);
  double exact = 0.0;
  float plain = 0.0f;
  for (const MazeTraceStep& t : trace) {
    exact += t.frustration;
    plain += static_cast<float>(t.frustration);
  }
  const double n = static_cast<double>(trace.size());
  const double want = exact / n;
  const double compensated = std::fabs(run.frustration_mean[0] - want) / want;
  const double uncompensated = std::fabs(static_cast<double>(plain) / n - want) / want;
  std::printf("  mean f over %zu steps: %.9g; relative error compensated %.2e, a plain float sum %.2e\n",
              trace.size(), want, compensated, uncompensated);
  EXPECT_LT(compensated, 1e-6);
}

TEST(FloatLanes, WidthsAndThreadsGiveTheSameBytes) {
  const Fixture& fx = fixture();
  const auto runs = run_indices(kRuns);
  std::size_t tested = 0;
  for (const NamedAgent& a : fx.agents) {
    if (!in_float_lanes(a)) continue;
    ++tested;
    const auto& expected = width1(a.name, true);
    // 5 and 17: a full vector of 16 and the 8-, 4-, 2- and 1-lane rests; 32: two full vectors.
    const std::vector<std::size_t> widths = sanitized() ? std::vector<std::size_t>{5, 16}
                                                        : std::vector<std::size_t>{4, 8, 16, 5, 17, 32};
    for (std::size_t width : widths) {
      for (int threads : sanitized() ? std::vector<int>{2} : std::vector<int>{1, 2}) {
        const auto got = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                               {.width = width, .threads = threads, .float_lanes = true}));
        EXPECT_EQ(got, expected) << a.name << " width " << width << " threads " << threads;
      }
    }
    const auto small = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                             {.width = 8, .threads = 2, .runs_per_task = 3, .float_lanes = true}));
    EXPECT_EQ(small, expected) << a.name << " tasks of 3";
    // Other runs than the double lanes' (another stream, float rounding).
    EXPECT_NE(expected, width1(a.name)) << a.name;
  }
  EXPECT_EQ(tested, fx.agents.size() - 2);  // all but the two meta-learners
}

TEST(FloatLanes, AgentsWithoutAFloatKernelRunInDoubleLanes) {
  const Fixture& fx = fixture();
  for (const char* name : {"meta", "meta-simple"}) {
    const NamedAgent& a = agent_named_in(fx.agents, name);
    EXPECT_EQ(stepper_of(a.spec, {.float_lanes = true}), Stepper::kLanes) << name;
    EXPECT_EQ(bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, run_indices(kRuns),
                                    {.width = 16, .float_lanes = true})),
              width1(name))
        << name;
  }
  EXPECT_EQ(stepper_of(DynaSpec{}, {.float_lanes = true}), Stepper::kReference);
  EXPECT_STREQ(stepper_name(Stepper::kFloatLanes), "float lanes");
  EXPECT_STREQ(stepper_name(Stepper::kLanes), "double lanes");
}

// Batches past the float lanes' 32-bit indices are refused, naming the double lanes; a
// configuration whose runs could take more than 2^31 steps (140 epochs x a cap of 2e7) is not
// refused (this run reaches the goal in every epoch long before; the classifier's counts that
// could pass 2^31 saturate, which no test reaches).
TEST(FloatLanes, RefusesBatchesPastItsIndices) {
  const Fixture& fx = fixture();
  const std::size_t row = static_cast<std::size_t>(fx.maze.states()) * kMazeActions;
  EXPECT_NO_THROW(check_float_lanes(fx.maze, 16));
  EXPECT_NO_THROW(check_float_lanes(fx.maze, (std::size_t{1} << 31) / row - 1));
  try {
    check_float_lanes(fx.maze, (std::size_t{1} << 31) / row + 1);
    ADD_FAILURE() << "a batch of more than 2^31 Q values was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("engine = \"double\""), std::string::npos) << e.what();
  }
  const NamedAgent& a = agent_named(fx.config, "frustration");
  std::vector<std::uint64_t> keys{stream_key(0, "maze", a.name, 0)};
  std::vector<MazeRun> out(1);
  const MazeJob job{.schedule = &fx.config.schedule, .cap = 20'000'000, .rewards = &fx.config.rewards,
                    .epochs = 140, .agent = &a, .keys = keys, .out = out};  // up to 2.8e9 steps: accepted
  run_maze_jobs(std::span(&job, 1), {.width = 16, .float_lanes = true});
  EXPECT_EQ(out[0].steps.size(), 140u);
}

// A traced run is the same run as in a batch, byte for byte (soc maze's trace_runs).
TEST(FloatLanes, ATracedRunIsTheBatchsRun) {
  const Fixture& fx = fixture();
  const NamedAgent& a = agent_named(fx.config, "frustration");
  std::vector<std::uint64_t> keys(3);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = stream_key(0, "maze", a.name, i);
  std::vector<MazeRun> out(keys.size());
  const MazeJob job{.schedule = &fx.config.schedule, .cap = fx.config.cap, .rewards = &fx.config.rewards,
                    .epochs = fx.config.epochs, .agent = &a, .keys = keys, .out = out};
  const EngineOptions options{.width = 16, .threads = 1, .float_lanes = true};
  run_maze_jobs(std::span(&job, 1), options);
  std::vector<MazeTraceStep> trace;
  const MazeRun traced = trace_maze_run(job, 2, options, trace);
  EXPECT_EQ(bytes(traced), bytes(out[2]));
  ASSERT_FALSE(trace.empty());
  std::size_t steps = 0;
  for (const int n : traced.steps) steps += static_cast<std::size_t>(std::min(n, fx.config.cap));
  EXPECT_EQ(trace.size(), steps);
  EXPECT_FALSE(std::isnan(trace.back().frustration));
}

class FloatLaneTargets : public TargetTest {};

TEST_P(FloatLaneTargets, EveryTargetGivesTheSameBytes) {
  const Fixture& fx = fixture();
  const auto runs = run_indices(kRuns);
  RecordProperty("dispatched", dispatch_target_name());
  for (const NamedAgent& a : fx.agents) {
    if (!in_float_lanes(a) || a.name == "annealed-0.001") continue;  // as MazeEngineTargets
    for (std::size_t width : sanitized() ? std::vector<std::size_t>{16} : std::vector<std::size_t>{1, 16, 17}) {
      const auto got = bytes(run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                             {.width = width, .float_lanes = true}));
      EXPECT_EQ(got, width1(a.name, true)) << a.name << " width " << width << " on " << dispatch_target_name();
    }
  }
}

SOC_INSTANTIATE_FOR_TARGETS(FloatLaneTargets);

// The claims M1-M3 on 50 runs in float lanes, as ReproducesThePapersChangingMaze.
TEST(FloatLanes, ReproducesThePapersChangingMaze) {
  SKIP_UNDER_SANITIZERS();
  expect_the_papers_changing_maze({.width = 16, .threads = 2, .float_lanes = true});
}

// The float lanes and the double lanes draw from the same distribution, as the double lanes and
// the scalar engine do (SameDistributionAsTheScalarEngine, the same statistic and threshold
// |t| <= 3.5, fixed before the first comparison): per agent, Welch's t of the 200 runs' mean steps
// after the switch, and of the mean steps over epochs 1-80.
TEST(FloatLanes, SameDistributionAsTheDoubleLanes) {
  SKIP_UNDER_SANITIZERS();
  const Fixture& fx = paper_fixture();
  const std::size_t kN = 200;
  const auto runs = run_indices(kN);
  for (const NamedAgent& a : fx.agents) {
    if (!in_float_lanes(a)) continue;
    const auto in_float = run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                          {.width = 16, .threads = 2, .float_lanes = true});
    const auto in_double = run_maze_engine(fx.maze, a.spec, {.experiment = "maze", .agent = a.name}, runs,
                                           {.width = 16, .threads = 2});
    for (const auto& [first, last] : {std::pair{1, 80}, std::pair{81, 140}}) {
      const Welch w = welch(run_means(in_float, first, last), run_means(in_double, first, last));
      std::printf("  %-28s epochs %3d-%3d mean steps: float %.2f (sd %.2f), double %.2f (sd %.2f), Welch t = %.2f\n",
                  a.name.c_str(), first, last, w.mean_x, w.sd_x, w.mean_y, w.sd_y, w.t);
      EXPECT_LE(std::fabs(w.t), 3.5) << a.name << " epochs " << first << "-" << last;
    }
  }
}

}  // namespace
}  // namespace soc::engine::test
