#pragma once
// Strict TOML configuration with a resolved record.
//
// A Config is a TOML document (a file, plus --set overrides) read through typed
// getters that name their default and valid range. Every value handed out,
// given or defaulted, is recorded in resolved(), which goes into manifest.json.
// After reading, check_unknown() rejects every key nobody asked for and lists
// the valid keys of its table: a misspelt key is an error, not a silent default.
//
// Every error is a soc::ConfigError whose message starts with where the value
// came from ("configs/maze.toml:12" or "--set") and names the key:
//
//   configs/maze.toml:12: agents.frustration.leak = -1 is out of range: must be >= 0
//   --set maze.cap: expected an integer, got string "abc"
//   configs/maze.toml:3: unknown key maze.epoch; valid keys in [maze]: cap, epochs, layouts, ...
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace soc {

/// Every number of a configuration is at most 10^6 in magnitude, whatever its
/// range: outcomes, rewards and initial values are summed over up to 10^11 steps,
/// and 10^17 is still far from overflowing a double.
inline constexpr double kMaxMagnitude = 1e6;

/// An interval for a numeric key; open ends exclude the bound. An infinite end
/// stands for the magnitude limit, kMaxMagnitude.
struct Range {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;
  bool high_open = false;

  static Range at_least(double v) { return {v, std::numeric_limits<double>::infinity(), false, false}; }
  static Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range half_open(double lo, double hi) { return {lo, hi, true, false}; }  ///< (lo, hi]
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;
};

class Config;

/// Joins key parts into a dotted TOML key, quoting the parts that need it.
std::string dotted_key(const std::vector<std::string>& parts);

/// The parts of a dotted TOML key as TOML reads them: `agents."frustration".leak` and
/// `agents.frustration.leak` are both {agents, frustration, leak}. soc::ConfigError naming `where`
/// when `key` is not one key (empty, not TOML, or holding a newline or other control character).
std::vector<std::string> key_parts(std::string_view key, std::string_view where);

/// A table of the document (possibly absent, then every getter returns its default).
class ConfigSection {
 public:
  double number(std::string_view key, double fallback, Range range = {});
  /// A number with no default: nothing when the key is absent (and nothing in resolved()), but the
  /// key is a valid one of this table either way (the unknown-key error lists it).
  std::optional<double> optional_number(std::string_view key, Range range = {});
  /// Marks `key` a valid key of this table that is not read (check_unknown passes it; nothing in
  /// resolved()).
  void ignore(std::string_view key);
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t low, std::int64_t high);
  bool boolean(std::string_view key, bool fallback);
  /// A string; when `choices` is not empty the value must be one of them.
  std::string string(std::string_view key, std::string_view fallback,
                     const std::vector<std::string>& choices = {});
  std::vector<std::string> strings(std::string_view key, const std::vector<std::string>& fallback);
  /// An array of numbers (integers allowed), each within `range`.
  std::vector<double> numbers(std::string_view key, const std::vector<double>& fallback, Range range = {});
  std::vector<std::int64_t> integers(std::string_view key, const std::vector<std::int64_t>& fallback,
                                     std::int64_t low, std::int64_t high);
  /// A file path; a relative one is taken relative to the folder of the file
  /// that set it (the working directory for --set).
  std::filesystem::path path(std::string_view key, std::string_view fallback);
  /// An array of file paths, each resolved as path() does. Recorded as absolute paths.
  std::vector<std::filesystem::path> paths(std::string_view key, const std::vector<std::string>& fallback);
  /// A sub-table (the section is empty when the table is absent).
  ConfigSection section(std::string_view key);
  /// A display label (io/names.hpp: no control characters, at most 80).
  std::string label(std::string_view key, std::string_view fallback);
  /// A colour for a figure (io/names.hpp: "#rrggbb" or a colour name).
  std::string colour(std::string_view key, std::string_view fallback);
  /// The keys of this table that hold tables (the agent names under [agents], the
  /// mazes, groups, responses), in key order. They become file names and figure
  /// titles, so each must be a name (io/names.hpp); ConfigError otherwise.
  [[nodiscard]] std::vector<std::string> table_keys() const;
  /// table_keys() for a table of named entries (agents, groups, mazes): an entry that
  /// the file does not have, created by --set alone, must give one of `defining_keys`
  /// (an agent its temperature or type). Otherwise it is a typo of an existing name,
  /// or an unquoted dotted name, and the ConfigError says so:
  ///   --set: no agent named "frustraton"; agents are: ..., frustration; did you mean "frustration"? ...
  [[nodiscard]] std::vector<std::string> named_tables(std::string_view what,
                                                      const std::vector<std::string>& defining_keys) const;
  [[nodiscard]] bool has(std::string_view key) const;

  /// "file:line" of the key (or of this table when the key is absent).
  [[nodiscard]] std::string where(std::string_view key) const;
  /// The key's full dotted name, e.g. agents."annealed-0.001".floor
  [[nodiscard]] std::string name(std::string_view key) const;
  /// This table's dotted name, e.g. agents.frustration
  [[nodiscard]] std::string dotted() const { return dotted_key(path_); }
  /// Throws ConfigError "<where>: <name>: <message>".
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;

 private:
  friend class Config;
  ConfigSection(Config* config, std::vector<std::string> path) : config_(config), path_(std::move(path)) {}
  nlohmann::json& record(std::string_view key);
  Config* config_;
  std::vector<std::string> path_;
};

