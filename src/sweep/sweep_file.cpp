// The sweep file: experiment, base configuration, runs, seed, fixed keys and axes, and the grid.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "soc/core/error.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/io/config.hpp"
#include "soc/io/files.hpp"
#include "soc/io/names.hpp"
#include "soc/io/parse.hpp"
#include "soc/sweep/sweep.hpp"

namespace soc {

namespace {

constexpr std::int64_t kMaxExactInteger = std::int64_t{1} << 53;
constexpr std::size_t kMaxCells = 100'000;

// A value as an exact key: an integral double within 2^53 is the integer it equals, any other
// number its shortest round-trip text; strings, booleans and arrays their JSON.
std::string value_key(const nlohmann::json& v) {
  // (fmt rather than "i" + std::to_string: GCC 12 warns, wrongly, of an overlapping memcpy in the latter.)
  if (v.is_number_integer()) return fmt::format("i{}", v.get<std::int64_t>());
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::trunc(d) == d && std::abs(d) <= static_cast<double>(kMaxExactInteger)) {
      return fmt::format("i{}", static_cast<std::int64_t>(d));
    }
    return fmt::format("f{}", d);
  }
  return fmt::format("j{}", v.dump());
}

std::string where(const std::filesystem::path& file, const toml::node& n) {
  return n.source().begin.line > 0 ? fmt::format("{}:{}", file.string(), n.source().begin.line) : file.string();
}

nlohmann::json to_json(const std::filesystem::path& file, const toml::node& n) {
  if (const auto* v = n.as_integer()) return v->get();
  if (const auto* v = n.as_floating_point()) {
    if (!std::isfinite(v->get())) throw ConfigError(fmt::format("{}: a value must be finite", where(file, n)));
    return v->get();
  }
  if (const auto* v = n.as_boolean()) return v->get();
  if (const auto* v = n.as_string()) return v->get();
  if (const auto* a = n.as_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const toml::node& e : *a) out.push_back(to_json(file, e));
    return out;
  }
  throw ConfigError(fmt::format("{}: expected a number, a bool, a string or an array (a table is not a value)",
                                where(file, n)));
}

// linspace or logspace = [from, to, count].
std::vector<nlohmann::json> spaced(const std::filesystem::path& file, const toml::node& n, bool logarithmic) {
  const char* name = logarithmic ? "logspace" : "linspace";
  const toml::array* a = n.as_array();
  if (a == nullptr || a->size() != 3 || !(*a)[0].is_number() || !(*a)[1].is_number() || !(*a)[2].is_integer()) {
    throw ConfigError(fmt::format("{}: {} must be [from, to, count] (count an integer)", where(file, n), name));
  }
  // Integers past 2^53 have no exact double: the grid's values would not be the numbers written.
  for (std::size_t e = 0; e < 2; ++e) {
    if (const auto* i = (*a)[e].as_integer(); i != nullptr && (i->get() > kMaxExactInteger || i->get() < -kMaxExactInteger)) {
      throw ConfigError(fmt::format("{}: {}: {} is past 2^53 = {}, beyond which a number has no exact double; give the "
                                    "values as a list (values = [...]) to keep integers exact",
                                    where(file, (*a)[e]), name, i->get(), kMaxExactInteger));
    }
  }
  const double from = *(*a)[0].value<double>();
  const double to = *(*a)[1].value<double>();
  const std::int64_t count = (*a)[2].as_integer()->get();
  if (count < 1 || count > 100'000) {
    throw ConfigError(fmt::format("{}: {}: count {} must be in [1, 100000]", where(file, n), name, count));
  }
  if (!std::isfinite(from) || !std::isfinite(to) || (logarithmic && (from <= 0.0 || to <= 0.0))) {
    throw ConfigError(fmt::format("{}: {}: the ends must be finite{}", where(file, n), name,
                                  logarithmic ? " and positive" : ""));
  }
  std::vector<nlohmann::json> out;
  // linspace between integers with an integer step gives integers (seeds, sizes, caps).
  if (!logarithmic && (*a)[0].is_integer() && (*a)[1].is_integer()) {
    const std::int64_t lo = (*a)[0].value<std::int64_t>().value(), hi = (*a)[1].value<std::int64_t>().value();
    if (count == 1 || (hi - lo) % (count - 1) == 0) {
      const std::int64_t step = count == 1 ? 0 : (hi - lo) / (count - 1);
      for (std::int64_t i = 0; i < count; ++i) out.emplace_back(lo + i * step);
      return out;
    }
  }
  for (std::int64_t i = 0; i < count; ++i) {
    const double t = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    double v = logarithmic ? std::exp(std::log(from) + t * (std::log(to) - std::log(from))) : from + t * (to - from);
    if (i == count - 1) v = to;  // the end exactly
    // Twelve significant digits: 0.1 stays 0.1, not 0.10000000000000002, in the store and the cell keys.
    // (strtod, not std::stod: a subnormal value is a value, not an out_of_range exception.)
    out.emplace_back(std::strtod(fmt::format("{:.12g}", v).c_str(), nullptr));
  }
  return out;
}

}  // namespace

