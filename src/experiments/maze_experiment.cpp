#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <span>
#include <fstream>
#include <limits>

#include <fmt/format.h>

#include "soc/core/error.hpp"
#include "soc/core/stats.hpp"
#include "soc/engine/maze_engine.hpp"
#include "soc/envs/maze_family.hpp"
#include "soc/experiments/compare.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/experiments/experiment.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/output_dir.hpp"
#include "soc/io/plot.hpp"
#include "soc/io/progress.hpp"

namespace soc {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kExperiment = "maze";
constexpr int kWindow = 20;  // epochs in the before-switch and final windows of the claims
}  // namespace

void read_maze_layouts(ConfigSection maze, const std::vector<std::string>& default_files, MazeSchedule& schedule,
                       std::string& family) {
  const std::vector<std::filesystem::path> layouts = maze.paths("layouts", default_files);
  // A generated changing maze (envs/maze_family.hpp) instead of the files, when a family is named.
  std::vector<std::string> families = {""};
  for (const std::string& f : maze_families()) families.push_back(f);
  family = maze.string("family", "", families);
  const auto maze_seed = maze.integer("maze_seed", 0, 0, std::numeric_limits<std::int64_t>::max());
  auto side = [&](const char* key) {
    const auto v = static_cast<int>(maze.integer(key, 0, 0, 64));
    if (!family.empty() && v != 0 && v < 6) {
      maze.fail(key, "a generated maze's side is 0 (drawn from maze_seed, 6 to 15) or 6 to 64");
    }
    return v;
  };
  const int rows = side("rows");
  const int cols = side("cols");
  if (!family.empty()) {
    schedule.layouts = generate_changing_maze(family, static_cast<std::uint64_t>(maze_seed), rows, cols);
  } else {
    if (layouts.empty()) maze.fail("layouts", "needs at least one maze file");
    for (const auto& p : layouts) schedule.layouts.push_back(MazeLayout::load(p));
  }
  try {
    schedule.validate_layouts();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}: {}", maze.where("layouts"), maze.name("layouts"), e.what()));
  }
}

