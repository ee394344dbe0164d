// soc sweep: validation of every cell, the store's cells, and the cells run one after the other
// (each on every thread), or by the ranks of an MPI job (sweep_mpi.cpp).
#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "soc/core/error.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/files.hpp"
#include "soc/io/output_dir.hpp"
#include "soc/io/progress.hpp"
#include "soc/sweep/sweep.hpp"
#include "store.hpp"
#include "sweep_internal.hpp"

namespace soc {

namespace sweep {

RunOptions cell_options(const Sweep& s, const SweepCell& c, const SweepOptions& o) {
  RunOptions r;
  r.config = s.config;
  r.sets = c.sets;
  r.agents = s.agents;
  r.runs = s.runs;
  r.seed = static_cast<std::int64_t>(o.seed.value_or(s.seed));
  r.threads = o.threads;
  r.quiet = true;
  r.figures = false;
  // Each cell is checked against the run limits (and the sweep's total against its own) by
  // validate(), with the sweep's --yes; the cells themselves then run without asking again.
  r.yes = true;
  r.force = true;
  r.command_line = fmt::format("soc sweep {} (cell {})", s.file.string(), c.index);
  return r;
}

std::string describe(const Sweep& s, const SweepCell& c) {
  std::string out;
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    out += (a ? ", " : "") + s.axes[a].key + "=" + toml_value(c.values[a]);
  }
  return out.empty() ? "the one cell" : out;
}

CellResult run_cell(const Sweep& s, const SweepCell& c, const SweepOptions& o) {
  const ExperimentDef& def = find_experiment(s.experiment);
  // The cell's outputs go to a folder beside the store, under the writer's lock: what a killed
  // sweep leaves there is removed when the store is next opened (store.cpp), not left in /tmp.
  const std::filesystem::path scratch = scratch_of(o.store);
  std::filesystem::create_directories(scratch);
  const TemporaryFolder dir(scratch, "cell-");
  RunOptions r = cell_options(s, c, o);
  r.out = dir.path() / "cell";
  ProgressMonitor monitor;
  r.monitor = &monitor;
  ExperimentResult result;
  try {
    result = def.run(r);
  } catch (const std::exception& e) {
    // The scratch folder is gone when the message is read: name the cell instead.
    std::string message = e.what();
    const std::string place = dir.path().string();
    // "<scratch>/cell-XXXXXX/.cell.tmp-PID/steps.csv: write error" becomes "steps.csv: write error".
    for (std::size_t at = message.find(place); at != std::string::npos; at = message.find(place)) {
      std::size_t end = at + place.size();
      while (end < message.size() && message[end] != ':' && message[end] != ' ') ++end;
      const std::size_t slash = message.rfind('/', end);
      const std::size_t name = slash != std::string::npos && slash >= at + place.size() ? slash + 1 : end;
      message.replace(at, name - at, name == end ? "the cell's output" : "");
    }
    message = fmt::format("cell {} ({}): {}", c.index, describe(s, c), message);
    if (dynamic_cast<const ConfigError*>(&e) != nullptr) throw ConfigError(message);
    if (dynamic_cast<const Cancelled*>(&e) != nullptr) throw;
    throw std::runtime_error(message);
  }
  CellResult out;
  out.cell = c.index;
  out.steps = monitor.latest().steps_done;
  const ExperimentTables& names = find_experiment(s.experiment).tables;
  // Every table the experiment names is written by its run: one missing is a defect of soc, not of the input.
  auto add = [&](const char* store_name, const std::string& file) {
    if (file.empty()) return;
    if (!std::filesystem::exists(result.out / file)) {
      throw std::logic_error(fmt::format("cell {}: the {} run wrote no {}", c.index, s.experiment, file));
    }
    std::ifstream in(result.out / file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    out.tables.push_back({store_name, text.str()});
  };
  add("runs", names.runs);
  add("summary", names.summary);
  add("claims", "claims.csv");
  if (o.store_epochs) add("epochs", names.epochs);
  return out;
}

}  // namespace sweep

namespace {

using sweep::Store;

// Past this many agent steps in all a sweep needs --yes: 10^13, some 2 days of the maze engine on 2
// cores (each cell is also held to the run limits, common.hpp).
constexpr double kMaxSweepSteps = 1e13;

// Every cell's configuration, as the experiment reads it: a bad key or value is the sweep file's
// error, at the line of the axis (or [set]) that gave it. Each cell's work is held to the limits of
// one run, the total to the sweep's, and two cells may not be one configuration. Cells are checked
// on the thread pool (the first bad cell in grid order is the one reported, whatever the threads),
// with a progress line: a big grid takes ~2 ms a cell.
void validate(Sweep& s, const SweepOptions& o) {
  const ExperimentDef& def = find_experiment(s.experiment);
  std::vector<std::string> errors(s.cells.size());
  std::atomic<std::size_t> first_bad{s.cells.size()};
  const bool worker = sweep::mpi_launched() && sweep::mpi_rank() != 0;
  Progress progress("sweep: checking cells", s.cells.size(), !o.quiet && !worker && s.cells.size() >= 1000);
  auto line_of = [&](const std::string& message) {
    int line = 0;
    for (const SweepAxis& a : s.axes) {
      if (message.find(a.key) != std::string::npos) line = a.line;
    }
    return line;
  };
  parallel_for(
      s.cells.size(), resolve_threads(o.threads),
      [&](std::size_t i) {
        if (i > first_bad.load()) return;
        SweepCell& c = s.cells[i];
        RunOptions r = sweep::cell_options(s, c, o);
        r.print_config = true;
        try {
          const ExperimentResult printed = def.run(r);
          c.config = printed.printed_config;
          c.hash = sha256_hex(c.config);
          c.work = printed.work.steps;
          const std::string past = work_past_limits(printed.work);
          if (!past.empty() && !o.yes) {
            throw ConfigError(fmt::format("this cell would take {}; lower runs or the sizes, or pass --yes", past));
          }
        } catch (const ConfigError& e) {
          const std::string message = e.what();
          const int line = line_of(message);
          errors[i] = fmt::format("{}{}: cell {} ({}): {}", s.file.string(), line > 0 ? fmt::format(":{}", line) : "",
                                  c.index, sweep::describe(s, c), message);
          std::size_t seen = first_bad.load();
          while (i < seen && !first_bad.compare_exchange_weak(seen, i)) {
          }
        }
      },
      &progress);
  progress.finish();
  if (first_bad.load() < s.cells.size()) throw ConfigError(errors[first_bad.load()]);
  double work = 0.0;
  std::map<std::string, std::size_t> seen;
  for (const SweepCell& c : s.cells) {
    work += c.work;
    const auto [it, fresh] = seen.emplace(c.hash, c.index);
    if (!fresh) {
      const SweepCell& other = s.cells[it->second];
      std::vector<std::string> lines;
      for (std::size_t a = 0; a < s.axes.size(); ++a) {
        if (!(c.values[a] == other.values[a])) lines.push_back(fmt::format("{} (line {})", s.axes[a].key, s.axes[a].line));
      }
      throw ConfigError(fmt::format("{}: cells {} ({}) and {} ({}) are one configuration (SHA-256 {}): {} {} change "
                                    "nothing the experiment reads (a value written twice, as 1 and 1.0, or a key "
                                    "another key overrides)",
                                    s.file.string(), other.index, sweep::describe(s, other), c.index,
                                    sweep::describe(s, c), c.hash.substr(0, 12), fmt::join(lines, ", "),
                                    lines.size() == 1 ? "changes" : "change"));
    }
  }
  if (work > kMaxSweepSteps && !o.yes) {
    throw ConfigError(fmt::format("{}: the sweep would take up to {:.3g} agent steps ({} cells; the limit is {:.0e}); "
                                  "pass --yes to run it", s.file.string(), work, s.cells.size(), kMaxSweepSteps));
  }
}

// Whether two printed configurations (TOML) hold the same tables, keys and values.
bool same_values(const std::string& a, const std::string& b) {
  try {
    return toml::parse(a) == toml::parse(b);
  } catch (const toml::parse_error&) {
    return false;
  }
}

// The store's tables for this sweep; refuses a store of another sweep or with changed shared cells.
// Returns the cells to run (store ids in Sweep::cells[i].index, renumbered to the store's).
std::vector<std::size_t> prepare_store(Store& db, Sweep& s) {
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : s.axes) axes.push_back(a.key);
  const StoreInfo& info = db.info();
  if (info.experiment != s.experiment || nlohmann::json(info.axes) != axes) {
    throw ConfigError(fmt::format("{}: the store holds a sweep of {} over the axes {}; {} sweeps {} over {}. Use "
                                  "another --store, or the sweep file that made it",
                                  db.file().string(), info.experiment, nlohmann::json(info.axes).dump(), s.file.string(),
                                  s.experiment, axes.dump()));
  }
  std::int64_t next = 0;
  for (const auto& row : db.query("SELECT COALESCE(MAX(cell) + 1, 0) FROM cells")) next = row[0].get<std::int64_t>();
  std::vector<std::size_t> todo;
  std::vector<std::size_t> fresh;
  std::vector<std::string> changed;
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    SweepCell& c = s.cells[i];
    const std::string identity = nlohmann::json(c.values).dump();
    const auto found = db.query("SELECT cell, hash, done, config FROM cells WHERE identity = ?1", sweep::params(identity));
    if (found.empty()) {
      fresh.push_back(i);
      continue;
    }
    const auto& row = found.front();
    // The same configuration printed otherwise (by an earlier soc, which wrote numbers with 17
    // digits) is the same cell: the values decide, not their spelling. The store keeps its hash.
    if (row[1].get<std::string>() != c.hash && same_values(row[3].get<std::string>(), c.config)) {
      c.hash = row[1].get<std::string>();
    }
    if (row[1].get<std::string>() != c.hash) {
      changed.push_back(fmt::format("cell {} ({}): config hash {} here, {} in the store",
                                    row[0].get<std::int64_t>(), sweep::describe(s, c), c.hash.substr(0, 12),
                                    row[1].get<std::string>().substr(0, 12)));
      continue;
    }
    c.index = static_cast<std::size_t>(row[0].get<std::int64_t>());
    if (row[2].get<std::int64_t>() == 0) todo.push_back(i);
  }
  if (!changed.empty()) {
    throw ConfigError(fmt::format(
        "{}: {} of the cells this sweep shares with the store have another configuration (the base configuration, "
        "[set], runs, seed or soc's defaults changed), so the store would mix two sweeps; use another --store:\n  {}",
        db.file().string(), changed.size(), fmt::join(changed.begin(), changed.begin() + std::min<std::size_t>(5, changed.size()), "\n  ")));
  }
  if (!fresh.empty()) {
    db.exec("BEGIN IMMEDIATE");
    std::string sql = "INSERT INTO cells VALUES (?1";
    for (std::size_t a = 0; a < s.axes.size(); ++a) sql += fmt::format(", ?{}", a + 2);
    sql += fmt::format(", ?{}, ?{}, ?{}, 0)", s.axes.size() + 2, s.axes.size() + 3, s.axes.size() + 4);
    for (std::size_t i : fresh) {
      SweepCell& c = s.cells[i];
      c.index = static_cast<std::size_t>(next++);
      std::vector<nlohmann::json> params = {static_cast<std::int64_t>(c.index)};
      for (const auto& v : c.values) params.push_back(v.is_array() ? nlohmann::json(v.dump()) : v);
      params.push_back(nlohmann::json(c.values).dump());
      params.push_back(c.config);
      params.push_back(c.hash);
      db.run(sql, params);
      todo.push_back(i);
    }
    db.exec("COMMIT");
  }
  std::sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) { return s.cells[a].index < s.cells[b].index; });
  return todo;
}

}  // namespace

