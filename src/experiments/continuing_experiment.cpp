#include "soc/experiments/continuing.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <span>

#include <fmt/format.h>

#include "soc/core/comparison.hpp"
#include "soc/core/error.hpp"
#include "soc/core/parallel.hpp"
#include "soc/core/stats.hpp"
#include "soc/engine/maze_engine.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/output_dir.hpp"
#include "soc/io/plot.hpp"
#include "soc/io/progress.hpp"

namespace soc {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kExperiment = "continuing";

bool has_agent(const ContinuingConfig& c, std::string_view name) {
  return std::any_of(c.agents.begin(), c.agents.end(), [&](const NamedAgent& a) { return a.name == name; });
}
std::size_t agent_index(const ContinuingConfig& c, std::string_view name) {
  std::size_t i = 0;
  while (c.agents[i].name != name) ++i;
  return i;
}
}  // namespace

ContinuingConfig parse_continuing_config(Config& config) {
  ContinuingConfig c;
  ConfigSection root = config.root();
  c.run = read_run_settings(root.section("run"), 100);
  ConfigSection maze = root.section("maze");
  c.steps = maze.integer("steps", 3000, 1, kMaxContinuingSteps);
  read_maze_layouts(maze,
                    {find_data_file("data/mazes/sutton_barto_blocking_1.txt").string(),
                     find_data_file("data/mazes/sutton_barto_blocking_2.txt").string()},
                    c.schedule, c.family);
  for (std::int64_t s : maze.integers("switch_after_steps", {1000}, 1, c.steps - 1)) {
    c.schedule.switch_after_steps.push_back(s);
  }
  try {
    c.schedule.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(
        fmt::format("{}: {}: {}", maze.where("switch_after_steps"), maze.name("switch_after_steps"), e.what()));
  }
  ConfigSection rewards = maze.section("rewards");
  c.rewards.move = rewards.number("move", 0.0);
  c.rewards.bump = rewards.number("bump", 0.0);
  c.rewards.goal = rewards.number("goal", 1.0);
  c.agents = parse_agents(root.section("agents"), maze_outcome_events());
  if (c.agents.empty()) throw ConfigError(root.section("agents").where("") + ": no agents: add an [agents.NAME] table");
  {
    ConfigSection vs = root.section("versus");
    c.baseline = vs.string("baseline", has_agent(c, "dyna-q+") ? "dyna-q+" : c.agents.front().name);
    if (!has_agent(c, c.baseline)) vs.fail("baseline", fmt::format("\"{}\" is not one of the [agents]", c.baseline));
  }
  c.engine = read_engine(root.section("run"));
  c.every = root.section("output").integer("every", 10, 1, c.steps);
  config.check_unknown();
  return c;
}

ContinuingResults run_continuing(const ContinuingConfig& c, int threads, Progress* progress) {
  const auto runs = static_cast<std::size_t>(c.run.runs);
  ContinuingResults r;
  r.runs.assign(c.agents.size(), std::vector<MazeRun>(runs));
  std::vector<std::vector<std::uint64_t>> keys(c.agents.size(), std::vector<std::uint64_t>(runs));
  std::vector<engine::MazeJob> jobs;
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    for (std::size_t i = 0; i < runs; ++i) keys[a][i] = stream_key(c.run.seed, kExperiment, c.agents[a].name, i);
    jobs.push_back({.schedule = &c.schedule, .rewards = &c.rewards, .steps = c.steps, .agent = &c.agents[a],
                    .keys = keys[a], .out = r.runs[a]});
  }
  engine::run_maze_jobs(jobs, engine::experiment_engine_options(c.engine, threads), progress);
  return r;
}

std::int64_t goals_by(const MazeRun& run, std::int64_t step) {
  std::int64_t t = 0, goals = 0;
  for (const int n : run.steps) {
    t += n;
    if (t > step) break;
    ++goals;
  }
  return goals;
}