MazeExperimentConfig parse_maze_config(Config& config) {
  MazeExperimentConfig c;
  ConfigSection root = config.root();
  c.run = read_run_settings(root.section("run"), 100);
  ConfigSection maze = root.section("maze");
  c.epochs = static_cast<int>(maze.integer("epochs", 140, 1, 1'000'000));
  c.cap = static_cast<int>(maze.integer("cap", 5000, 1, 1'000'000'000));
  read_maze_layouts(maze, {find_data_file("data/mazes/m1.txt").string(), find_data_file("data/mazes/m2.txt").string()},
                    c.schedule, c.family);
  for (std::int64_t e : maze.integers("switch_after", {80}, 1, c.epochs)) c.schedule.switch_after.push_back(static_cast<int>(e));
  try {
    c.schedule.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}: {}", maze.where("switch_after"), maze.name("switch_after"), e.what()));
  }
  ConfigSection rewards = maze.section("rewards");
  c.rewards.move = rewards.number("move", 0.0);
  c.rewards.bump = rewards.number("bump", -0.5);
  c.rewards.goal = rewards.number("goal", 10.0);
  c.agents = parse_agents(root.section("agents"), maze_outcome_events());
  c.engine = read_engine(root.section("run"));
  c.trace_runs = static_cast<int>(root.section("output").integer("trace_runs", 0, 0, 100));
  if (c.trace_runs > c.run.runs) {
    root.section("output").fail("trace_runs", fmt::format("traces {} runs of each agent, but it has only {} (run.runs)",
                                                         c.trace_runs, c.run.runs));
  }
  config.check_unknown();
  return c;
}

EngineKind read_engine(ConfigSection run) {
  // "lanes": the double lanes' name before the float lanes, kept for the configurations and sweep
  // stores of that time (a store whose cells say engine = "lanes" resumes with it).
  const std::string kind = run.string("engine", "float", {"float", "double", "reference", "lanes"});
  if (kind == "reference") return EngineKind::kReference;
  return kind == "float" ? EngineKind::kFloatLanes : EngineKind::kLanes;
}

MazeResults run_maze(const MazeExperimentConfig& config, int threads, Progress* progress) {
  const auto runs = static_cast<std::size_t>(config.run.runs);
  MazeResults r;
  r.runs.assign(config.agents.size(), std::vector<MazeRun>(runs));
  // One job per agent, its runs' stream keys (seed, "maze", agent, run), through the engine.
  std::vector<std::vector<std::uint64_t>> keys(config.agents.size(), std::vector<std::uint64_t>(runs));
  std::vector<engine::MazeJob> jobs;
  for (std::size_t a = 0; a < config.agents.size(); ++a) {
    for (std::size_t i = 0; i < runs; ++i) keys[a][i] = stream_key(config.run.seed, kExperiment, config.agents[a].name, i);
    jobs.push_back({.schedule = &config.schedule, .cap = config.cap, .rewards = &config.rewards, .epochs = config.epochs,
                    .agent = &config.agents[a], .keys = keys[a], .out = r.runs[a]});
  }
  const engine::EngineOptions options = engine::experiment_engine_options(config.engine, threads);
  engine::run_maze_jobs(jobs, options, progress);
  // The traced runs, stepped again one lane at a time with every step recorded: the same runs.
  const auto traced = static_cast<std::size_t>(config.trace_runs);
  if (traced > 0) {
    r.traces.assign(config.agents.size(), std::vector<std::vector<MazeTraceStep>>(traced));
    parallel_for(config.agents.size() * traced, threads, [&](std::size_t t) {
      const std::size_t a = t / traced, i = t % traced;
      const MazeRun again = engine::trace_maze_run(jobs[a], i, options, r.traces[a][i]);
      if (again.steps != r.runs[a][i].steps) {
        throw std::logic_error(fmt::format("the trace of {} run {} is not the run it traces", config.agents[a].name, i));
      }
    });
  }
  return r;
}

// Each run's mean steps over epochs first-last (a claim's units: mean_steps is their mean).
std::vector<double> run_mean_steps(const MazeResults& r, std::size_t agent, int first, int last) {
  std::vector<double> out;
  for (const MazeRun& run : r.runs[agent]) {
    double sum = 0.0;
    for (int e = first; e <= last; ++e) sum += run.steps[static_cast<std::size_t>(e - 1)];
    out.push_back(sum / static_cast<double>(last - first + 1));
  }
  return out;
}

std::vector<double> run_capped_fraction(const MazeResults& r, std::size_t agent, int first, int last, int cap) {
  std::vector<double> out;
  for (const MazeRun& run : r.runs[agent]) {
    int capped = 0;
    for (int e = first; e <= last; ++e) capped += run.steps[static_cast<std::size_t>(e - 1)] > cap ? 1 : 0;
    out.push_back(static_cast<double>(capped) / static_cast<double>(last - first + 1));
  }
  return out;
}

double mean_steps(const MazeResults& r, std::size_t agent, int first, int last) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const MazeRun& run : r.runs[agent]) {
    for (int e = first; e <= last; ++e) {
      sum += run.steps[static_cast<std::size_t>(e - 1)];
      ++n;
    }
  }
  return n == 0 ? std::nan("") : sum / static_cast<double>(n);
}

double capped_fraction(const MazeResults& r, std::size_t agent, int first, int last, int cap) {
  std::size_t capped = 0;
  std::size_t n = 0;
  for (const MazeRun& run : r.runs[agent]) {
    for (int e = first; e <= last; ++e) {
      capped += run.steps[static_cast<std::size_t>(e - 1)] > cap ? 1 : 0;
      ++n;
    }
  }
  return n == 0 ? std::nan("") : static_cast<double>(capped) / static_cast<double>(n);
}

