// Speed of the lockstep maze engine (soc/engine/maze_engine.hpp) against the scalar engine
// (soc::run_maze_once), in one benchmark run, one thread. Items are agent steps, as in
// maze_bench.cpp: an action chosen, the maze stepped, the Q backup and, for the frustration
// agent, the integrator and the regime classifier updated.
//
//   ./build/bench/soc_maze_engine_bench --benchmark_min_time=1
//
// BM_Engine/<agent>/<width> (BM_EngineFloat: in float lanes): 64 runs of the paper's maze (140 epochs, M1 then M2) per
// iteration, in batches of `width` lanes (lanes refill as runs end). BM_Scalar/<agent>: one run
// of soc::run_maze_once per iteration. Agents 0-3 are configs/maze.toml's (annealed-0.001,
// annealed-0.05, constant-0.1, frustration), 4 is epsilon-greedy (epsilon 0.1), 5-7 are
// configs/compare.toml's vdbe, meta and meta-simple, 8 is configs/variants.toml's
// frustration-nonreward (a lower bound on f), and 9 the most expensive signal: a prediction error
// and two integrators (docs/model.md 12).
// Results and the machine: bench/README.md.
#include <benchmark/benchmark.h>

#include <numeric>

#include "hwy/targets.h"
#include "soc/engine/dispatch.hpp"
#include "soc/engine/maze_engine.hpp"
#include "soc/experiments/compare.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/io/config.hpp"

namespace {

struct Setup {
  soc::MazeExperimentConfig config;
  std::vector<soc::NamedAgent> agents;
  Setup() {
    soc::Config c = soc::Config::from_file(soc::find_data_file("configs/maze.toml"));
    config = soc::parse_maze_config(c);
    agents = config.agents;
    agents.push_back({"epsilon-greedy", soc::EpsilonGreedySpec{.q = {}, .epsilon = 0.1}});
    // configs/compare.toml's VDBE-Softmax and meta-learners.
    soc::Config cc = soc::Config::from_file(soc::find_data_file("configs/compare.toml"));
    const soc::CompareConfig compare = soc::parse_compare_config(cc);
    for (const char* name : {"vdbe", "meta", "meta-simple"}) {
      for (const soc::NamedAgent& a : compare.agents) {
        if (a.name == name) agents.push_back(a);
      }
    }
    soc::Config v = soc::Config::from_file(soc::find_data_file("configs/maze.toml"));
    v.layer_file(soc::find_data_file("configs/variants.toml"), soc::named_entries());
    for (const soc::NamedAgent& a : soc::parse_maze_config(v).agents) {
      if (a.name == "frustration-nonreward") agents.push_back(a);
    }
    soc::NamedAgent two = config.agents[3];  // the paper's frustration agent, with both variants
    two.name = "frustration-pe-two";
    auto& spec = std::get<soc::QSoftmaxSpec>(two.spec);
    spec.controller->frustration.leak = 0.5;
    spec.controller->signal = {.prediction_error = 0.5, .minimum = -1.0, .slow_leak = 0.01};
    agents.push_back(two);
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}

std::int64_t steps_taken(const soc::MazeRun& run, int cap) {
  std::int64_t n = 0;
  for (int s : run.steps) n += std::min(s, cap);
  return n;
}

void engine_steps(benchmark::State& state, bool float_lanes) {
  const Setup& s = setup();
  const soc::NamedAgent& agent = s.agents[static_cast<std::size_t>(state.range(0))];
  const auto width = static_cast<std::size_t>(state.range(1));
  const soc::engine::MazeTables maze(s.config.schedule, s.config.cap, s.config.rewards,
                                     s.config.epochs);
  const soc::AgentSpec& spec = agent.spec;
  constexpr std::size_t kRuns = 64;
  std::vector<std::uint64_t> runs(kRuns);
  std::uint64_t first = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    std::iota(runs.begin(), runs.end(), first);
    first += kRuns;
    const auto out = soc::engine::run_maze_engine(maze, spec, {.experiment = "maze", .agent = agent.name}, runs,
                                                  {.width = width, .threads = 1, .float_lanes = float_lanes});
    for (const auto& r : out) steps += steps_taken(r, s.config.cap);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(agent.name + " " + soc::engine::dispatch_target_name() + (float_lanes ? " float" : ""));
}
void BM_Engine(benchmark::State& state) { engine_steps(state, false); }
BENCHMARK(BM_Engine)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {1, 4, 8, 16, 32, 64}})
    ->Unit(benchmark::kMillisecond);
// BM_EngineFloat/<agent>/<width>: BM_Engine in float lanes (EngineOptions::float_lanes; meta
// and meta-simple, 6 and 7, have no float kernel and run in double lanes).
void BM_EngineFloat(benchmark::State& state) { engine_steps(state, true); }
BENCHMARK(BM_EngineFloat)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 8, 9}, {1, 8, 16, 32, 64}})
    ->Unit(benchmark::kMillisecond);

void BM_Scalar(benchmark::State& state) {
  const Setup& s = setup();
  const soc::NamedAgent& agent = s.agents[static_cast<std::size_t>(state.range(0))];
  std::uint64_t run = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const soc::MazeRun r =
        soc::run_maze_once(s.config.schedule, s.config.cap, s.config.rewards, s.config.epochs,
                           agent, soc::make_stream(0, "maze", agent.name, run++));
    steps += steps_taken(r, s.config.cap);
    benchmark::DoNotOptimize(r.steps.data());
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(agent.name);
}
// BM_EngineOn/<agent>/<width>/<target bit>: BM_Engine with dynamic dispatch restricted to one target.
void BM_EngineOn(benchmark::State& state) {
  hwy::SetSupportedTargetsForTest(state.range(2));
  BM_Engine(state);
  hwy::SetSupportedTargetsForTest(0);
}
BENCHMARK(BM_EngineOn)
    ->ArgsProduct({{0, 3}, {1}, {HWY_SCALAR, HWY_SSE4, HWY_AVX2, HWY_AVX3}})
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Scalar)->DenseRange(0, 9)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
