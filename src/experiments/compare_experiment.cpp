#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "soc/core/comparison.hpp"
#include "soc/core/error.hpp"
#include "soc/core/stats.hpp"
#include "soc/engine/maze_engine.hpp"
#include "soc/experiments/compare.hpp"
#include "soc/experiments/maze.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/output_dir.hpp"
#include "soc/io/plot.hpp"
#include "soc/io/progress.hpp"

namespace soc {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kExperiment = "compare";
constexpr const char* kDefaultConfig = "configs/compare.toml";
constexpr int kPreWindow = 20;
}  // namespace

namespace {
// The spec with its main parameter set to v (soc::with_main_value), or a ConfigError naming the value.
AgentSpec with_main_parameter(const AgentSpec& spec, double v) {
  try {
    return with_main_value(spec, v);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(fmt::format("sweep value {} for {}: {}", v, main_parameter(spec), e.what()));
  }
}
}  // namespace

CompareConfig parse_compare_config(Config& config) {
  CompareConfig c;
  ConfigSection root = config.root();
  c.run = read_run_settings(root.section("run"), 100);
  c.engine = read_engine(root.section("run"));
  ConfigSection rw = root.section("rewards");
  c.rewards.move = rw.number("move", 0.0);
  c.rewards.bump = rw.number("bump", -0.5);
  c.rewards.goal = rw.number("goal", 10.0);
  ConfigSection mazes = root.section("mazes");
  for (const std::string& name : mazes.named_tables("maze", {"layouts"})) {
    ConfigSection m = mazes.section(name);
    CompareMaze cm;
    cm.name = name;
    cm.epochs = static_cast<int>(m.integer("epochs", 140, 2, 1000000));
    cm.cap = static_cast<int>(m.integer("cap", 5000, 1, 1000000000));
    const auto files = m.paths("layouts", {});
    if (files.size() != 2) m.fail("layouts", "needs exactly two maze files: before and after the change");
    for (const auto& f : files) cm.schedule.layouts.push_back(MazeLayout::load(f));
    // At least one full 5-epoch window after the change, or recovery could never be measured.
    cm.schedule.switch_after = {static_cast<int>(m.integer("switch_after", cm.epochs / 2, kPreWindow, cm.epochs - 5))};
    try {
      cm.schedule.validate();
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: {}: {}", m.where("layouts"), m.name("layouts"), e.what()));
    }
    c.mazes.push_back(std::move(cm));
  }
  if (c.mazes.empty()) throw ConfigError(mazes.where("") + ": no mazes: add at least one [mazes.NAME] table");
  c.agents = parse_agents(root.section("agents"), maze_outcome_events());
  {
    ConfigSection vs = root.section("versus");
    const auto named = [&](const std::string& n) {
      return std::any_of(c.agents.begin(), c.agents.end(), [&](const NamedAgent& a) { return a.name == n; });
    };
    c.baseline = vs.string("baseline", named("frustration") ? "frustration" : c.agents.front().name);
    if (!named(c.baseline)) vs.fail("baseline", fmt::format("\"{}\" is not one of the [agents]", c.baseline));
  }
  ConfigSection sw = root.section("sweep");
  c.sweep_maze = sw.string("maze", c.mazes.front().name);
  if (std::none_of(c.mazes.begin(), c.mazes.end(), [&](const CompareMaze& m) { return m.name == c.sweep_maze; })) {
    sw.fail("maze", fmt::format("\"{}\" is not one of the [mazes]", c.sweep_maze));
  }
  c.sweep_runs = sw.integer("runs", 50, 1, 10000000);
  ConfigSection values = sw.section("values");
  for (const NamedAgent& a : c.agents) {
    if (!values.has(a.name)) continue;
    const std::vector<double> vals = values.numbers(a.name, {});
    if (vals.empty()) values.fail(a.name, "needs at least one value");
    for (double v : vals) {  // validates every value now
      try {
        with_main_parameter(a.spec, v);
      } catch (const ConfigError& e) {
        values.fail(a.name, e.what());
      }
    }
    c.sweeps.push_back({a.name, std::string(main_parameter(a.spec)), vals});
  }
  // The values of agents that --agents left out are not typos.
  for (const std::string& gone : config.dropped_tables("agents")) values.ignore(gone);
  config.check_unknown();
  return c;
}