std::vector<Claim> maze_claims(const MazeExperimentConfig& c, const MazeResults& r) {
  std::vector<Claim> claims;
  auto index_of = [&](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < c.agents.size(); ++i) {
      if (c.agents[i].name == name) return i;
    }
    return std::nullopt;
  };
  const int switch_epoch = c.schedule.switch_after.empty() ? c.epochs : c.schedule.switch_after.front();
  const int before_first = std::max(1, switch_epoch - kWindow + 1);
  const double sp1 = c.schedule.layouts.front().shortest_path();
  for (std::size_t i = 0; i < c.agents.size(); ++i) {
    claims.push_back({fmt::format("M1[{}]", c.agents[i].name),
                      fmt::format("{}: mean steps over epochs {}-{} at most 1.5x the shortest path of the first "
                                  "layout ({})",
                                  c.agents[i].name, before_first, switch_epoch, sp1),
                      mean_steps(r, i, before_first, switch_epoch), Comparison::kAtMost, 1.5 * sp1});
    claims.back().sample = mean_sample(run_mean_steps(r, i, before_first, switch_epoch));
  }
  if (c.schedule.switch_after.empty() || switch_epoch >= c.epochs) {
    for (const char* id : {"M2", "M3", "M4", "M5"}) {
      claims.push_back(skipped_claim(id, "after the maze changes", "the maze does not change during the run"));
    }
    return claims;
  }
  const int after_first = switch_epoch + 1;
  const int last_first = std::max(after_first, c.epochs - kWindow + 1);
  // The layout in force over the final window (the last one of the schedule in the paper's setup).
  const double sp2 = c.schedule.layouts[c.schedule.layout_at(c.epochs)].shortest_path();
  const auto low = index_of("annealed-0.001");
  const auto mid = index_of("annealed-0.05");
  const auto fru = index_of("frustration");
  auto missing = [](std::string_view name) { return fmt::format("no agent named {} in this configuration", name); };
  if (!low) claims.push_back(skipped_claim("M2", "annealed-0.001 hits the cap after the switch", missing("annealed-0.001")));
  if (!fru) claims.push_back(skipped_claim("M3", "frustration re-learns a short path", missing("frustration")));
  if (!fru || !mid) {
    claims.push_back(skipped_claim("M4", "frustration no slower than annealed-0.05",
                                   missing(fru ? "annealed-0.05" : "frustration")));
  }
  if (low) {
    claims.push_back({"M2",
                      fmt::format("annealed-0.001 hits the cap in at least 90% of epochs {}-{}", after_first, c.epochs),
                      capped_fraction(r, *low, after_first, c.epochs, c.cap), Comparison::kAtLeast, 0.9});
    claims.back().sample = mean_sample(run_capped_fraction(r, *low, after_first, c.epochs, c.cap));
  }
  // M3 and M5: an agent has re-learnt when its last epochs are within twice the shortest path.
  auto relearnt = [&](const char* id, std::size_t agent, std::string_view note) {
    Claim claim{id,
                fmt::format("{}: mean steps over epochs {}-{} at most 2x the shortest path of the second layout "
                            "({}){}",
                            c.agents[agent].name, last_first, c.epochs, sp2, note),
                mean_steps(r, agent, last_first, c.epochs), Comparison::kAtMost, 2.0 * sp2};
    claim.sample = mean_sample(run_mean_steps(r, agent, last_first, c.epochs));
    return claim;
  };
  if (fru) claims.push_back(relearnt("M3", *fru, ""));
  if (!mid) claims.push_back(skipped_claim("M5", "annealed-0.05 re-learns a short path", missing("annealed-0.05")));
  if (fru && mid) {
    // "slightly faster": the frustration agent's mean steps after the switch below annealed-0.05's,
    // but not below half of them (more than twice as fast is not "slightly"). Stated from the
    // words, before measuring (docs/results.md).
    const double f_after = mean_steps(r, *fru, after_first, c.epochs);
    const double q_after = mean_steps(r, *mid, after_first, c.epochs);
    Claim m4{"M4",
             fmt::format("frustration re-learns slightly faster than annealed-0.05: its mean steps over epochs {}-{} "
                         "({:.4g}) over annealed-0.05's ({:.4g}), between 0.5 and 1",
                         after_first, c.epochs, f_after, q_after),
             f_after / q_after, Comparison::kWithin, 0.5};
    m4.threshold_high = 1.0;
    m4.sample = make_sample({run_mean_steps(r, *fru, after_first, c.epochs), run_mean_steps(r, *mid, after_first, c.epochs)},
                            [](std::span<const double> m) { return m[0] / m[1]; });
    claims.push_back(m4);
  }
  if (mid) claims.push_back(relearnt("M5", *mid, ", as M3 for the frustration agent"));
  annotate_claims(claims, "M1", "Fig. 5: before the maze changes, every agent learns the path to the goal");
  annotate_claims(claims, "M2",
                  "the agent with infT = 0.001 could not adapt to the environmental changes. [...] after change of "
                  "the maze the agent could not reach the goal position");
  annotate_claims(claims, "M3", "The agent with frustration also was able to adapt to the new changes in the environment");
  annotate_claims(claims, "M4", "[The agent with frustration adapted] and did it slightly faster than the Q agent");
  annotate_claims(claims, "M5",
                  "Only keeping the infT at the optimal level 0.05 allowed the agent to relearn the correct path to "
                  "the destination");
  return claims;
}