namespace {

// The steps at which cumulative.csv has a row: 0, every, 2 every, ..., and the run's last.
std::vector<std::int64_t> sampled_steps(const ContinuingConfig& c) {
  std::vector<std::int64_t> at;
  for (std::int64_t t = 0; t < c.steps; t += c.every) at.push_back(t);
  at.push_back(c.steps);
  return at;
}

// Per run, its goals by each sampled step (one pass over its epochs).
std::vector<std::vector<double>> cumulative_goals(const std::vector<MazeRun>& runs, std::span<const std::int64_t> at) {
  std::vector<std::vector<double>> out(at.size(), std::vector<double>(runs.size()));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::int64_t t = 0, goals = 0;
    std::size_t e = 0;
    for (std::size_t k = 0; k < at.size(); ++k) {
      while (e < runs[r].steps.size() && t + runs[r].steps[e] <= at[k]) {
        t += runs[r].steps[e++];
        ++goals;
      }
      out[k][r] = static_cast<double>(goals);
    }
  }
  return out;
}

std::vector<double> total_goals(const std::vector<MazeRun>& runs) {
  std::vector<double> v;
  for (const MazeRun& m : runs) v.push_back(static_cast<double>(m.steps.size()));
  return v;
}

}  // namespace

std::vector<Claim> continuing_claims(const ContinuingConfig& c, const ContinuingResults& r) {
  std::vector<Claim> claims;
  if (!has_agent(c, "dyna-q+") || !has_agent(c, "dyna-q")) {
    claims.push_back(skipped_claim("C1", "Dyna-Q+ ends a run with more goals than Dyna-Q",
                                   "needs agents named \"dyna-q+\" and \"dyna-q\""));
    return claims;
  }
  const std::vector<double> plus = total_goals(r.runs[agent_index(c, "dyna-q+")]);
  const std::vector<double> q = total_goals(r.runs[agent_index(c, "dyna-q")]);
  Claim c1{"C1",
           fmt::format("dyna-q+ reaches the goal more often than dyna-q over the run's {} steps (mean goals)", c.steps),
           mean(plus), Comparison::kAbove, mean(q)};
  c1.sample = make_sample({plus, q}, [](std::span<const double> m) { return m[0]; },
                          [](std::span<const double> m) { return m[1]; });
  claims.push_back(c1);
  annotate_claims(claims, "C1",
                  "(beyond the paper; Sutton & Barto 2018, Figs. 8.4 and 8.5) the exploration bonus of Dyna-Q+ "
                  "gathers more reward than Dyna-Q on a maze that changes");
  return claims;
}

