// Speed of the maze engine (Google Benchmark). Items are agent steps: one
// action chosen, the environment stepped, the Q backup and, for the frustration
// agent, the integrator and the regime classifier updated.
//
//   ./build/bench/soc_bench --benchmark_min_time=2
//
// Results and the machine they came from: bench/README.md.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "soc/core/frustration.hpp"
#include "soc/core/random.hpp"
#include "soc/core/softmax.hpp"
#include "soc/experiments/compare.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/config.hpp"

namespace {

soc::MazeExperimentConfig paper_config(std::int64_t runs) {
  soc::Config config = soc::Config::from_file(soc::find_data_file("configs/maze.toml"));
  config.set("run.runs=" + std::to_string(runs));
  return soc::parse_maze_config(config);
}

std::int64_t steps_taken(const soc::MazeRun& run, int cap) {
  std::int64_t n = 0;
  for (int s : run.steps) n += std::min(s, cap);
  return n;
}

// One whole run (140 epochs, M1 then M2) of one of the paper's agents, on one thread.
void BM_MazeRun(benchmark::State& state) {
  const soc::MazeExperimentConfig config = paper_config(1);
  const auto& agent = config.agents[static_cast<std::size_t>(state.range(0))];
  std::int64_t steps = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    const soc::MazeRun r = soc::run_maze_once(config.schedule, config.cap, config.rewards, config.epochs, agent,
                                              soc::make_stream(config.run.seed, "maze", agent.name, run++));
    steps += steps_taken(r, config.cap);
    benchmark::DoNotOptimize(r.steps.data());
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(agent.name);
}
BENCHMARK(BM_MazeRun)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// soc::run_maze as soc maze runs it: the lockstep engine (maze_engine.hpp) on the thread pool,
// the 4 agents x 20 runs.
void BM_MazeExperiment(benchmark::State& state) {
  const soc::MazeExperimentConfig config = paper_config(20);
  const int threads = static_cast<int>(state.range(0));
  std::int64_t steps = 0;
  for (auto _ : state) {
    const soc::MazeResults r = soc::run_maze(config, threads);
    for (const auto& agent : r.runs) {
      for (const auto& run : agent) steps += steps_taken(run, config.cap);
    }
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_MazeExperiment)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// A hand-written loop for the same task with nothing but arrays (the frustration
// agent): the floor against which the engine's abstractions are measured.
void BM_TightLoopBaseline(benchmark::State& state) {
  const soc::MazeExperimentConfig config = paper_config(1);
  std::int64_t steps = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    soc::Rng rng(run++);
    std::array<std::array<double, 4>, 49> q{};
    std::array<std::array<int, 4>, 49> next{};
    std::array<std::array<int, 4>, 49> event{};
    double f = 0.0;
    const double keep = std::exp(-1.0);
    const double gain = 1.0 - keep;
    std::size_t built = 99;
    for (int epoch = 1; epoch <= config.epochs; ++epoch) {
      const std::size_t l = config.schedule.layout_at(epoch);
      const soc::MazeLayout& m = config.schedule.layouts[l];
      if (l != built) {
        for (int s = 0; s < 49; ++s) {
          for (int a = 0; a < 4; ++a) {
            const soc::Cell from = m.cell(s);
            const soc::Cell to = m.target(from, static_cast<soc::MazeAction>(a));
            next[s][a] = m.index(to);
            event[s][a] = to == from ? 1 : to == m.goal() ? 2 : 0;
          }
        }
        built = l;
      }
      int s = m.index(m.start());
      for (int t = 1; t <= config.cap; ++t) {
        const double tau = std::max(0.001, f);
        const auto& qs = q[s];
        const double mx = std::max(std::max(qs[0], qs[1]), std::max(qs[2], qs[3]));
        double w[4];
        double total = 0.0;
        for (int a = 0; a < 4; ++a) total += w[a] = std::exp((qs[a] - mx) / tau);
        double u = rng.uniform() * total;
        int a = 0;
        while (a < 3 && (u -= w[a]) >= 0.0) ++a;
        const int s2 = next[s][a];
        const int e = event[s][a];
        ++steps;
        if (e == 2) {
          q[s][a] = 10.0;
          f = keep * f + gain * 10.0;
          break;
        }
        const auto& q2 = q[s2];
        q[s][a] = (e == 1 ? -0.5 : 0.0) + 0.99 * std::max(std::max(q2[0], q2[1]), std::max(q2[2], q2[3]));
        f = keep * f + gain * (e == 1 ? -0.5 : 0.1);
        s = s2;
      }
    }
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_TightLoopBaseline)->Unit(benchmark::kMillisecond);

// Each agent of soc compare, one whole run on the paper's blocking maze. Dyna-Q+'s
// planning (10 simulated backups per real step) is the costliest part of the comparison.
void BM_CompareAgentRun(benchmark::State& state) {
  soc::Config config = soc::Config::from_file(soc::find_data_file("configs/compare.toml"));
  config.set("run.runs=1");
  const soc::CompareConfig c = soc::parse_compare_config(config);
  const soc::CompareMaze& maze = c.mazes.front();
  const soc::NamedAgent& agent = c.agents[static_cast<std::size_t>(state.range(0))];
  std::int64_t steps = 0;
  std::uint64_t run = 0;
  for (auto _ : state) {
    const soc::MazeRun r = soc::run_maze_once(maze.schedule, maze.cap, c.rewards, maze.epochs, agent,
                                              soc::make_stream(0, "bench", agent.name, run++));
    steps += steps_taken(r, maze.cap);
    benchmark::DoNotOptimize(r.steps.data());
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(agent.name);
}
BENCHMARK(BM_CompareAgentRun)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

void BM_SoftmaxSample4(benchmark::State& state) {
  soc::Rng rng(1);
  const std::array<double, 4> q = {8.1, 7.9, 8.0, -0.5};
  for (auto _ : state) benchmark::DoNotOptimize(soc::softmax_sample(q, 0.1, rng));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SoftmaxSample4);

void BM_FrustrationUpdate(benchmark::State& state) {
  soc::Frustration f({.leak = 1.0});
  double outcome = 0.1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.update(outcome));
    outcome = -outcome;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FrustrationUpdate);

}  // namespace

BENCHMARK_MAIN();
