#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/files.hpp"
#include "soc/io/progress.hpp"
#include "soc/sweep/sweep.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

/// The most worker threads, as the command's --threads.
constexpr int kMaxThreads = 1024;

// A CSV table as a dict of NumPy arrays: int64 where every cell is an integer, float64 where
// every cell is a number or empty (NaN), else str.
py::dict columns_of(const CsvTable& t) {
  py::dict out;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    std::vector<double> numbers;
    std::vector<std::int64_t> integers;
    bool numeric = true;
    bool integral = !t.rows.empty();
    for (const auto& row : t.rows) {
      const std::string& cell = row[c];
      std::int64_t i = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), i);
      if (integral && !cell.empty() && ec == std::errc() && end == cell.data() + cell.size()) {
        integers.push_back(i);
      } else {
        integral = false;
      }
      try {
        std::size_t used = 0;
        const double v = cell.empty() ? std::nan("") : std::stod(cell, &used);
        if (!cell.empty() && used != cell.size()) throw std::invalid_argument("not a number");
        numbers.push_back(v);
      } catch (const std::exception&) {
        numeric = false;
        break;
      }
    }
    if (numeric && integral) {
      out[py::str(t.header[c])] = py::array_t<std::int64_t>(static_cast<py::ssize_t>(integers.size()), integers.data());
    } else if (numeric) {
      out[py::str(t.header[c])] = py::array_t<double>(static_cast<py::ssize_t>(numbers.size()), numbers.data());
    } else {
      py::list cells;
      for (const auto& row : t.rows) cells.append(row[c]);
      out[py::str(t.header[c])] = py::module_::import("numpy").attr("array")(cells);
    }
  }
  return out;
}

// What soc.run and soc.config share: the layered file (which must exist), the --set values and
// --agents, no progress line.
void configure(RunOptions& o, std::string_view caller, const std::optional<std::string>& config,
               const std::vector<std::string>& overrides, const std::vector<std::string>& agents) {
  if (config) {
    if (!std::filesystem::is_regular_file(*config)) {
      throw ConfigError(fmt::format("{}: config={}: no such file", caller, *config));
    }
    o.config = *config;
  }
  o.sets = overrides;
  o.agents = agents;
  o.quiet = true;
}

}  // namespace