void write_continuing_tables(const fs::path& dir, const ContinuingConfig& c, const ContinuingResults& r,
                             int threads) {
  {
    CsvWriter layouts(dir / "layouts.csv", {"layout", "first_step", "last_step", "shortest_path", "rows", "cols"});
    std::int64_t first = 1;
    for (std::size_t l = 0; l < c.schedule.layouts.size(); ++l) {
      const MazeLayout& m = c.schedule.layouts[l];
      const std::int64_t last = l < c.schedule.switch_after_steps.size() ? c.schedule.switch_after_steps[l] : c.steps;
      layouts.row(l + 1, first, last, m.shortest_path(), m.rows(), m.cols());
      first = last + 1;
    }
    layouts.close();
  }
  if (!c.family.empty()) {
    for (std::size_t l = 0; l < c.schedule.layouts.size(); ++l) {
      std::ofstream f(dir / fmt::format("layout{}.txt", l + 1), std::ios::binary | std::ios::trunc);
      f << c.schedule.layouts[l].to_text();
    }
  }
  {
    CsvWriter episodes(dir / "episodes.csv",
                       {"agent", "run", "episode", "steps", "end_step", "frustration_mean", "regime"});
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      for (std::size_t run = 0; run < r.runs[a].size(); ++run) {
        const MazeRun& m = r.runs[a][run];
        std::int64_t t = 0;
        for (std::size_t e = 0; e < m.steps.size(); ++e) {
          t += m.steps[e];
          if (m.frustration_mean.empty()) {
            episodes.row(c.agents[a].name, run, e + 1, m.steps[e], t, "", "");
          } else {
            episodes.row(c.agents[a].name, run, e + 1, m.steps[e], t, m.frustration_mean[e], to_string(m.regime[e]));
          }
        }
      }
    }
    episodes.close();
  }
  const std::int64_t sw = c.schedule.switch_after_steps.empty() ? c.steps : c.schedule.switch_after_steps.front();
  {
    CsvWriter runs(dir / "runs.csv", {"agent", "run", "goals", "goals_before_switch", "goals_after_switch"});
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      for (std::size_t run = 0; run < r.runs[a].size(); ++run) {
        const MazeRun& m = r.runs[a][run];
        const auto goals = static_cast<std::int64_t>(m.steps.size());
        const std::int64_t before = goals_by(m, sw);
        if (sw < c.steps) {
          runs.row(c.agents[a].name, run, goals, before, goals - before);
        } else {
          runs.row(c.agents[a].name, run, goals, before, "");
        }
      }
    }
    runs.close();
  }
  // cumulative.csv: every (agent, sampled step) its own bootstrap stream.
  const std::vector<std::int64_t> at = sampled_steps(c);
  BootstrapIntervals intervals;
  std::vector<double> means;
  for (std::size_t a = 0; a < c.agents.size(); ++a) {
    std::vector<std::vector<double>> goals = cumulative_goals(r.runs[a], at);
    for (std::size_t k = 0; k < at.size(); ++k) {
      means.push_back(mean(goals[k]));
      intervals.add(std::move(goals[k]), make_stream(c.run.seed, "continuing/bootstrap", c.agents[a].name,
                                                     static_cast<std::uint64_t>(at[k])));
    }
  }
  const std::vector<Interval> ci = intervals.compute(c.run.bootstrap, c.run.confidence, threads);
  {
    CsvWriter cumulative(dir / "cumulative.csv", {"agent", "step", "mean", "ci_low", "ci_high"});
    for (std::size_t a = 0, i = 0; a < c.agents.size(); ++a) {
      for (std::size_t k = 0; k < at.size(); ++k, ++i) {
        cumulative.row(c.agents[a].name, at[k], means[i], ci[i].low, ci[i].high);
      }
    }
    cumulative.close();
  }
  // versus.csv: each agent against the baseline over its runs' goals (more is better), with the
  // statistics of soc/core/comparison.hpp (the runs of two agents are independent groups).
  {
    const std::size_t base = agent_index(c, c.baseline);
    const std::vector<double> baseline = total_goals(r.runs[base]);
    CsvWriter t(dir / "versus.csv", {"agent", "baseline", "metric", "iqm", "iqm_low", "iqm_high", "difference",
                                     "difference_low", "difference_high", "p_improvement", "p_improvement_low",
                                     "p_improvement_high", "runs"});
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      const std::vector<double> x = total_goals(r.runs[a]);
      Rng rng = make_stream(c.run.seed, "continuing/versus", fmt::format("{}/{}", c.agents[a].name, c.baseline), 0);
      const Estimate iqm = interquartile_mean_ci(x, c.run.bootstrap, c.run.confidence, rng);
      const Estimate d = mean_difference(x, baseline, c.run.bootstrap, c.run.confidence, rng);
      const Estimate p =
          probability_of_improvement_ci(x, baseline, Better::kHigher, c.run.bootstrap, c.run.confidence, rng);
      t.row(c.agents[a].name, c.baseline, "goals", iqm.value, iqm.interval.low, iqm.interval.high, d.value,
            d.interval.low, d.interval.high, p.value, p.interval.low, p.interval.high, x.size());
    }
    t.close();
  }
}