void write_maze_tables(const fs::path& dir, const MazeExperimentConfig& c, const MazeResults& r, int threads) {
  // The schedule as the figure draws it: each layout's epochs and shortest path.
  CsvWriter layouts(dir / "layouts.csv", {"layout", "first_epoch", "last_epoch", "shortest_path", "rows", "cols"});
  for (std::size_t l = 0, first = 1; l < c.schedule.layouts.size(); ++l) {
    const std::size_t last = l < c.schedule.switch_after.size() ? static_cast<std::size_t>(c.schedule.switch_after[l])
                                                                 : static_cast<std::size_t>(c.epochs);
    const MazeLayout& m = c.schedule.layouts[l];
    layouts.row(l + 1, first, last, m.shortest_path(), m.rows(), m.cols());
    first = last + 1;
  }
  layouts.close();
  if (!c.family.empty()) {
    // The generated layouts, in the maze file format (each can be given back as a layout file).
    for (std::size_t l = 0; l < c.schedule.layouts.size(); ++l) {
      std::ofstream f(dir / fmt::format("layout{}.txt", l + 1), std::ios::binary | std::ios::trunc);
      f << c.schedule.layouts[l].to_text();
    }
  }
  CsvWriter steps(dir / "steps.csv", {"agent", "run", "epoch", "steps", "reached", "frustration_mean", "regime"});
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (std::size_t run = 0; run < r.runs[a].size(); ++run) {
      const MazeRun& m = r.runs[a][run];
      for (std::size_t e = 0; e < m.steps.size(); ++e) {
        const int reached = m.steps[e] <= c.cap ? 1 : 0;
        if (m.frustration_mean.empty()) {
          steps.row(c.agents[a].name, run, e + 1, m.steps[e], reached, "", "");
        } else {
          steps.row(c.agents[a].name, run, e + 1, m.steps[e], reached, m.frustration_mean[e], to_string(m.regime[e]));
        }
      }
    }
  }
  steps.close();

  // Per run, what the sweeps compare (as soc compare's runs.csv): the mean steps over the 20 epochs
  // before the first switch (all of them when fewer), after it, the share of capped epochs after
  // it, the epochs it took to recover (compare.hpp; empty when the run never recovered), and the
  // steps of the whole run (a capped epoch counts cap + 1): what a fixed temperature pays before the
  // switch for what it gains after.
  CsvWriter per_run(dir / "runs.csv", {"agent", "run", "pre_mean_steps", "post_mean_steps", "capped_fraction_after",
                                       "recovery_epochs", "total_steps"});
  const int sw = c.schedule.switch_after.empty() ? c.epochs : std::min(c.schedule.switch_after.front(), c.epochs);
  const double shortest = c.schedule.layouts[std::min<std::size_t>(1, c.schedule.layouts.size() - 1)].shortest_path();
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (std::size_t run = 0; run < r.runs[a].size(); ++run) {
      const std::vector<int>& st = r.runs[a][run].steps;
      double pre = 0.0, post = 0.0, capped = 0.0;
      std::int64_t total = 0;
      for (const int n : st) total += n;
      const int from = std::max(0, sw - 20);
      for (int e = from; e < sw; ++e) pre += st[static_cast<std::size_t>(e)];
      for (int e = sw; e < c.epochs; ++e) {
        post += st[static_cast<std::size_t>(e)];
        capped += st[static_cast<std::size_t>(e)] > c.cap ? 1.0 : 0.0;
      }
      const int after = c.epochs - sw;
      const double nan = std::nan("");
      const std::optional<int> rec = after > 0 ? recovery_epochs(st, sw, shortest) : std::nullopt;
      per_run.row(c.agents[a].name, run, sw > from ? pre / (sw - from) : nan, after > 0 ? post / after : nan,
                  after > 0 ? capped / after : nan, rec ? static_cast<double>(*rec) : nan, total);
    }
  }
  per_run.close();

  // Summary statistics per agent and epoch; every (agent, epoch) has its own bootstrap stream.
  struct Row {
    std::size_t agent;
    int epoch;
    double mean, median, capped;
  };
  std::vector<Row> rows;
  BootstrapIntervals intervals;
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (int e = 1; e <= c.epochs; ++e) {
      std::vector<double> xs;
      xs.reserve(r.runs[a].size());
      std::size_t capped = 0;
      for (const MazeRun& m : r.runs[a]) {
        const int s = m.steps[static_cast<std::size_t>(e - 1)];
        xs.push_back(s);
        capped += s > c.cap ? 1 : 0;
      }
      rows.push_back({a, e, mean(xs), median(xs), static_cast<double>(capped) / static_cast<double>(xs.size())});
      // The column again when its interval is computed: no copy of every (agent, epoch) column.
      intervals.add_built(
          [&runs = r.runs[a], e] {
            std::vector<double> column;
            column.reserve(runs.size());
            for (const MazeRun& m : runs) column.push_back(m.steps[static_cast<std::size_t>(e - 1)]);
            return column;
          },
          make_stream(c.run.seed, "maze/bootstrap", c.agents[a].name, static_cast<std::uint64_t>(e)));
    }
  }
  const std::vector<Interval> ci = intervals.compute(c.run.bootstrap, c.run.confidence, threads);
  CsvWriter summary(dir / "summary.csv", {"agent", "epoch", "mean", "ci_low", "ci_high", "median", "capped_fraction"});
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& w = rows[i];
    summary.row(c.agents[w.agent].name, w.epoch, w.mean, ci[i].low, ci[i].high, w.median, w.capped);
  }
  summary.close();

  if (!r.traces.empty()) {
    CsvWriter trace(dir / "trace.csv", {"agent", "run", "epoch", "step", "state", "action", "outcome", "frustration",
                                        "temperature", "regime"});
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      for (std::size_t run = 0; run < r.traces[a].size(); ++run) {
        for (const MazeTraceStep& t : r.traces[a][run]) {
          trace.row(c.agents[a].name, run, t.epoch, t.step, t.state, t.action, to_string(t.event), t.frustration,
                    t.temperature, t.regime < 0 ? std::string_view() : to_string(static_cast<Regime>(t.regime)));
        }
      }
    }
    trace.close();
  }
}