namespace {

struct MetricSet {
  std::vector<double> pre, auc, capped, recovery_censored;
  std::vector<double> recovered;  // recovery epochs of the runs that recovered
  std::size_t never = 0;
};

MetricSet metrics_of(const CompareMaze& m, const std::vector<MazeRun>& runs) {
  MetricSet out;
  const int s = m.schedule.switch_after.front();
  const double sp = m.schedule.layouts.back().shortest_path();
  for (const MazeRun& r : runs) {
    double pre = 0.0, auc = 0.0, capped = 0.0;
    for (int e = s - kPreWindow; e < s; ++e) pre += r.steps[static_cast<std::size_t>(e)];
    for (int e = s; e < m.epochs; ++e) {
      auc += r.steps[static_cast<std::size_t>(e)];
      capped += r.steps[static_cast<std::size_t>(e)] > m.cap ? 1.0 : 0.0;
    }
    out.pre.push_back(pre / kPreWindow);
    out.auc.push_back(auc);
    out.capped.push_back(capped / (m.epochs - s));
    const auto rec = recovery_epochs(r.steps, s, sp);
    if (rec) {
      out.recovered.push_back(*rec);
      out.recovery_censored.push_back(*rec);
    } else {
      ++out.never;
      out.recovery_censored.push_back(m.epochs - s + 1);
    }
  }
  return out;
}

using Grid = std::vector<std::vector<std::vector<MazeRun>>>;  // [maze][agent][run]

Grid run_grid(const CompareConfig& c, const std::vector<NamedAgent>& agents, const std::vector<std::size_t>& mazes,
              std::int64_t runs, int threads, Progress* progress, const std::string& stream_prefix) {
  const auto n_runs = static_cast<std::size_t>(runs);
  Grid g(mazes.size(), std::vector<std::vector<MazeRun>>(agents.size(), std::vector<MazeRun>(n_runs)));
  // One engine job per (maze, agent): stream keys (seed, prefix + maze, agent, run).
  std::vector<std::vector<std::uint64_t>> keys;
  std::vector<engine::MazeJob> jobs;
  keys.reserve(mazes.size() * agents.size());
  for (std::size_t m = 0; m < mazes.size(); ++m) {
    const CompareMaze& maze = c.mazes[mazes[m]];
    for (std::size_t a = 0; a < agents.size(); ++a) {
      std::vector<std::uint64_t>& k = keys.emplace_back(n_runs);
      for (std::size_t r = 0; r < n_runs; ++r) k[r] = stream_key(c.run.seed, stream_prefix + maze.name, agents[a].name, r);
      jobs.push_back({.schedule = &maze.schedule, .cap = maze.cap, .rewards = &c.rewards, .epochs = maze.epochs,
                      .agent = &agents[a], .keys = k, .out = g[m][a]});
    }
  }
  engine::run_maze_jobs(jobs, engine::experiment_engine_options(c.engine, threads), progress);
  return g;
}

// versus.csv: each agent against the baseline on each maze, over its runs' mean steps per epoch after
// the change (runs.csv's post_mean_steps; fewer is better), with the statistics of
// soc/core/comparison.hpp and their percentile bootstrap intervals: the interquartile mean, the
// difference of means from the baseline's (the runs of two agents are independent groups: their
// streams differ), and the probability that a run of the agent needs fewer steps than one of the
// baseline's. Each row draws from its own stream, so the table does not depend on the thread count.
void write_versus_table(const fs::path& dir, const CompareConfig& c,
                        const std::vector<std::vector<MetricSet>>& metric_sets) {
  std::size_t base = 0;
  while (c.agents[base].name != c.baseline) ++base;
  CsvWriter t(dir / "versus.csv", {"maze", "agent", "baseline", "metric", "iqm", "iqm_low", "iqm_high", "difference",
                                   "difference_low", "difference_high", "p_improvement", "p_improvement_low",
                                   "p_improvement_high", "runs"});
  for (std::size_t m = 0; m < c.mazes.size(); ++m) {
    const CompareMaze& maze = c.mazes[m];
    const double after = maze.epochs - maze.schedule.switch_after.front();
    const auto post = [&](std::size_t a) {
      std::vector<double> v;
      for (const double auc : metric_sets[m][a].auc) v.push_back(auc / after);  // as runs.csv writes it
      return v;
    };
    const std::vector<double> baseline = post(base);
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      const std::vector<double> x = post(a);
      Rng rng = make_stream(c.run.seed, "compare/versus", fmt::format("{}/{}/{}", maze.name, c.agents[a].name, c.baseline), 0);
      const Estimate iqm = interquartile_mean_ci(x, c.run.bootstrap, c.run.confidence, rng);
      const Estimate d = mean_difference(x, baseline, c.run.bootstrap, c.run.confidence, rng);
      const Estimate p = probability_of_improvement_ci(x, baseline, Better::kLower, c.run.bootstrap, c.run.confidence, rng);
      t.row(maze.name, c.agents[a].name, c.baseline, "post_mean_steps", iqm.value, iqm.interval.low, iqm.interval.high,
            d.value, d.interval.low, d.interval.high, p.value, p.interval.low, p.interval.high, x.size());
    }
  }
  t.close();
}