bool plot_continuing(const fs::path& dir) {
  const nlohmann::json m = read_plot_manifest(dir);
  const nlohmann::json& maze = m.at("config").at("maze");
  const auto switches = maze.at("switch_after_steps").get<std::vector<std::int64_t>>();
  const auto steps = maze.at("steps").get<std::int64_t>();
  const CsvTable cumulative = read_csv(dir / "cumulative.csv");
  const std::vector<std::string> agents = distinct_values(cumulative, "agent", TextKind::kName);
  const std::size_t c_agent = cumulative.column("agent"), c_step = cumulative.column("step"),
                    c_mean = cumulative.column("mean"), c_lo = cumulative.column("ci_low"),
                    c_hi = cumulative.column("ci_high");
  std::ofstream dat(dir / "cumulative.dat", std::ios::binary | std::ios::trunc);
  dat << "# step mean ci_low ci_high, one block per agent (from cumulative.csv)\n";
  for (const std::string& agent : agents) {
    dat << "# " << agent << "\n";
    for (const auto& row : cumulative.rows) {
      if (row[c_agent] == agent) dat << row[c_step] << ' ' << row[c_mean] << ' ' << row[c_lo] << ' ' << row[c_hi] << '\n';
    }
    dat << "\n\n";
  }
  dat.close();
  std::string body =
      "set datafile commentschars '#'\n"
      "set xlabel 'time steps'\n"
      "set ylabel 'cumulative reward: goals reached (mean and 95% CI over runs)'\n"
      "set key top left box opaque\n"
      "set grid ytics lc rgb '#dddddd'\n"
      "set style fill transparent solid 0.22 noborder\n";
  body += fmt::format("set xrange [0:{}]\nset yrange [0:*]\n", steps);
  for (const std::int64_t s : switches) {
    body += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lw 1.5 lc rgb '#444444'\n"
        "set label 'maze changes' at {0}, graph 0.96 offset 0.8,0 font ',11' tc rgb '#444444'\n",
        s);
  }
  std::string plots;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const char* col = series_colour(i);
    plots += fmt::format("'cumulative.dat' index {0} using 1:3:4 with filledcurves lc rgb '{1}' notitle, ", i, col);
    plots += fmt::format("'cumulative.dat' index {0} using 1:2 with lines lw 2 lc rgb '{1}' title {2}, ", i, col,
                         gnuplot_quote(agents[i]));
  }
  if (!plots.empty()) plots.resize(plots.size() - 2);
  body += "plot " + plots + "\n";
  return run_gnuplot(dir, "cumulative", svg_and_png("cumulative", body));
}

namespace {
WorkEstimate continuing_work(const ContinuingConfig& c) {
  const auto runs = static_cast<double>(c.run.runs);
  const auto steps = static_cast<double>(c.steps);
  WorkEstimate w{};
  int shortest = 1'000'000;
  for (const MazeLayout& m : c.schedule.layouts) shortest = std::min(shortest, std::max(1, m.shortest_path()));
  for (const NamedAgent& a : c.agents) {
    w.steps += runs * steps * work_per_step(a.spec);
    w.bytes += runs * (steps / shortest + 1.0) * 64.0;  // episodes.csv, one row an epoch at most
  }
  const double points = std::floor((steps - 1.0) / static_cast<double>(c.every)) + 2.0;
  w.resampled = bootstrap_work(static_cast<double>(c.agents.size()) * points, runs, c.run.bootstrap);
  return w;
}
std::size_t continuing_tasks(const ContinuingConfig& c) {
  return c.agents.size() * static_cast<std::size_t>(c.run.runs);
}
nlohmann::json continuing_engine_record(const ContinuingConfig& c, int threads) {
  return engine::engine_record(c.agents, engine::experiment_engine_options(c.engine, threads));
}

const ExperimentSpec<ContinuingConfig, ContinuingResults>& continuing_spec() {
  static const ExperimentSpec<ContinuingConfig, ContinuingResults> spec{
      .name = kExperiment.data(),
      .default_config = "configs/sutton_barto_blocking.toml",
      .parse = parse_continuing_config,
      .work = continuing_work,
      .progress_label = "continuing runs",
      .tasks = continuing_tasks,
      .run = run_continuing,
      .write = write_continuing_tables,
      .claims = continuing_claims,
      .plot = plot_continuing,
      .figures = {"cumulative.svg"},
      .engine = continuing_engine_record};
  return spec;
}
}  // namespace

ExperimentResult continuing_experiment(const RunOptions& options) { return run_experiment(continuing_spec(), options); }

const ExperimentDef& continuing_definition() {
  static const ExperimentDef def = define_experiment(
      continuing_spec(),
      {.summary = "Sutton & Barto's continuing protocol (blocking and shortcut mazes): cumulative reward against "
                  "time steps",
       .tables = {"runs.csv", "cumulative.csv", "episodes.csv"},
       .metric = {"goals", "agent", "", Better::kHigher, "dyna-q+"},
       .python = {"cumulative", "runs", ""},
       .from_paper = false,
       .in_replicate = false});
  return def;
}

}  // namespace soc