namespace {

// The Fig. 3-style figure of a traced run: each frustration agent's run 0, frustration over its
// steps (all epochs end to end), the regimes shaded behind, the maze's change marked. trace.csv
// is read a line at a time (a capped agent's run has 10^5 steps and more); a run of more than
// 4000 steps is drawn in 4000 bins, each its mean frustration and its most frequent regime.
bool draw_trace(const fs::path& dir, const std::vector<int>& switch_after) {
  const fs::path file = dir / "trace.csv";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("{}: cannot be read", file.string()));
  struct Trace {
    std::string agent;
    std::vector<double> f;
    std::vector<int> regime;
    std::vector<int> switches;  // the global steps at which a switch epoch begins
    int last_epoch = 0;
  };
  std::vector<Trace> traces;
  std::string line;
  std::getline(in, line);
  if (line != "agent,run,epoch,step,state,action,outcome,frustration,temperature,regime") {
    throw ConfigError(fmt::format("{}:1: not the header of a soc trace", file.string()));
  }
  const std::array<std::string_view, 4> regimes = {"control", "frustrated", "helpless", "elation"};
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    std::vector<std::string_view> cells;
    for (std::size_t from = 0;;) {
      const std::size_t comma = line.find(',', from);
      cells.emplace_back(std::string_view(line).substr(from, comma == std::string::npos ? std::string::npos : comma - from));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (cells.size() != 10) throw ConfigError(fmt::format("{}:{}: {} cells where the header has 10", file.string(), n, cells.size()));
    if (cells[1] != "0" || cells[7].empty()) continue;  // run 0 of the agents with frustration
    require_text(fmt::format("{}:{}", file.string(), n), "the agent", cells[0], TextKind::kName);
    if (traces.empty() || traces.back().agent != cells[0]) traces.push_back({std::string(cells[0]), {}, {}, {}, 0});
    Trace& t = traces.back();
    double f = 0.0;
    int epoch = 0;
    const auto [fe, fc] = std::from_chars(cells[7].data(), cells[7].data() + cells[7].size(), f);
    const auto [ee, ec] = std::from_chars(cells[2].data(), cells[2].data() + cells[2].size(), epoch);
    const auto regime = std::find(regimes.begin(), regimes.end(), cells[9]);
    if (fc != std::errc() || ec != std::errc() || !std::isfinite(f) || regime == regimes.end()) {
      throw ConfigError(fmt::format("{}:{}: not a step of a soc trace", file.string(), n));
    }
    if (epoch != t.last_epoch) {
      for (int s : switch_after) {
        if (epoch == s + 1) t.switches.push_back(static_cast<int>(t.f.size()));
      }
      t.last_epoch = epoch;
    }
    t.f.push_back(f);
    t.regime.push_back(static_cast<int>(regime - regimes.begin()));
  }
  if (traces.empty()) return true;  // no agent with frustration was traced