void init_experiments(py::module_& m) {
  m.def(
      "data_file", [](const std::string& relative) { return find_data_file(relative).string(); },
      py::arg("relative"),
      "The path of a file shipped with soc, e.g. 'data/mazes/m1.txt' or 'configs/maze.toml': under "
      "$SOC_DATA_DIR, the installed package or the source tree. Raises soc.ConfigError when it is not there.");
  m.def("experiments", [] {
    std::vector<std::string> names;
    for (const ExperimentDef& e : experiments()) names.push_back(e.name);
    return names;
  }, "The names of the registered experiments.");
  m.def("_python_tables", [] {
    py::dict out;
    for (const ExperimentDef& e : experiments()) {
      out[py::str(e.name)] = py::make_tuple(e.python.summary, e.python.per_run, e.python.trace);
    }
    return out;
  }, "{experiment: (summary table, per-run table, trace table or '')}: the tables soc.run returns, by file stem.");

  m.def(
      "inspect_store",
      [](const std::filesystem::path& store) {
        StoreInfo info;
        {
          py::gil_scoped_release release;  // a quick_check of a large store takes a while
          info = inspect_store(store);
        }
        py::dict d;
        d["format"] = info.format;
        d["experiment"] = info.experiment;
        d["axes"] = info.axes;
        d["tables"] = info.tables;
        d["cells"] = info.cells;
        d["done"] = info.done;
        d["uri"] = info.uri;
        return d;
      },
      py::arg("path"),
      "Checks that `path` is a sweep store (soc sweep) of a format this soc reads, opening it read-only and "
      "changing nothing, and returns what it holds: {'format', 'experiment', 'axes' (the swept keys), 'tables', "
      "'cells', 'done' (cells finished), 'uri' (the SQLite URI soc read it by: read-only, and immutable where "
      "nothing can change it)}. Anything else raises soc.ConfigError naming the file and what is wrong.");
  m.def(
      "_resolved_config",
      [](const std::string& name, std::optional<std::string> config, const std::vector<std::string>& overrides,
         const std::vector<std::string>& agents) {
        const ExperimentDef& e = find_experiment(name);
        RunOptions o;
        configure(o, "soc.config", config, overrides, agents);
        o.print_config = true;
        return e.run(o).printed_config;
      },
      py::arg("name"), py::arg("config"), py::arg("sets"), py::arg("agents"),
      "The resolved configuration of experiment `name` as TOML text (what --print-config prints), nothing run.");
  m.def(
      "_run",
      [](const std::string& name, const std::optional<Int>& runs, const std::optional<Int>& seed, const Int& threads,
         std::optional<std::string> config, const std::vector<std::string>& overrides, bool sweep,
         const std::vector<std::string>& tables, const py::object& progress, const std::vector<std::string>& agents) {
        const ExperimentDef& e = find_experiment(name);
        if (sweep && e.sweep_flag.empty()) {
          std::string with;
          for (const ExperimentDef& d : experiments()) {
            if (!d.sweep_flag.empty()) with += (with.empty() ? "\"" : ", \"") + d.name + "\"";
          }
          throw ConfigError(fmt::format("soc.run: sweep=True is for {} only", with));
        }
        RunOptions o;
        // runs and seed through the reader of [run], which the experiment applies again: its limits, and
        // errors that name soc.run's arguments rather than a --set.
        constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
        constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
        if (runs) o.runs = runs->in("soc.run: runs", kMin, kMax);
        if (seed) o.seed = seed->in("soc.run: seed", kMin, kMax);
        py::dict run;
        if (o.runs) run["runs"] = *o.runs;
        if (o.seed) run["seed"] = *o.seed;
        read_table("run", run, "soc.run", [](ConfigSection r) { return read_run_settings(r, 1); });
        o.threads = threads.in_int("soc.run: threads", 0, kMaxThreads);
        configure(o, "soc.run", config, overrides, agents);
        o.figures = false;
        o.sweep = sweep;
        o.command_line = fmt::format("soc.run(\"{}\")", name);
        ProgressMonitor monitor;
        o.monitor = &monitor;
        // A folder of this call's own (concurrent calls from several threads do not collide),
        // removed whatever happens.
        const TempDir dir("soc-python");
        o.out = dir.path() / "out";
        // The experiment runs on a thread of its own; this one, the caller's, watches it: every
        // 50 ms it lets Python handle signals (Ctrl-C cancels the run, which stops at the end of
        // the tasks under way) and hands the progress to the callback, on the caller's thread.
        ExperimentResult r;
        std::exception_ptr error;
        std::atomic<bool> done{false};
        std::mutex m;
        std::condition_variable cv;
        std::thread worker([&] {
          try {
            r = e.run(o);
          } catch (...) {
            error = std::current_exception();
          }
          {
            std::lock_guard lock(m);
            done = true;
          }
          cv.notify_all();
        });
        std::size_t seen = 0;
        bool interrupted = false;
        std::optional<py::error_already_set> callback_error;
        while (true) {
          bool finished = false;
          {
            py::gil_scoped_release release;  // other Python threads run while the experiment does
            std::unique_lock lock(m);
            finished = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done.load(); });
          }
          if (!interrupted && !callback_error) {
            if (PyErr_CheckSignals() != 0) {  // Ctrl-C (KeyboardInterrupt) or another signal's exception
              interrupted = true;
              monitor.cancel();
            } else if (!progress.is_none()) {
              std::size_t version = 0;
              const ProgressState st = monitor.latest(&version);
              if (version != seen) {
                seen = version;
                py::dict d;
                d["label"] = st.label;
                d["runs_done"] = st.runs_done;
                d["runs_total"] = st.runs_total;
                d["steps_done"] = st.steps_done;
                d["fraction"] = st.fraction;
                d["elapsed_s"] = st.elapsed_s;
                d["left_s"] = st.left_s;
                d["finished"] = st.finished;
                try {
                  progress(d);
                } catch (py::error_already_set& err) {  // the callback failed: stop the run, report it
                  callback_error.emplace(std::move(err));
                  monitor.cancel();
                }
              }
            }
          }
          if (finished) break;
        }
        {
          py::gil_scoped_release release;
          worker.join();
        }
        if (callback_error) throw std::move(*callback_error);
        if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
        if (error) std::rethrow_exception(error);
        // Every table the run wrote (or those asked for), in this call's private folder: read whatever
        // their size (a trace of a capped agent has 10^5 rows a run and more; the work limits bound it).
        std::vector<std::string> names = tables;
        if (names.empty()) {
          for (const auto& entry : std::filesystem::directory_iterator(r.out)) {
            if (entry.path().extension() == ".csv") names.push_back(entry.path().stem().string());
          }
          std::sort(names.begin(), names.end());
        }
        py::dict out;
        for (const std::string& t : names) {
          const std::filesystem::path file = r.out / (t + ".csv");
          if (std::filesystem::exists(file)) {
            out[py::str(t)] = columns_of(read_csv(file, std::numeric_limits<std::size_t>::max()));
          }
        }
        const std::filesystem::path manifest = r.out / "manifest.json";
        const std::string text = std::filesystem::exists(manifest) ? read_input_file(manifest, "the manifest") : std::string("{}");
        return py::make_tuple(out, text);
      },
      py::arg("name"), py::arg("runs") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = Int{py::int_(0)},
      py::arg("config") = py::none(), py::arg("overrides") = std::vector<std::string>{}, py::arg("sweep") = false,
      py::arg("tables") = std::vector<std::string>{}, py::arg("progress") = py::none(),
      py::arg("agents") = std::vector<std::string>{},
      "Runs a registered experiment: its configuration (or `config` layered over it) with `overrides` ('key=value' "
      "strings, as --set), only `agents` when given (--agents); returns ({table: columns as NumPy arrays} for each of `tables` the run wrote, every CSV when `tables` is empty; the manifest's JSON text). `progress(state)` is called on this thread as runs finish. Ctrl-C stops the run (KeyboardInterrupt). "
      "Use soc.run.");
}

}  // namespace soc::python