namespace {
std::size_t run_store(Sweep& s, const SweepOptions& options, bool mpi);
}  // namespace

bool sweep_is_worker() { return sweep::mpi_launched() && sweep::mpi_rank() != 0; }

std::size_t run_sweep(const Sweep& file_sweep, const SweepOptions& options) {
  Sweep s = file_sweep;
  const bool mpi = sweep::mpi_launched();
  if (mpi && sweep::mpi_rank() != 0) {
    // A worker: the cells come from rank 0; it validated them (so does this rank, to know them).
    validate(s, options);
    return sweep::mpi_worker(s, options);
  }
  validate(s, options);
  if (mpi) {
    // The workers wait for cells: an error here must end the whole job, not only rank 0.
    try {
      return run_store(s, options, true);
    } catch (const ConfigError& e) {
      fmt::print(stderr, "soc: error: {}\n", e.what());
      sweep::mpi_abort(2);
    } catch (const std::exception& e) {
      fmt::print(stderr, "soc: failed: {}\n", e.what());
      sweep::mpi_abort(3);
    }
  }
  return run_store(s, options, false);
}

namespace {
std::size_t run_store(Sweep& s, const SweepOptions& options, bool mpi) {
  if (!options.store.parent_path().empty()) std::filesystem::create_directories(options.store.parent_path());
  nlohmann::json axes = nlohmann::json::array();
  std::string cols = "cell INTEGER PRIMARY KEY";
  for (const SweepAxis& a : s.axes) {
    axes.push_back(a.key);
    cols += ", " + sweep::quoted(a.key);
  }
  cols += ", identity TEXT NOT NULL UNIQUE, config TEXT NOT NULL, hash TEXT NOT NULL, done INTEGER NOT NULL";
  const std::unique_ptr<Store> store = Store::create_or_open(
      options.store, {{"format", std::to_string(sweep::kStoreFormat)}, {"experiment", s.experiment}, {"axes", axes.dump()}},
      fmt::format("CREATE TABLE cells ({})", cols));
  Store& db = *store;
  const std::vector<std::size_t> todo = prepare_store(db, s);
  if (!options.quiet) {
    fmt::print(stderr, "sweep: {} cells, {} to run ({} runs each) into {}\n", s.cells.size(), todo.size(), s.runs,
               options.store.string());
  }
  Progress progress("sweep cells", todo.size(), !options.quiet);
  std::vector<std::size_t> groups;
  for (std::size_t i : todo) groups.push_back(progress.add_group(1, s.cells[i].work));
  if (mpi) {
    sweep::mpi_scheduler(s, options, todo, db, progress, groups);
  } else {
    for (std::size_t k = 0; k < todo.size(); ++k) {
      const auto started = std::chrono::steady_clock::now();
      const sweep::CellResult r = sweep::run_cell(s, s.cells[todo[k]], options);
      db.commit_cell(r);
      progress.advance(1, r.steps, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                       groups[k]);
    }
  }
  progress.finish();
  return todo.size();
}
}  // namespace

}  // namespace soc