  constexpr std::size_t kBins = 4000;
  const std::array<const char*, 4> colours = {"#ffffff", "#f5b041", "#c0392b", "#58d68d"};
  std::ofstream dat(dir / "trace.dat", std::ios::binary | std::ios::trunc);
  dat << "# step frustration (bin mean), then the regime segments: from to regime, one pair of blocks per agent\n";
  std::string body =
      "set datafile commentschars '#'\n"
      "set xlabel 'step (every epoch of run 0, end to end)'\n"
      "set ylabel 'frustration f'\n"
      "set grid ytics lc rgb '#dddddd'\n"
      "set key outside right top box opaque\n"
      "set style fill solid 0.35 noborder\n";
  body += fmt::format("set multiplot layout {},1\n", traces.size());
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const Trace& t = traces[i];
    const std::size_t bin = std::max<std::size_t>(1, (t.f.size() + kBins - 1) / kBins);
    dat << "# " << t.agent << " frustration\n";
    std::vector<int> bin_regime;
    double top = 0.0, bottom = 0.0;
    for (std::size_t from = 0; from < t.f.size(); from += bin) {
      const std::size_t to = std::min(t.f.size(), from + bin);
      double sum = 0.0;
      std::array<std::size_t, 4> counts{};
      for (std::size_t k = from; k < to; ++k) {
        sum += t.f[k];
        ++counts[static_cast<std::size_t>(t.regime[k])];
      }
      const double mean_f = sum / static_cast<double>(to - from);
      top = std::max(top, mean_f);
      bottom = std::min(bottom, mean_f);
      dat << from + 1 << ' ' << mean_f << '\n';
      // A bin is shaded by the regime other than control it spent most steps in, if any: a
      // spell of frustration shorter than a bin stays visible.
      const auto most = std::max_element(counts.begin() + 1, counts.end());
      bin_regime.push_back(*most > 0 ? static_cast<int>(most - counts.begin()) : 0);
    }
    dat << "\n\n# " << t.agent << " regimes: from to regime\n";
    std::size_t segments = 0;
    for (std::size_t b = 0; b < bin_regime.size();) {
      std::size_t e = b;
      while (e < bin_regime.size() && bin_regime[e] == bin_regime[b]) ++e;
      if (bin_regime[b] != 0) {
        dat << b * bin + 1 << ' ' << std::min(t.f.size(), e * bin) << ' ' << bin_regime[b] << '\n';
        ++segments;
      }
      b = e;
    }
    if (segments == 0) dat << "0 0 0\n";  // a block gnuplot can read
    dat << "\n\n";
    body += "unset arrow\nunset label\n";
    body += fmt::format("set title {}\n", gnuplot_quote(fmt::format("{}, run 0: {} steps{}", t.agent, t.f.size(),
                                                                    bin > 1 ? fmt::format(" (bins of {})", bin) : "")));
    const double height = (top > 0.0 ? top : 1.0) * 1.08;
    const double low = bottom < 0.0 ? bottom * 1.08 : 0.0;
    body += fmt::format("set xrange [1:{}]\nset yrange [{}:{}]\n", t.f.size(), low, height);
    for (int s : t.switches) {
      body += fmt::format(
          "set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lw 1.5 lc rgb '#444444' front\n"
          "set label 'maze changes' at {0}, graph 0.94 offset 0.8,0 font ',11' tc rgb '#444444' front\n",
          s + 1);
    }
    // Each regime's segments as boxes the full height of the plot, behind the line.
    std::string plot = "plot ";
    for (std::size_t g = 1; g < 4; ++g) {
      plot += fmt::format(
          "'trace.dat' index {0} using (($1+$2)/2):($3=={1} ? {2} : NaN):(($2-$1)/2+0.5):({3}) "
          "with boxxyerror lc rgb '{4}' title '{5}', ",
          2 * i + 1, g, (height + low) / 2, (height - low) / 2, colours[g], regimes[g]);
    }
    plot += fmt::format("'trace.dat' index {} using 1:2 with lines lw 1.5 lc rgb '#1b2631' title 'frustration'\n", 2 * i);
    body += plot;
  }
  body += "unset multiplot\n";
  dat.close();
  return run_gnuplot(dir, "trace", svg_and_png("trace", body, 1000, 300 + 260 * static_cast<int>(traces.size())));
}