std::string toml_value(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
  if (v.is_number_float()) {
    std::string s = fmt::format("{}", v.get<double>());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  if (v.is_string()) {
    std::string out = "\"";
    for (char c : v.get<std::string>()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_value(v[i]);
    return out + "]";
  }
  throw std::invalid_argument("toml_value: not a TOML value");
}

Sweep read_sweep(const std::filesystem::path& file) {
  Sweep s;
  s.file = file;
  const toml::table doc = parse_toml(read_input_file(file, "the sweep file"), file.string());
  const std::set<std::string> known = {"experiment", "config", "runs", "seed", "agents", "set", "axis"};
  for (auto&& [k, v] : doc) {
    if (known.count(std::string(k.str())) == 0) {
      const std::string near = closest_name(std::string(k.str()), std::vector<std::string>(known.begin(), known.end()));
      throw ConfigError(fmt::format("{}: unknown key {}; valid keys: agents, axis, config, experiment, runs, seed, set{}",
                                    where(file, v), k.str(),
                                    near.empty() ? std::string() : fmt::format("; did you mean \"{}\"?", near)));
    }
  }
  const toml::node* exp = doc.get("experiment");
  if (exp == nullptr || !exp->is_string()) {
    throw ConfigError(fmt::format("{}: experiment = \"maze\" (or compare, reaching, infants, helplessness) is needed",
                                  file.string()));
  }
  s.experiment = exp->as_string()->get();
  try {
    find_experiment(s.experiment);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", where(file, *exp), e.what()));
  }
  if (const toml::node* c = doc.get("config")) {
    if (!c->is_string()) throw ConfigError(fmt::format("{}: config must be a path string", where(file, *c)));
    std::filesystem::path p(c->as_string()->get());
    if (p.is_relative()) p = file.parent_path() / p;
    if (!std::filesystem::is_regular_file(p)) {
      throw ConfigError(fmt::format("{}: config {}: no such file", where(file, *c), p.string()));
    }
    s.config = p;
  }
  if (const toml::node* r = doc.get("runs")) {
    if (!r->is_integer() || r->as_integer()->get() < 1 || r->as_integer()->get() > 10'000'000) {
      throw ConfigError(fmt::format("{}: runs must be an integer from 1 to 10000000", where(file, *r)));
    }
    s.runs = r->as_integer()->get();
  } else {
    throw ConfigError(fmt::format("{}: runs = N (runs per cell) is needed", file.string()));
  }
  if (const toml::node* r = doc.get("seed")) {
    if (!r->is_integer() || r->as_integer()->get() < 0) {
      throw ConfigError(fmt::format("{}: seed must be an integer from 0 to 2^63-1", where(file, *r)));
    }
    s.seed = static_cast<std::uint64_t>(r->as_integer()->get());
  }
  if (const toml::node* a = doc.get("agents")) {
    const toml::array* arr = a->as_array();
    if (arr == nullptr) throw ConfigError(fmt::format("{}: agents must be an array of agent names", where(file, *a)));
    for (const toml::node& e : *arr) {
      if (!e.is_string()) throw ConfigError(fmt::format("{}: agents must be an array of agent names", where(file, e)));
      s.agents.push_back(e.as_string()->get());
    }
  }
  std::vector<std::pair<std::string, int>> fixed_keys;  // canonical key, line
  if (const toml::node* fixed = doc.get("set")) {
    const toml::table* t = fixed->as_table();
    if (t == nullptr) throw ConfigError(fmt::format("{}: [set] must be a table of keys", where(file, *fixed)));
    for (auto&& [k, v] : *t) {
      const std::string key = dotted_key(key_parts(k.str(), where(file, v) + ": [set] key"));
      for (const auto& [other, line] : fixed_keys) {
        if (other == key) {
          throw ConfigError(fmt::format("{}: [set] key {} is already set (line {})", where(file, v), key, line));
        }
      }
      fixed_keys.emplace_back(key, static_cast<int>(v.source().begin.line));
      s.fixed.push_back(fmt::format("{}={}", key, toml_value(to_json(file, v))));
    }
  }
  const toml::node* axes = doc.get("axis");
  if (axes != nullptr) {
    const toml::array* arr = axes->as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) {
      throw ConfigError(fmt::format("{}: the axes are [[axis]] tables", where(file, *axes)));
    }
    for (const toml::node& n : *arr) {
      const toml::table& t = *n.as_table();
      SweepAxis axis;
      axis.line = static_cast<int>(t.source().begin.line);
      for (auto&& [k, v] : t) {
        const std::string key(k.str());
        if (key != "key" && key != "values" && key != "linspace" && key != "logspace" && key != "zip") {
          throw ConfigError(fmt::format("{}: unknown key {} in [[axis]]; valid keys: key, values, linspace, logspace, zip",
                                        where(file, v), key));
        }
      }
      const toml::node* key = t.get("key");
      if (key == nullptr || !key->is_string() || key->as_string()->get().empty()) {
        throw ConfigError(fmt::format("{}:{}: an [[axis]] needs key = \"a.configuration.key\"", file.string(), axis.line));
      }
      // The key as TOML reads it: two spellings of one key are one key (agents."frustration".leak is
      // agents.frustration.leak), in the store's columns and in the check below.
      axis.key = dotted_key(key_parts(key->as_string()->get(), where(file, *key) + ": axis key"));
      int given = 0;
      if (const toml::node* v = t.get("values")) {
        ++given;
        const toml::array* va = v->as_array();
        if (va == nullptr || va->empty()) {
          throw ConfigError(fmt::format("{}: values must be a non-empty array", where(file, *v)));
        }
        for (const toml::node& e : *va) axis.values.push_back(to_json(file, e));
      }
      if (const toml::node* v = t.get("linspace")) {
        ++given;
        axis.values = spaced(file, *v, false);
      }
      if (const toml::node* v = t.get("logspace")) {
        ++given;
        axis.values = spaced(file, *v, true);
      }
      if (given != 1) {
        throw ConfigError(fmt::format("{}:{}: axis {}: give exactly one of values, linspace, logspace", file.string(),
                                      axis.line, axis.key));
      }
      {
        // By an exact key of each value: 1 and 1.0 are one value, two integers past 2^53 two.
        std::map<std::string, std::size_t> seen;
        for (std::size_t i = 0; i < axis.values.size(); ++i) {
          const auto [it, fresh] = seen.emplace(value_key(axis.values[i]), i);
          if (!fresh) {
            throw ConfigError(fmt::format("{}:{}: axis {}: the value {} is given twice (values {} and {}); each cell "
                                          "must be another configuration", file.string(), axis.line, axis.key,
                                          toml_value(axis.values[i]), it->second + 1, i + 1));
          }
        }
      }
      if (const toml::node* z = t.get("zip")) {
        if (!z->is_string() || z->as_string()->get().empty()) {
          throw ConfigError(fmt::format("{}: zip must be a group name", where(file, *z)));
        }
        axis.zip = z->as_string()->get();
      }
      for (const auto& [other, line] : fixed_keys) {
        if (other == axis.key) {
          throw ConfigError(fmt::format("{}:{}: axis {} is also set in [set] (line {}); a key is either fixed or swept",
                                        file.string(), axis.line, axis.key, line));
        }
      }
      for (const SweepAxis& other : s.axes) {
        if (other.key == axis.key) {
          throw ConfigError(fmt::format("{}:{}: axis {} is already an axis (line {})", file.string(), axis.line,
                                        axis.key, other.line));
        }
      }
      s.axes.push_back(std::move(axis));
    }
  }
  // The groups: each axis alone, or the axes of one zip, in order of first appearance.
  std::vector<std::vector<std::size_t>> groups;
  std::map<std::string, std::size_t> zip_group;
  for (std::size_t i = 0; i < s.axes.size(); ++i) {
    const SweepAxis& a = s.axes[i];
    if (a.zip.empty()) {
      groups.push_back({i});
      continue;
    }
    const auto [it, fresh] = zip_group.emplace(a.zip, groups.size());
    if (fresh) {
      groups.push_back({i});
    } else {
      const SweepAxis& first = s.axes[groups[it->second].front()];
      if (first.values.size() != a.values.size()) {
        throw ConfigError(fmt::format("{}:{}: axis {} has {} values, but {} (line {}) in zip \"{}\" has {}",
                                      file.string(), a.line, a.key, a.values.size(), first.key, first.line, a.zip,
                                      first.values.size()));
      }
      groups[it->second].push_back(i);
    }
  }
  double cells = 1.0;
  for (const auto& g : groups) cells *= static_cast<double>(s.axes[g.front()].values.size());
  // Every cell is resolved and checked before anything runs (about 1.5 ms a cell on one core of the
  // machine in bench/README.md), is a row of the store and one transaction: 10^5 cells take about a
  // minute to check on 2 cores. A bigger grid is several sweep files (or stores).
  if (cells > static_cast<double>(kMaxCells)) {
    throw ConfigError(fmt::format("{}: the grid has {:.0f} cells; at most {} (every cell is checked before anything "
                                  "runs, ~1.5 ms a cell); split it into several sweep files",
                                  file.string(), cells, kMaxCells));
  }
  // The grid, the first group varying slowest.
  std::vector<std::size_t> at(groups.size(), 0);
  for (std::size_t index = 0; index < static_cast<std::size_t>(cells); ++index) {
    SweepCell cell;
    cell.index = index;
    cell.values.resize(s.axes.size());
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (std::size_t a : groups[g]) cell.values[a] = s.axes[a].values[at[g]];
    }
    cell.sets = s.fixed;
    for (std::size_t a = 0; a < s.axes.size(); ++a) {
      cell.sets.push_back(fmt::format("{}={}", s.axes[a].key, toml_value(cell.values[a])));
    }
    s.cells.push_back(std::move(cell));
    for (std::size_t g = groups.size(); g-- > 0;) {
      if (++at[g] < s.axes[groups[g].front()].values.size()) break;
      at[g] = 0;
    }
  }
  return s;
}

}  // namespace soc