void write_compare_tables(const fs::path& dir, const CompareConfig& c, const Grid& g, int threads) {
  // Every interval has its own bootstrap stream, keyed by what it is of; they are computed on
  // the thread pool first, then the rows are written in order.
  BootstrapIntervals intervals;
  auto add = [&](std::vector<double> xs, const std::string& key) {
    return intervals.add(std::move(xs), make_stream(c.run.seed, "compare/bootstrap", key, 0));
  };
  struct CurveRow {
    std::size_t maze, agent;
    int epoch;
    double mean, median;
    std::size_t ci;
  };
  struct MetricRow {
    std::size_t maze, agent;
    const char* metric;
    double mean;
    std::size_t runs, never, ci;
  };
  std::vector<CurveRow> curve_rows;
  std::vector<MetricRow> metric_rows;
  std::vector<std::vector<std::pair<double, std::size_t>>> order(c.mazes.size());  // per maze: (auc mean, agent)
  std::vector<std::vector<MetricSet>> metric_sets(c.mazes.size());                 // [maze][agent]
  for (std::size_t m = 0; m < c.mazes.size(); ++m) {
    const CompareMaze& maze = c.mazes[m];
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      const std::string& an = c.agents[a].name;
      for (int e = 0; e < maze.epochs; ++e) {
        std::vector<double> xs;
        for (const MazeRun& r : g[m][a]) xs.push_back(r.steps[static_cast<std::size_t>(e)]);
        const double mn = mean(xs), md = median(xs);
        curve_rows.push_back({m, a, e + 1, mn, md, add(std::move(xs), fmt::format("{}/{}/curve/{}", maze.name, an, e))});
      }
      const MetricSet& ms = metric_sets[m].emplace_back(metrics_of(maze, g[m][a]));
      auto row = [&](const char* metric, const std::vector<double>& xs, std::size_t never) {
        metric_rows.push_back({m, a, metric, xs.empty() ? std::nan("") : mean(xs), xs.size(), never,
                               add(xs, fmt::format("{}/{}/{}", maze.name, an, metric))});
      };
      row("pre_mean_steps", ms.pre, 0);
      row("recovery_epochs", ms.recovered, ms.never);
      row("recovery_epochs_censored", ms.recovery_censored, ms.never);
      row("capped_fraction_after", ms.capped, 0);
      row("auc_after", ms.auc, 0);
      order[m].emplace_back(mean(ms.auc), a);
    }
  }
  const std::vector<Interval> ci = intervals.compute(c.run.bootstrap, c.run.confidence, threads);

  CsvWriter curves(dir / "curves.csv", {"maze", "agent", "epoch", "mean", "ci_low", "ci_high", "median"});
  for (const CurveRow& w : curve_rows) {
    curves.row(c.mazes[w.maze].name, c.agents[w.agent].name, w.epoch, w.mean, ci[w.ci].low, ci[w.ci].high, w.median);
  }
  CsvWriter metrics(dir / "metrics.csv", {"maze", "agent", "metric", "mean", "ci_low", "ci_high", "runs", "never"});
  for (const MetricRow& w : metric_rows) {
    metrics.row(c.mazes[w.maze].name, c.agents[w.agent].name, w.metric, w.mean, ci[w.ci].low, ci[w.ci].high, w.runs,
                w.never);
  }
  // Per run: the metrics of metrics.csv before they are averaged (recovery empty: never).
  CsvWriter runs(dir / "runs.csv", {"maze", "agent", "run", "pre_mean_steps", "post_mean_steps",
                                    "capped_fraction_after", "recovery_epochs"});
  for (std::size_t m = 0; m < c.mazes.size(); ++m) {
    const CompareMaze& maze = c.mazes[m];
    const double after = maze.epochs - maze.schedule.switch_after.front();
    for (std::size_t a = 0; a < c.agents.size(); ++a) {
      const MetricSet& ms = metric_sets[m][a];
      for (std::size_t r = 0; r < ms.pre.size(); ++r) {
        const double rec = ms.recovery_censored[r] > after ? std::nan("") : ms.recovery_censored[r];
        runs.row(maze.name, c.agents[a].name, r, ms.pre[r], ms.auc[r] / after, ms.capped[r], rec);
      }
    }
  }
  runs.close();
  CsvWriter ranking(dir / "ranking.csv", {"maze", "agent", "auc_mean", "rank"});
  std::vector<double> mean_rank(c.agents.size(), 0.0);
  for (std::size_t m = 0; m < c.mazes.size(); ++m) {
    std::sort(order[m].begin(), order[m].end());
    for (std::size_t rank = 0; rank < order[m].size(); ++rank) {
      ranking.row(c.mazes[m].name, c.agents[order[m][rank].second].name, order[m][rank].first, rank + 1);
      mean_rank[order[m][rank].second] += static_cast<double>(rank + 1) / static_cast<double>(c.mazes.size());
    }
  }
  for (std::size_t a = 0; a < c.agents.size(); ++a) ranking.row("all (mean rank)", c.agents[a].name, "", mean_rank[a]);
  curves.close();
  metrics.close();
  ranking.close();
  write_versus_table(dir, c, metric_sets);
}

}  // namespace