/// A top-level table of named entries, for Config::layer_file: its name, and the keys that say what
/// kind of entry an entry is (an agent's type and temperature), so that an entry of another kind
/// replaces the old one instead of merging with it.
struct NamedEntries {
  std::string section;
  std::vector<std::string> kind_keys;
};

class Config {
 public:
  static Config from_file(const std::filesystem::path& file);
  static Config from_string(std::string_view text, const std::string& source);
  Config(Config&&) noexcept;
  Config& operator=(Config&&) noexcept;
  ~Config();

  /// Layers the TOML file `file` over this configuration (soc's --config over the experiment's
  /// default): its values replace these key by key and tables merge. In a table of named entries
  /// (`named`: [agents], [mazes], ...) an entry of an existing name changes only the keys the file
  /// gives, unless it gives a kind key (`NamedEntries::kind_keys`, e.g. an agent's temperature) of
  /// another value, which makes it a new entry under that name, replacing the old one whole; a new
  /// name is added beside the defaults; and `replace = true` in the file's table makes its entries
  /// the whole set. Every value keeps its file and line for errors, and a relative path is taken
  /// relative to the folder of the file that set it. Both files count as inputs.
  void layer_file(const std::filesystem::path& file, const std::vector<NamedEntries>& named);
  /// Applies one "key=value" override (value in TOML syntax; a bare word is a string).
  void set(std::string_view assignment);
  ConfigSection root() { return ConfigSection(this, {}); }
  /// Keeps only the named tables of [section] (soc's --agents): every other table under it is
  /// dropped, before any getter reads them. ConfigError naming `flag` when the configuration has
  /// no [section] or a name is not one of its tables (with the nearest name).
  void keep_only_tables(std::string_view section, const std::vector<std::string>& names, std::string_view flag);
  /// The tables of [section] that keep_only_tables dropped (--agents): a key elsewhere that names
  /// one of them, such as compare's [sweep.values], is then no typo (ConfigSection::ignore).
  [[nodiscard]] std::vector<std::string> dropped_tables(std::string_view section) const;
  /// Throws ConfigError listing every key that no getter asked for.
  void check_unknown() const;
  [[nodiscard]] const nlohmann::json& resolved() const noexcept { return resolved_; }
  /// resolved() as a TOML document (soc's --print-config): every key the experiment read, with
  /// the value it used, defaults included; a valid --config for the same run.
  [[nodiscard]] std::string resolved_toml() const;
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  /// Every input file the configuration named: its own file (if any), then each path that
  /// path() and paths() returned, in the order asked, without repeats (the manifest hashes them).
  [[nodiscard]] std::vector<std::filesystem::path> input_files() const;

 private:
  friend class ConfigSection;
  struct Impl;
  Config();
  std::unique_ptr<Impl> impl_;
  std::filesystem::path file_;
  nlohmann::json resolved_ = nlohmann::json::object();
  std::map<std::vector<std::string>, std::set<std::string>> requested_;
  std::set<std::vector<std::string>> overridden_;  // keys given with --set (and everything under them)
  std::map<std::string, std::vector<std::string>, std::less<>> dropped_;  // keep_only_tables: section -> names
  std::vector<std::filesystem::path> inputs_;       // paths handed out by path() and paths()
  std::vector<std::filesystem::path> layers_;       // the files under file_ (layer_file)
  /// "--set" when the key (or a table above it) came from --set.
  [[nodiscard]] bool from_set(const std::vector<std::string>& parts) const;
};

}  // namespace soc