struct PlotInputs {
  std::vector<std::string> agents;
  std::vector<int> switch_after;
  std::vector<std::array<int, 3>> shortest;  // per layout: first epoch, last epoch, shortest path
  int epochs = 0;
};

bool draw_fig5(const fs::path& dir, const CsvTable& summary, const PlotInputs& in) {
  const std::size_t c_agent = summary.column("agent");
  const std::size_t c_epoch = summary.column("epoch");
  const std::size_t c_mean = summary.column("mean");
  const std::size_t c_lo = summary.column("ci_low");
  const std::size_t c_hi = summary.column("ci_high");
  std::ofstream dat(dir / "fig5.dat", std::ios::binary | std::ios::trunc);
  dat << "# epoch mean ci_low ci_high, one block per agent (from summary.csv)\n";
  for (const std::string& agent : in.agents) {
    dat << "# " << agent << "\n";
    for (const auto& row : summary.rows) {
      if (row[c_agent] == agent) dat << row[c_epoch] << ' ' << row[c_mean] << ' ' << row[c_lo] << ' ' << row[c_hi] << '\n';
    }
    dat << "\n\n";
  }
  // The shortest path of each layout, as a step line.
  dat << "# shortest path\n";
  for (const auto& [from, to, shortest] : in.shortest) dat << from << ' ' << shortest << "\n" << to << ' ' << shortest << '\n';
  dat.close();

  std::string body =
      "set datafile commentschars '#'\n"
      "set logscale y\n"
      "set format y '10^{%T}'\n"
      "set xlabel 'epoch'\n"
      "set ylabel 'steps to the goal (mean and 95% CI over runs)'\n"
      "set key top left box opaque\n"
      "set grid ytics lc rgb '#dddddd'\n"
      "set style fill transparent solid 0.22 noborder\n";
  body += fmt::format("set xrange [1:{}]\n", in.epochs);
  for (int s : in.switch_after) {
    body += fmt::format(
        "set arrow from {0}.5, graph 0 to {0}.5, graph 1 nohead dt 2 lw 1.5 lc rgb '#444444'\n"
        "set label 'maze changes' at {0}.5, graph 0.96 offset 0.8,0 font ',11' tc rgb '#444444'\n",
        s);
  }
  std::string plots;
  for (std::size_t i = 0; i < in.agents.size(); ++i) {
    const char* col = series_colour(i);
    plots += fmt::format("'fig5.dat' index {0} using 1:3:4 with filledcurves lc rgb '{1}' notitle, ", i, col);
    plots += fmt::format("'fig5.dat' index {0} using 1:2 with lines lw 2 lc rgb '{1}' title {2}, ", i, col,
                         gnuplot_quote(in.agents[i]));
  }
  if (!in.shortest.empty()) {
    plots += fmt::format("'fig5.dat' index {} using 1:2 with lines dt 3 lw 1.5 lc rgb 'black' title 'shortest path'",
                         in.agents.size());
  } else if (!plots.empty()) {
    plots.resize(plots.size() - 2);
  }
  body += "plot " + plots + "\n";
  return run_gnuplot(dir, "fig5", svg_and_png("fig5", body));
}

}  // namespace