bool plot_compare(const fs::path& dir) {
  const nlohmann::json m = read_plot_manifest(dir);
  bool ok = true;
  if (fs::exists(dir / "sweep.csv")) {
    const CsvTable t = read_csv(dir / "sweep.csv");
    const std::size_t ca = t.column("agent"), cv = t.column("relative_value"), cm = t.column("post_mean_steps"),
                      lo = t.column("ci_low"), hi = t.column("ci_high");
    const std::vector<std::string> agents = distinct_values(t, "agent", TextKind::kName);
    std::ofstream dat(dir / "sweep.dat", std::ios::binary | std::ios::trunc);
    for (const auto& a : agents) {
      dat << "# " << a << ": value/default post_mean_steps lo hi\n";
      for (const auto& r : t.rows) {
        if (r[ca] == a) dat << r[cv] << ' ' << r[cm] << ' ' << r[lo] << ' ' << r[hi] << '\n';
      }
      dat << "\n\n";
    }
    dat.close();
    std::string body =
        "set logscale xy\nset xlabel 'main parameter / its default'\n"
        "set ylabel 'mean steps per epoch after the change'\nset key outside right box\nset grid lc rgb '#dddddd'\n";
    std::string plots;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      plots += fmt::format("'sweep.dat' index {0} using 1:2:3:4 with yerrorlines lw 2 pt 7 lc rgb '{1}' title {2}, ",
                           i, series_colour(i), gnuplot_quote(agents[i]));
    }
    plots.resize(plots.size() - 2);
    body += "plot " + plots + "\n";
    return run_gnuplot(dir, "compare_sweep", svg_and_png("compare_sweep", body, 960, 540));
  }
  const CsvTable curves = read_csv(dir / "curves.csv");
  const std::size_t cm = curves.column("maze"), ca = curves.column("agent"), ce = curves.column("epoch"),
                    cmean = curves.column("mean"), clo = curves.column("ci_low"), chi = curves.column("ci_high");
  const std::vector<std::string> mazes = distinct_values(curves, "maze", TextKind::kName);
  const std::vector<std::string> agents = distinct_values(curves, "agent", TextKind::kName);
  for (const auto& maze : mazes) {
    const std::string name = "compare_" + maze;
    std::ofstream dat(dir / (name + ".dat"), std::ios::binary | std::ios::trunc);
    for (const auto& a : agents) {
      dat << "# " << a << "\n";
      for (const auto& r : curves.rows) {
        if (r[cm] == maze && r[ca] == a) dat << r[ce] << ' ' << r[cmean] << ' ' << r[clo] << ' ' << r[chi] << '\n';
      }
      dat << "\n\n";
    }
    dat.close();
    const auto& mz = m.at("config").at("mazes").at(maze);
    const int sw = mz.at("switch_after").get<int>();
    std::string body = fmt::format(
        "set logscale y\nset xlabel 'epoch'\nset ylabel 'steps to the goal (mean, 95% CI)'\n"
        "set title {}\nset key outside right box\nset grid ytics lc rgb '#dddddd'\n"
        "set style fill transparent solid 0.18 noborder\n"
        "set arrow from {}.5, graph 0 to {}.5, graph 1 nohead dt 2 lw 1.5 lc rgb '#444444'\n",
        gnuplot_quote("maze: " + maze), sw, sw);
    std::string plots;
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const char* col = series_colour(i);
      plots += fmt::format("{0} index {1} using 1:3:4 with filledcurves lc rgb '{2}' notitle, "
                           "{0} index {1} using 1:2 with lines lw 2 lc rgb '{2}' title {3}, ",
                           gnuplot_quote(name + ".dat"), i, col, gnuplot_quote(agents[i]));
    }
    plots.resize(plots.size() - 2);
    body += "plot " + plots + "\n";
    ok = run_gnuplot(dir, name, svg_and_png(name, body, 1000, 520)) && ok;
  }
  // The summary: recovery epochs (never = all epochs after the change + 1) per agent and maze.
  const CsvTable metrics = read_csv(dir / "metrics.csv");
  const std::size_t mm = metrics.column("maze"), ma = metrics.column("agent"), mt = metrics.column("metric"),
                    mv = metrics.column("mean"), mlo = metrics.column("ci_low"), mhi = metrics.column("ci_high");
  std::ofstream dat(dir / "compare_recovery.dat", std::ios::binary | std::ios::trunc);
  dat << "# agent";
  for (const auto& maze : mazes) dat << ' ' << maze << " ci_low ci_high";
  dat << "   (mean recovery epochs, never counted as all epochs after the change + 1)\n";
  for (const auto& a : agents) {
    dat << '"' << a << '"';
    for (const auto& maze : mazes) {
      for (const auto& r : metrics.rows) {
        if (r[mm] == maze && r[ma] == a && r[mt] == "recovery_epochs_censored") {
          dat << ' ' << r[mv] << ' ' << r[mlo] << ' ' << r[mhi];
        }
      }
    }
    dat << '\n';
  }
  dat.close();
  std::string body =
      "set style data histograms\nset style histogram errorbars gap 1 lw 1\n"
      "set style fill solid 0.85 border rgb '#333333'\n"
      "set ylabel 'epochs to recover after the change (mean, 95% CI)'\nset key outside right box\n"
      "set grid ytics lc rgb '#dddddd'\nset xtics rotate by -30\nset yrange [0:*]\n"
      "set label 'a run that never recovers counts as all epochs after the change + 1' "
      "at graph 0.01, graph 0.965 font ',10'\n";
  std::string plots;
  for (std::size_t i = 0; i < mazes.size(); ++i) {
    plots += fmt::format("'compare_recovery.dat' using {}:{}:{}:xtic(1) lc rgb '{}' title {}, ", 3 * i + 2,
                         3 * i + 3, 3 * i + 4, series_colour(i), gnuplot_quote(mazes[i]));
  }
  plots.resize(plots.size() - 2);
  body += "plot " + plots + "\n";
  ok = run_gnuplot(dir, "compare_recovery", svg_and_png("compare_recovery", body, 1000, 520)) && ok;
  // Against the baseline: the probability of improvement per agent and maze, with its interval.
  if (fs::exists(dir / "versus.csv")) {
    const CsvTable versus = read_csv(dir / "versus.csv");
    const std::size_t vm = versus.column("maze"), va = versus.column("agent"), vb = versus.column("baseline"),
                      vp = versus.column("p_improvement"), vlo = versus.column("p_improvement_low"),
                      vhi = versus.column("p_improvement_high");
    const std::string baseline = versus.rows.empty() ? std::string() : versus.rows.front()[vb];
    std::ofstream vd(dir / "compare_versus.dat", std::ios::binary | std::ios::trunc);
    vd << "# agent";
    for (const auto& maze : mazes) vd << ' ' << maze << " low high";
    vd << "   (probability that a run beats one of the baseline's: fewer steps per epoch after the change)\n";
    for (const auto& a : agents) {
      if (a == baseline) continue;
      vd << '"' << a << '"';
      for (const auto& maze : mazes) {
        for (const auto& r : versus.rows) {
          if (r[vm] == maze && r[va] == a) vd << ' ' << r[vp] << ' ' << r[vlo] << ' ' << r[vhi];
        }
      }
      vd << '\n';
    }
    vd.close();
    std::string vbody =
        "set style data histograms\nset style histogram errorbars gap 1 lw 1\n"
        "set style fill solid 0.85 border rgb '#333333'\n" +
        fmt::format("set ylabel {}\n", gnuplot_quote("P(a run beats one of " + baseline + "'s) (95% CI)")) +
        "set key outside right box\nset grid ytics lc rgb '#dddddd'\nset xtics rotate by -30\nset yrange [0:1]\n"
        "set arrow from graph 0, first 0.5 to graph 1, first 0.5 nohead dt 2 lw 1.5 lc rgb '#444444' front\n";
    std::string vplots;
    for (std::size_t i = 0; i < mazes.size(); ++i) {
      vplots += fmt::format("'compare_versus.dat' using {}:{}:{}:xtic(1) lc rgb '{}' title {}, ", 3 * i + 2, 3 * i + 3,
                            3 * i + 4, series_colour(i), gnuplot_quote(mazes[i]));
    }
    vplots.resize(vplots.size() - 2);
    vbody += "plot " + vplots + "\n";
    ok = run_gnuplot(dir, "compare_versus", svg_and_png("compare_versus", vbody, 1000, 520)) && ok;
  }
  return ok;
}

