#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/io/csv.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

// A CSV table as a dict of NumPy arrays: float64 where every cell is a number, else str.
py::dict columns_of(const CsvTable& t) {
  py::dict out;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    std::vector<double> numbers;
    bool numeric = true;
    for (const auto& row : t.rows) {
      try {
        std::size_t used = 0;
        const double v = row[c].empty() ? std::nan("") : std::stod(row[c], &used);
        if (!row[c].empty() && used != row[c].size()) throw std::invalid_argument("not a number");
        numbers.push_back(v);
      } catch (const std::exception&) {
        numeric = false;
        break;
      }
    }
    if (numeric) {
      out[py::str(t.header[c])] = py::array_t<double>(static_cast<py::ssize_t>(numbers.size()), numbers.data());
    } else {
      py::list cells;
      for (const auto& row : t.rows) cells.append(row[c]);
      out[py::str(t.header[c])] = py::module_::import("numpy").attr("array")(cells);
    }
  }
  return out;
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

  m.def(
      "_run",
      [](const std::string& name, std::optional<std::int64_t> runs, std::optional<std::int64_t> seed, int threads,
         const std::vector<std::string>& overrides, bool sweep) {
        const ExperimentDef& e = find_experiment(name);
        if (sweep && name != "compare") throw ConfigError("soc.run: sweep=True is for \"compare\" only");
        RunOptions o;
        o.runs = runs;
        o.seed = seed;
        o.threads = threads;
        o.sets = overrides;
        o.quiet = true;
        o.figures = false;
        o.sweep = sweep;
        o.command_line = fmt::format("soc.run(\"{}\")", name);
        // A folder of this call's own (concurrent calls from several threads do not collide),
        // removed whatever happens.
        std::string pattern = (std::filesystem::temp_directory_path() / "soc-python-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("soc.run: cannot create a temporary folder");
        const std::filesystem::path dir(pattern);
        struct Cleanup {
          std::filesystem::path dir;
          ~Cleanup() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
          }
        } cleanup{dir};
        o.out = dir / "out";
        ExperimentResult r;
        {
          py::gil_scoped_release release;  // other Python threads run while the experiment does
          r = e.run(o);
        }
        const std::filesystem::path table = std::filesystem::exists(r.out / "summary.csv") ? r.out / "summary.csv"
                                            : std::filesystem::exists(r.out / "sweep.csv") ? r.out / "sweep.csv"
                                                                                             : r.out / "curves.csv";
        py::dict summary = columns_of(read_csv(table));
        py::list claims;
        for (const Claim& c : r.claims) {
          py::dict d;
          d["id"] = c.id;
          d["description"] = c.description;
          d["value"] = c.value;
          d["comparison"] = std::string(to_string(c.comparison));
          d["threshold"] = c.threshold;
          d["verdict"] = std::string(c.verdict());
          claims.append(d);
        }
        return py::make_tuple(summary, claims);
      },
      py::arg("name"), py::arg("runs") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
      py::arg("overrides") = std::vector<std::string>{}, py::arg("sweep") = false,
      "Runs a registered experiment with its default configuration and `overrides` ('key=value' strings, as "
      "--set); returns (summary columns as NumPy arrays, claims). Use soc.run.");
}

}  // namespace soc::python