bool plot_maze(const fs::path& dir) {
  const nlohmann::json m = read_plot_manifest(dir);
  PlotInputs p;
  const nlohmann::json& cfg = m.at("config");
  p.epochs = cfg.at("maze").at("epochs").get<int>();
  p.switch_after = cfg.at("maze").at("switch_after").get<std::vector<int>>();
  const CsvTable summary = read_csv(dir / "summary.csv");
  p.agents = distinct_values(summary, "agent", TextKind::kName);
  // Outputs of soc before layouts.csv existed are drawn without the shortest-path line.
  if (fs::exists(dir / "layouts.csv")) {
    const CsvTable layouts = read_csv(dir / "layouts.csv");
    const std::size_t first = layouts.column("first_epoch"), last = layouts.column("last_epoch"),
                      shortest = layouts.column("shortest_path");
    for (const auto& row : layouts.rows) {
      p.shortest.push_back({std::stoi(row[first]), std::stoi(row[last]), std::stoi(row[shortest])});
    }
  }
  const bool fig5 = draw_fig5(dir, summary, p);
  return (fs::exists(dir / "trace.csv") ? draw_trace(dir, p.switch_after) : true) && fig5;
}

namespace {
WorkEstimate maze_work(const MazeExperimentConfig& c) {
  const double runs = static_cast<double>(c.agents.size()) * static_cast<double>(c.run.runs);
  // Every epoch capped is the most a run can take; one CSV row (~64 bytes) per epoch, and per
  // step of a traced run (~80 bytes, held in memory and written to trace.csv).
  const double traced = static_cast<double>(c.agents.size()) * c.trace_runs * c.epochs * (c.cap + 1.0);
  WorkEstimate w{runs * c.epochs * (c.cap + 1.0) + traced, runs * c.epochs * 64.0 + traced * 80.0};
  w.trace_bytes = traced * 80.0;
  // One bootstrap interval per (agent, epoch), over the runs.
  w.resampled = bootstrap_work(static_cast<double>(c.agents.size()) * c.epochs, static_cast<double>(c.run.runs), c.run.bootstrap);
  return w;
}
std::size_t maze_tasks(const MazeExperimentConfig& c) { return c.agents.size() * static_cast<std::size_t>(c.run.runs); }
nlohmann::json maze_engine_record(const MazeExperimentConfig& c, int threads) {
  return engine::engine_record(c.agents, engine::experiment_engine_options(c.engine, threads));
}
}  // namespace

namespace {
const ExperimentSpec<MazeExperimentConfig, MazeResults>& maze_spec() {
  static const ExperimentSpec<MazeExperimentConfig, MazeResults> spec{
      .name = kExperiment.data(),
      .default_config = "configs/maze.toml",
      .parse = parse_maze_config,
      .work = maze_work,
      .progress_label = "maze runs",
      .tasks = maze_tasks,
      .run = run_maze,
      .write = write_maze_tables,
      .claims = maze_claims,
      .plot = plot_maze,
      .figures = {"fig5.svg"},
      .engine = maze_engine_record};
  return spec;
}
}  // namespace

ExperimentResult maze_experiment(const RunOptions& options) { return run_experiment(maze_spec(), options); }

const ExperimentDef& maze_definition() {
  static const ExperimentDef def = define_experiment(
      maze_spec(),
      {.summary = "the changing maze of the paper's Fig. 5: annealed Q agents against the frustration agent",
       .tables = {"runs.csv", "summary.csv", "steps.csv"},
       .metric = {"post_mean_steps", "agent", "", Better::kLower, "frustration"},
       .python = {"summary", "steps", "trace"},
      });
  return def;
}

}  // namespace soc