namespace {

// Every epoch capped is the most a run can take, times the backups of a step (planning included);
// one CSV row (~64 bytes) per epoch; one interval per (maze, agent, epoch) and per variant's
// post-switch mean, over the runs.
void add_work(WorkEstimate& work, const CompareConfig& c, const CompareMaze& m, const NamedAgent& a, double runs) {
  work.steps += runs * m.epochs * (m.cap + 1.0) * work_per_step(a.spec);
  work.bytes += runs * m.epochs * 64.0;
  work.resampled += bootstrap_work(m.epochs + 1.0, runs, c.run.bootstrap);
}

// soc compare: every agent on every maze.
WorkEstimate compare_work(const CompareConfig& c) {
  WorkEstimate work;
  for (const CompareMaze& m : c.mazes) {
    for (const NamedAgent& a : c.agents) {
      add_work(work, c, m, a, static_cast<double>(c.run.runs));
      // versus.csv: three intervals over the runs (the IQM, the difference, the probability of improvement).
      work.resampled += bootstrap_work(3.0, static_cast<double>(c.run.runs), c.run.bootstrap);
    }
  }
  return work;
}
std::size_t compare_tasks(const CompareConfig& c) {
  return c.mazes.size() * c.agents.size() * static_cast<std::size_t>(c.run.runs);
}
Grid run_compare(const CompareConfig& c, int threads, Progress* progress) {
  std::vector<std::size_t> all(c.mazes.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return run_grid(c, c.agents, all, c.run.runs, threads, progress, "compare/");
}
// soc compare checks no claim of the paper, in either mode.
template <class Setup>
std::vector<Claim> no_claims(const Setup& /*setup*/, const Grid& /*g*/) {
  return {};
}
std::vector<std::string> compare_figures(const CompareConfig& c) {
  std::vector<std::string> figures;
  for (const auto& m : c.mazes) figures.push_back("compare_" + m.name + ".svg");
  figures.push_back("compare_recovery.svg");
  figures.push_back("compare_versus.svg");
  return figures;
}
nlohmann::json compare_engine_record(const CompareConfig& c, int threads) {
  return engine::engine_record(c.agents, engine::experiment_engine_options(c.engine, threads));
}

const ExperimentSpec<CompareConfig, Grid>& compare_spec() {
  static const ExperimentSpec<CompareConfig, Grid> spec{.name = kExperiment.data(),
                                                        .default_config = kDefaultConfig,
                                                        .parse = parse_compare_config,
                                                        .work = compare_work,
                                                        .progress_label = "compare runs",
                                                        .tasks = compare_tasks,
                                                        .run = run_compare,
                                                        .write = write_compare_tables,
                                                        .claims = no_claims<CompareConfig>,
                                                        .plot = plot_compare,
                                                        .figures = {},
                                                        .engine = compare_engine_record,
                                                        .figures_of = compare_figures};
  return spec;
}

// soc compare --sweep: each listed agent's main parameter over its values, on one maze. `run` is
// the configuration's [run] with the sweep's runs per value, as the manifest records it.
struct CompareSweep {
  CompareConfig c;
  std::size_t maze = 0;                                   // index into c.mazes
  std::vector<NamedAgent> variants;                       // "agent@parameter=value"
  std::vector<std::pair<std::size_t, double>> what;       // per variant: index into c.sweeps, value
  RunSettings run;
};

// With --sweep, --runs is the sweep's runs per value ([sweep] runs), so the manifest says so; an
// explicit --set sweep.runs=N wins, as --set run.runs=N does over --runs.
void prepare_sweep(Config& config, const RunOptions& options) {
  if (options.runs && config.root().section("sweep").where("runs") != "--set") {
    config.set(fmt::format("sweep.runs={}", *options.runs));
  }
}

CompareSweep parse_sweep(Config& config) {
  CompareSweep s;
  s.c = parse_compare_config(config);
  const CompareConfig& c = s.c;
  while (c.mazes[s.maze].name != c.sweep_maze) ++s.maze;
  for (std::size_t k = 0; k < c.sweeps.size(); ++k) {
    const SweepSpec& sw = c.sweeps[k];
    const auto base = std::find_if(c.agents.begin(), c.agents.end(), [&](const NamedAgent& a) { return a.name == sw.agent; });
    for (double v : sw.values) {
      s.variants.push_back({fmt::format("{}@{}={}", sw.agent, sw.parameter, v), with_main_parameter(base->spec, v)});
      s.what.emplace_back(k, v);
    }
  }
  if (s.variants.empty()) throw ConfigError(config.file().string() + ": --sweep: no [sweep.values] for any agent");
  s.run = c.run;
  s.run.runs = c.sweep_runs;
  return s;
}

WorkEstimate sweep_work(const CompareSweep& s) {
  WorkEstimate work;
  const CompareConfig& c = s.c;
  for (const SweepSpec& sw : c.sweeps) {
    const auto agent = std::find_if(c.agents.begin(), c.agents.end(), [&](const NamedAgent& a) { return a.name == sw.agent; });
    if (agent != c.agents.end()) {
      add_work(work, c, c.mazes[s.maze], *agent, static_cast<double>(c.sweep_runs) * static_cast<double>(sw.values.size()));
    }
  }
  return work;
}
std::size_t sweep_tasks(const CompareSweep& s) { return s.variants.size() * static_cast<std::size_t>(s.c.sweep_runs); }
Grid run_sweep(const CompareSweep& s, int threads, Progress* progress) {
  return run_grid(s.c, s.variants, {s.maze}, s.c.sweep_runs, threads, progress, "compare-sweep/");
}

void write_sweep_table(const fs::path& dir, const CompareSweep& s, const Grid& g, int threads) {
  const CompareConfig& c = s.c;
  CsvWriter t(dir / "sweep.csv", {"maze", "agent", "parameter", "value", "relative_value", "post_mean_steps", "ci_low",
                                  "ci_high", "pre_mean_steps", "never_recovered"});
  const CompareMaze& mz = c.mazes[s.maze];
  const double after = mz.epochs - mz.schedule.switch_after.front();
  std::vector<MetricSet> sets;
  std::vector<double> post_means;
  BootstrapIntervals intervals;  // one stream per variant, as the tables'
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    const MetricSet& ms = sets.emplace_back(metrics_of(mz, g[0][i]));
    std::vector<double> post;
    for (double a : ms.auc) post.push_back(a / after);
    post_means.push_back(mean(post));
    intervals.add(std::move(post), make_stream(c.run.seed, "compare/bootstrap", s.variants[i].name, 0));
  }
  const std::vector<Interval> cis = intervals.compute(c.run.bootstrap, c.run.confidence, threads);
  for (std::size_t i = 0; i < s.variants.size(); ++i) {
    const MetricSet& ms = sets[i];
    const Interval& ci = cis[i];
    const SweepSpec& sw = c.sweeps[s.what[i].first];
    const double value = s.what[i].second;
    const auto base = std::find_if(c.agents.begin(), c.agents.end(), [&](const NamedAgent& a) { return a.name == sw.agent; });
    // The default value, to put every agent's sweep on one relative axis.
    const double def = main_value(base->spec);
    t.row(mz.name, sw.agent, sw.parameter, value, value / def, post_means[i], ci.low, ci.high, mean(ms.pre),
          static_cast<double>(ms.never) / static_cast<double>(ms.pre.size()));
  }
  t.close();
}
nlohmann::json sweep_engine_record(const CompareSweep& s, int threads) {
  return engine::engine_record(s.variants, engine::experiment_engine_options(s.c.engine, threads));
}

const ExperimentSpec<CompareSweep, Grid>& sweep_spec() {
  static const ExperimentSpec<CompareSweep, Grid> spec{.name = kExperiment.data(),
                                                       .default_config = kDefaultConfig,
                                                       .parse = parse_sweep,
                                                       .work = sweep_work,
                                                       .progress_label = "sweep runs",
                                                       .tasks = sweep_tasks,
                                                       .run = run_sweep,
                                                       .write = write_sweep_table,
                                                       .claims = no_claims<CompareSweep>,
                                                       .plot = plot_compare,
                                                       .figures = {"compare_sweep.svg"},
                                                       .engine = sweep_engine_record,
                                                       .folder = "compare-sweep",
                                                       .prepare = prepare_sweep};
  return spec;
}

}  // namespace

ExperimentResult compare_experiment(const RunOptions& options) {
  return options.sweep ? run_experiment(sweep_spec(), options) : run_experiment(compare_spec(), options);
}

const ExperimentDef& compare_definition() {
  static const ExperimentDef def = [] {
    ExperimentDef d = define_experiment(
        compare_spec(),
        {.summary = "every exploration method on every changing maze, with statistics and rankings (--sweep: "
                    "parameter sensitivity)",
         .tables = {"runs.csv", "curves.csv", ""},
         .metric = {"post_mean_steps", "agent", "maze", Better::kLower, "frustration"},
         .python = {"curves", "runs", ""},
         .from_paper = false,
         .in_replicate = false,
         .sweep_flag = "instead: each agent's main parameter over the [sweep.values] grid on the [sweep] maze"});
    d.run = compare_experiment;  // --sweep runs the sweep's spec
    return d;
  }();
  return def;
}

}  // namespace soc
