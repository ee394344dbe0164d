#include "soc/io/config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <toml++/toml.h>

#include "soc/core/error.hpp"
#include "soc/io/files.hpp"
#include "soc/io/names.hpp"
#include "soc/io/parse.hpp"

namespace soc {

struct Config::Impl {
  toml::table doc;
  toml::table file_doc;  // the file alone, before any --set
  std::set<std::vector<std::string>> opened;  // sections asked for
};

namespace {

bool is_bare(std::string_view k) {
  if (k.empty()) return false;
  for (char c : k) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string location(const toml::source_region& src) {
  // Only nodes that --set created (copied into the document) have no source file.
  const std::string file = src.path ? *src.path : std::string("--set");
  if (file == "--set") return "--set";
  if (src.begin.line == 0) return file;
  return fmt::format("{}:{}", file, src.begin.line);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return fmt::format("string \"{}\"", printable(n.as_string()->get()));
    case toml::node_type::integer: return fmt::format("integer {}", n.as_integer()->get());
    case toml::node_type::floating_point: return fmt::format("number {}", n.as_floating_point()->get());
    case toml::node_type::boolean: return fmt::format("boolean {}", n.as_boolean()->get());
    default: return "date/time";
  }
}

const toml::table* find_table(const toml::table& doc, const std::vector<std::string>& path) {
  const toml::table* t = &doc;
  for (const auto& part : path) {
    const toml::node* n = t->get(part);
    if (n == nullptr || !n->is_table()) return nullptr;
    t = n->as_table();
  }
  return t;
}

void merge(toml::table& into, const toml::table& from) {
  for (auto&& [k, v] : from) {
    toml::node* existing = into.get(k.str());
    if (v.is_table() && existing != nullptr && existing->is_table()) {
      merge(*existing->as_table(), *v.as_table());
    } else {
      v.visit([&, key = std::string(k.str())](auto&& node) { into.insert_or_assign(key, node); });
    }
  }
}

// merge(), moving the nodes of `from` so that they keep their source (file and line).
void merge_moving(toml::table& into, toml::table& from) {
  for (auto&& [k, v] : from) {
    const std::string key(k.str());
    toml::node* existing = into.get(key);
    if (v.is_table() && existing != nullptr && existing->is_table()) {
      merge_moving(*existing->as_table(), *v.as_table());
    } else {
      v.visit([&](auto&& node) { into.insert_or_assign(key, std::move(node)); });
    }
  }
}

// A string value of `entry` at `key`, or nothing.
std::optional<std::string> string_at(const toml::table& entry, const std::string& key) {
  const toml::node* n = entry.get(key);
  if (n == nullptr || !n->is_string()) return std::nullopt;
  return n->as_string()->get();
}

// merge_moving() for a table of named entries (Config::layer_file): the layer's `replace = true`
// makes its entries the whole set; otherwise an entry of an existing name merges key by key,
// unless it names another kind (a kind key with another value), and a new name is added.
void merge_entries(toml::table& into, toml::table& from, const NamedEntries& entries) {
  if (toml::node* r = from.get("replace")) {
    if (!r->is_boolean()) {
      throw ConfigError(fmt::format("{}: {}.replace: must be true (the file's entries are the whole set) or false "
                                    "(they merge with the defaults)", location(r->source()), entries.section));
    }
    const bool whole = r->as_boolean()->get();
    from.erase("replace");
    if (whole) {
      into.clear();
      merge_moving(into, from);
      return;
    }
  }
  for (auto&& [k, v] : from) {
    const std::string name(k.str());
    toml::node* existing = into.get(name);
    bool same_kind = existing != nullptr && existing->is_table() && v.is_table();
    if (same_kind) {
      for (const std::string& kind : entries.kind_keys) {
        const auto theirs = string_at(*v.as_table(), kind);
        if (theirs && theirs != string_at(*existing->as_table(), kind)) same_kind = false;
      }
    }
    if (same_kind) {
      merge_moving(*existing->as_table(), *v.as_table());
    } else {
      v.visit([&](auto&& node) { into.insert_or_assign(name, std::move(node)); });
    }
  }
}

std::string quote_toml_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string dotted_key(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) {
    if (!out.empty()) out += '.';
    out += is_bare(p) ? p : quote_toml_string(p);
  }
  return out;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v) || std::abs(v) > kMaxMagnitude) return false;
  const bool lo_ok = low_open ? v > low : v >= low;
  const bool hi_ok = high_open ? v < high : v <= high;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool lo_inf = std::isinf(low);
  const bool hi_inf = std::isinf(high);
  if (lo_inf && hi_inf) return fmt::format("a number of magnitude at most {:g}", kMaxMagnitude);
  if (hi_inf) return fmt::format("{} {} (and at most {:g})", low_open ? ">" : ">=", low, kMaxMagnitude);
  if (lo_inf) return fmt::format("{} {} (and at least {:g})", high_open ? "<" : "<=", high, -kMaxMagnitude);
  return fmt::format("in {}{}, {}{}", low_open ? "(" : "[", low, high, high_open ? ")" : "]");
}

// --- Config ------------------------------------------------------------------------------------

Config::Config() : impl_(std::make_unique<Impl>()) {}
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;
Config::~Config() = default;

Config Config::from_string(std::string_view text, const std::string& source) {
  Config c;
  c.impl_->doc = parse_toml(text, source);
  c.impl_->file_doc = c.impl_->doc;
  c.file_ = source;
  return c;
}

Config Config::from_file(const std::filesystem::path& file) {
  return from_string(read_input_file(file, "the configuration file"), file.string());
}

void Config::layer_file(const std::filesystem::path& file, const std::vector<NamedEntries>& named) {
  Config layer = from_file(file);
  toml::table& doc = layer.impl_->doc;
  for (const NamedEntries& entries : named) {
    toml::node* theirs = doc.get(entries.section);
    toml::node* ours = impl_->doc.get(entries.section);
    if (theirs == nullptr || !theirs->is_table()) continue;
    if (ours == nullptr || !ours->is_table()) {
      impl_->doc.insert_or_assign(entries.section, toml::table{});
      ours = impl_->doc.get(entries.section);
    }
    merge_entries(*ours->as_table(), *theirs->as_table(), entries);
    doc.erase(entries.section);
  }
  merge_moving(impl_->doc, doc);
  impl_->file_doc = impl_->doc;
  layers_.push_back(file_);
  file_ = file;
}

namespace {
// A control character (a newline, a tab, ...) in a --set: TOML would read a newline as the start of
// a second assignment, so "maze.cap=5\nrun.runs=3" would set two keys.
void refuse_control(std::string_view text, std::string_view where) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      throw ConfigError(fmt::format("{} \"{}\": holds a control character (a newline, a tab, ...); one --set is "
                                    "one key=value on one line", where, printable(text)));
    }
  }
}

// The key parts of a table that is one chain of single keys ending in a value (what one
// assignment parses to); empty when it is not that.
std::vector<std::string> single_chain(const toml::table& t) {
  std::vector<std::string> parts;
  const toml::table* at = &t;
  while (true) {
    if (at->size() != 1) return {};
    const auto entry = at->begin();
    const toml::node& v = entry->second;
    parts.emplace_back(entry->first.str());
    if (!v.is_table() || v.as_table()->is_inline()) return v.is_table() ? std::vector<std::string>{} : parts;
    at = v.as_table();
  }
}
}  // namespace

std::vector<std::string> key_parts(std::string_view key, std::string_view where) {
  refuse_control(key, where);
  std::vector<std::string> parts;
  try {
    const toml::table t = parse_toml(std::string(key) + " = 0", "the key");
    parts = single_chain(t);
    // The value must be the 0 appended, where it was appended: "maze.cap = 7 #" is a key, a value and
    // a comment, not a key.
    const toml::node* leaf = &t;
    for (const std::string& p : parts) leaf = leaf->as_table()->get(p);
    if (parts.empty() || leaf == nullptr || !leaf->is_integer() ||
        leaf->source().begin.column != static_cast<toml::source_index>(key.size() + 4)) {
      parts.clear();
    }
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{} \"{}\": not a valid key ({})", where, printable(key), e.what()));
  }
  if (parts.empty()) throw ConfigError(fmt::format("{} \"{}\": not one key", where, printable(key)));
  return parts;
}

void Config::set(std::string_view assignment) {
  refuse_control(assignment, "--set");
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(fmt::format("--set expects key=value, got \"{}\"", printable(assignment)));
  }
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  toml::table parsed;
  try {
    parsed = parse_toml(key + " = " + value, "--set");
  } catch (const ConfigError&) {
    try {
      parsed = parse_toml(key + " = " + quote_toml_string(value), "--set");
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("--set {}: not a valid key ({})", printable(assignment), e.what()));
    }
  }
  // One key and one value: "a=1, b=2" or an inline table would set several.
  if (single_chain(parsed).empty()) {
    throw ConfigError(fmt::format("--set {}: sets one key to one value (a number, a bool, a string or an array); "
                                  "give each key a --set of its own", printable(assignment)));
  }
  auto note = [&](auto&& self, const toml::table& t, std::vector<std::string> prefix) -> void {
    for (auto&& [k, v] : t) {
      std::vector<std::string> child = prefix;
      child.emplace_back(k.str());
      if (v.is_table()) {
        self(self, *v.as_table(), child);
      } else {
        overridden_.insert(child);
      }
    }
  };
  note(note, parsed, {});
  merge(impl_->doc, parsed);
}

bool Config::from_set(const std::vector<std::string>& parts) const {
  std::vector<std::string> prefix;
  for (const auto& p : parts) {
    prefix.push_back(p);
    if (overridden_.count(prefix) > 0) return true;
  }
  return false;
}

void Config::check_unknown() const {
  std::vector<std::string> errors;
  auto walk = [&](auto&& self, const toml::table& table, const std::vector<std::string>& path) -> void {
    const auto req = requested_.find(path);
    for (auto&& [k, v] : table) {
      std::vector<std::string> child = path;
      child.emplace_back(k.str());
      const bool known = req != requested_.end() && req->second.count(std::string(k.str())) > 0;
      if (!known) {
        std::string valid = req == requested_.end() || req->second.empty()
                                ? std::string("(none)")
                                : fmt::format("{}", fmt::join(req->second, ", "));
        const std::string near =
            req == requested_.end()
                ? std::string()
                : closest_name(std::string(k.str()), std::vector<std::string>(req->second.begin(), req->second.end()));
        errors.push_back(fmt::format("{}: unknown key {}{}; valid keys in [{}]: {}",
                                     from_set(child) ? std::string("--set") : location(v.source()),
                                     dotted_key(child), near.empty() ? std::string() : fmt::format(" (did you mean {}?)", near),
                                     path.empty() ? "top level" : dotted_key(path), valid));
        continue;
      }
      if (v.is_table() && impl_->opened.count(child) > 0) self(self, *v.as_table(), child);
    }
  };
  walk(walk, impl_->doc, {});
  if (!errors.empty()) throw ConfigError(fmt::format("{}", fmt::join(errors, "\n")));
}

// --- ConfigSection -----------------------------------------------------------------------------

namespace {
std::vector<std::string> child_parts(const std::vector<std::string>& path, std::string_view key) {
  std::vector<std::string> parts = path;
  parts.emplace_back(key);
  return parts;
}

const toml::node* lookup(const toml::table& doc, const std::vector<std::string>& path, std::string_view key) {
  const toml::table* t = find_table(doc, path);
  return t == nullptr ? nullptr : t->get(key);
}
}  // namespace

std::string ConfigSection::name(std::string_view key) const {
  std::vector<std::string> parts = path_;
  parts.emplace_back(key);
  return dotted_key(parts);
}

std::string ConfigSection::where(std::string_view key) const {
  const toml::table& doc = config_->impl_->doc;
  std::vector<std::string> parts = path_;
  parts.emplace_back(key);
  if (config_->from_set(parts)) return "--set";
  if (const toml::node* n = lookup(doc, path_, key)) return location(n->source());
  if (const toml::table* t = find_table(doc, path_); t != nullptr && t->source().begin.line > 0) {
    return location(t->source());
  }
  return config_->file_.string();
}

void ConfigSection::fail(std::string_view key, std::string_view message) const {
  throw ConfigError(fmt::format("{}: {}: {}", where(key), name(key), message));
}

nlohmann::json& ConfigSection::record(std::string_view key) {
  config_->requested_[path_].insert(std::string(key));
  nlohmann::json* j = &config_->resolved_;
  for (const auto& part : path_) j = &(*j)[part];
  return (*j)[std::string(key)];
}

bool ConfigSection::has(std::string_view key) const {
  return lookup(config_->impl_->doc, path_, key) != nullptr;
}

double ConfigSection::number(std::string_view key, double fallback, Range range) {
  double v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (n->is_integer()) {
      v = static_cast<double>(n->as_integer()->get());
    } else if (n->is_floating_point()) {
      v = n->as_floating_point()->get();
    } else {
      fail(key, fmt::format("expected a number, got {}", type_name(*n)));
    }
  }
  if (!range.contains(v)) {
    throw ConfigError(fmt::format("{}: {} = {} is out of range: must be {}", where(key), name(key), v,
                                  range.describe()));
  }
  record(key) = v;
  return v;
}

std::optional<double> ConfigSection::optional_number(std::string_view key, Range range) {
  if (!has(key)) {
    ignore(key);
    return std::nullopt;
  }
  return number(key, 0.0, range);
}

void ConfigSection::ignore(std::string_view key) { config_->requested_[path_].insert(std::string(key)); }

std::int64_t ConfigSection::integer(std::string_view key, std::int64_t fallback, std::int64_t low,
                                    std::int64_t high) {
  std::int64_t v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_integer()) fail(key, fmt::format("expected an integer, got {}", type_name(*n)));
    v = n->as_integer()->get();
  }
  if (v < low || v > high) {
    throw ConfigError(fmt::format("{}: {} = {} is out of range: must be in [{}, {}]", where(key), name(key), v,
                                  low, high));
  }
  record(key) = v;
  return v;
}

bool ConfigSection::boolean(std::string_view key, bool fallback) {
  bool v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_boolean()) fail(key, fmt::format("expected true or false, got {}", type_name(*n)));
    v = n->as_boolean()->get();
  }
  record(key) = v;
  return v;
}

std::string ConfigSection::string(std::string_view key, std::string_view fallback,
                                  const std::vector<std::string>& choices) {
  std::string v(fallback);
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_string()) fail(key, fmt::format("expected a string, got {}", type_name(*n)));
    v = n->as_string()->get();
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
    fail(key, fmt::format("\"{}\" is not one of: {}", v, fmt::join(choices, ", ")));
  }
  record(key) = v;
  return v;
}

std::vector<std::string> ConfigSection::strings(std::string_view key, const std::vector<std::string>& fallback) {
  std::vector<std::string> v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_array()) fail(key, fmt::format("expected an array of strings, got {}", type_name(*n)));
    v.clear();
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_string()) fail(key, fmt::format("expected an array of strings, got an element {}", type_name(e)));
      v.push_back(e.as_string()->get());
    }
  }
  record(key) = v;
  return v;
}

std::vector<double> ConfigSection::numbers(std::string_view key, const std::vector<double>& fallback, Range range) {
  std::vector<double> v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_array()) fail(key, fmt::format("expected an array of numbers, got {}", type_name(*n)));
    v.clear();
    for (const toml::node& e : *n->as_array()) {
      if (e.is_integer()) {
        v.push_back(static_cast<double>(e.as_integer()->get()));
      } else if (e.is_floating_point()) {
        v.push_back(e.as_floating_point()->get());
      } else {
        fail(key, fmt::format("expected an array of numbers, got an element {}", type_name(e)));
      }
    }
  }
  for (double x : v) {
    if (!range.contains(x)) fail(key, fmt::format("element {} is out of range: must be {}", x, range.describe()));
  }
  record(key) = v;
  return v;
}

std::vector<std::int64_t> ConfigSection::integers(std::string_view key, const std::vector<std::int64_t>& fallback,
                                                  std::int64_t low, std::int64_t high) {
  std::vector<std::int64_t> v = fallback;
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key)) {
    if (!n->is_array()) fail(key, fmt::format("expected an array of integers, got {}", type_name(*n)));
    v.clear();
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_integer()) fail(key, fmt::format("expected an array of integers, got an element {}", type_name(e)));
      v.push_back(e.as_integer()->get());
    }
  }
  for (std::int64_t x : v) {
    if (x < low || x > high) fail(key, fmt::format("element {} is out of range: must be in [{}, {}]", x, low, high));
  }
  record(key) = v;
  return v;
}

namespace {
std::filesystem::path resolve_against(bool from_set, const std::filesystem::path& config_file,
                                      const std::string& text, const toml::node* node = nullptr) {
  // A path from a file is relative to the folder of the file that set it (a layered --config over
  // the default one: each its own); one from --set to the working directory.
  std::filesystem::path file = config_file;
  if (node != nullptr && node->source().path) file = *node->source().path;
  const std::filesystem::path base = from_set ? std::filesystem::path() : file.parent_path();
  std::filesystem::path p(text);
  if (p.is_relative() && !base.empty()) p = base / p;
  return std::filesystem::absolute(p).lexically_normal();
}
}  // namespace

std::filesystem::path ConfigSection::path(std::string_view key, std::string_view fallback) {
  const toml::node* n = lookup(config_->impl_->doc, path_, key);
  std::string text(fallback);
  if (n != nullptr) {
    if (!n->is_string()) fail(key, fmt::format("expected a path string, got {}", type_name(*n)));
    text = n->as_string()->get();
  }
  std::filesystem::path p = resolve_against(n != nullptr && config_->from_set(child_parts(path_, key)), config_->file_, text, n);
  record(key) = p.string();
  config_->inputs_.push_back(p);
  return p;
}

std::vector<std::filesystem::path> ConfigSection::paths(std::string_view key, const std::vector<std::string>& fallback) {
  const toml::node* n = lookup(config_->impl_->doc, path_, key);
  std::vector<std::filesystem::path> out;
  if (n == nullptr) {
    for (const auto& f : fallback) out.push_back(resolve_against(false, config_->file_, f));
  } else {
    if (!n->is_array()) fail(key, fmt::format("expected an array of path strings, got {}", type_name(*n)));
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_string()) fail(key, fmt::format("expected an array of path strings, got an element {}", type_name(e)));
      out.push_back(resolve_against(config_->from_set(child_parts(path_, key)), config_->file_, e.as_string()->get(), n));
    }
  }
  nlohmann::json& j = record(key);
  j = nlohmann::json::array();
  for (const auto& p : out) j.push_back(p.string());
  config_->inputs_.insert(config_->inputs_.end(), out.begin(), out.end());
  return out;
}

ConfigSection ConfigSection::section(std::string_view key) {
  std::vector<std::string> child = path_;
  child.emplace_back(key);
  if (const toml::node* n = lookup(config_->impl_->doc, path_, key); n != nullptr && !n->is_table()) {
    fail(key, fmt::format("expected a table, got {}", type_name(*n)));
  }
  config_->requested_[path_].insert(std::string(key));
  config_->impl_->opened.insert(child);
  return ConfigSection(config_, child);
}

std::vector<std::string> ConfigSection::table_keys() const {
  std::vector<std::string> keys;
  if (const toml::table* t = find_table(config_->impl_->doc, path_)) {
    for (auto&& [k, v] : *t) {
      if (!v.is_table()) continue;
      const std::string key(k.str());
      require_text(where(key), fmt::format("[{}]: the name", name(key)), key, TextKind::kName);
      keys.push_back(key);
    }
  }
  return keys;
}

std::vector<std::string> ConfigSection::named_tables(std::string_view what,
                                                     const std::vector<std::string>& defining_keys) const {
  const std::vector<std::string> keys = table_keys();
  const toml::table* in_file = find_table(config_->impl_->file_doc, path_);
  std::vector<std::string> known;
  if (in_file != nullptr) {
    for (auto&& [k, v] : *in_file) {
      if (v.is_table()) known.emplace_back(k.str());
    }
  }
  for (const std::string& key : keys) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const toml::table* t = find_table(config_->impl_->doc, child_parts(path_, key));
    if (std::any_of(defining_keys.begin(), defining_keys.end(), [&](const std::string& d) { return t->contains(d); })) {
      continue;  // a new entry that says what it is
    }
    // The nearest known name; an unquoted dotted name ("annealed-0" with a sub-table
    // "05") is matched exactly first.
    std::string suggestion;
    for (auto&& [sub, v] : *t) {
      const std::string joined = key + "." + std::string(sub.str());
      if (v.is_table() && std::find(known.begin(), known.end(), joined) != known.end()) suggestion = joined;
    }
    if (suggestion.empty()) suggestion = closest_name(key, known);
    std::string message = fmt::format("{}: no {} named \"{}\"; {}s are: {}", where(key), what, key, what,
                                      known.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(known, ", ")));
    if (!suggestion.empty()) message += fmt::format("; did you mean \"{}\"?", suggestion);
    message += fmt::format(" A new {} must give its {}.", what, fmt::join(defining_keys, " or "));
    if (!suggestion.empty() && suggestion.find('.') != std::string::npos) {
      message += fmt::format(" A name with a dot is quoted: --set '{}.KEY=VALUE'", dotted_key(child_parts(path_, suggestion)));
    }
    throw ConfigError(message);
  }
  return keys;
}

std::string ConfigSection::label(std::string_view key, std::string_view fallback) {
  std::string v = string(key, fallback);
  require_text(where(key), name(key), v, TextKind::kLabel);
  return v;
}

std::string ConfigSection::colour(std::string_view key, std::string_view fallback) {
  std::string v = string(key, fallback);
  require_text(where(key), name(key), v, TextKind::kColour);
  return v;
}

std::vector<std::filesystem::path> Config::input_files() const {
  std::vector<std::filesystem::path> out;
  for (const auto& p : layers_) out.push_back(p);
  if (!file_.empty()) out.push_back(file_);
  for (const auto& p : inputs_) {
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  }
  return out;
}

void Config::keep_only_tables(std::string_view section, const std::vector<std::string>& names, std::string_view flag) {
  toml::table* t = impl_->doc[section].as_table();
  if (t == nullptr) throw ConfigError(fmt::format("{}: this configuration has no [{}]", flag, section));
  std::vector<std::string> present;
  for (auto&& [k, v] : *t) {
    if (v.is_table()) present.emplace_back(k.str());
  }
  for (const std::string& n : names) {
    if (std::find(present.begin(), present.end(), n) != present.end()) continue;
    const std::string near = closest_name(n, present);
    throw ConfigError(fmt::format("{}: no [{}] table named \"{}\"; they are: {}{}", flag, section, printable(n),
                                  fmt::join(present, ", "),
                                  near.empty() ? std::string() : fmt::format("; did you mean \"{}\"?", near)));
  }
  toml::table* in_file = impl_->file_doc[section].as_table();
  for (const std::string& k : present) {
    if (std::find(names.begin(), names.end(), k) != names.end()) continue;
    t->erase(k);
    if (in_file != nullptr) in_file->erase(k);
    dropped_[std::string(section)].push_back(k);
  }
}

std::vector<std::string> Config::dropped_tables(std::string_view section) const {
  const auto it = dropped_.find(section);
  return it == dropped_.end() ? std::vector<std::string>{} : it->second;
}

namespace {
// The TOML value of a JSON value of the resolved configuration (objects are tables, arrays of
// objects arrays of tables; integers stay integers).
void put_toml(toml::table& into, const std::string& key, const nlohmann::json& v);
toml::array toml_array(const nlohmann::json& a) {
  toml::array out;
  for (const nlohmann::json& e : a) {
    if (e.is_object()) {
      toml::table t;
      for (const auto& [k, x] : e.items()) put_toml(t, k, x);
      out.push_back(std::move(t));
    } else if (e.is_array()) {
      out.push_back(toml_array(e));
    } else if (e.is_boolean()) {
      out.push_back(e.get<bool>());
    } else if (e.is_number_integer()) {
      out.push_back(e.get<std::int64_t>());
    } else if (e.is_number()) {
      out.push_back(e.get<double>());
    } else if (e.is_string()) {
      out.push_back(e.get<std::string>());
    }
  }
  return out;
}
void put_toml(toml::table& into, const std::string& key, const nlohmann::json& v) {
  if (v.is_object()) {
    toml::table t;
    for (const auto& [k, x] : v.items()) put_toml(t, k, x);
    into.insert_or_assign(key, std::move(t));
  } else if (v.is_array()) {
    into.insert_or_assign(key, toml_array(v));
  } else if (v.is_boolean()) {
    into.insert_or_assign(key, v.get<bool>());
  } else if (v.is_number_integer()) {
    into.insert_or_assign(key, v.get<std::int64_t>());
  } else if (v.is_number()) {
    into.insert_or_assign(key, v.get<double>());
  } else if (v.is_string()) {
    into.insert_or_assign(key, v.get<std::string>());
  }
}

// toml++'s printer (the shared library Debian ships, built without floating-point to_chars) writes
// every float with 17 significant digits: decay = 0.90000000000000002. This rewrites each float value
// of its output in the shortest form that reads back to the same double (fmt's, e.g. 0.9, 1e-06),
// with ".0" where it would read as an integer. Only values are touched: a token after '=' or, in a
// value's array, after '[' or ','; never a key, a table header or anything inside a string.
std::string shortest_floats(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char last = '\n';       // the last character outside strings and blanks (a newline outside values)
  std::vector<char> open;  // the value containers open: '[' arrays, '{' inline tables
  const auto in_array = [&] { return !open.empty() && open.back() == '['; };
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (ch == '"' || ch == '\'') {  // a string, copied as it is (basic strings with their escapes)
      const bool triple = text.substr(i, 3) == std::string(3, ch);
      const std::size_t quotes = triple ? 3 : 1;
      std::size_t j = i + quotes;
      while (j < text.size()) {
        if (ch == '"' && text[j] == '\\') {
          j += 2;
          continue;
        }
        if (text.substr(j, quotes) == std::string(quotes, ch)) break;
        ++j;
      }
      j = std::min(text.size(), j + quotes);
      out.append(text.substr(i, j - i));
      last = ch;
      i = j;
      continue;
    }
    // A value starts after '=' (a key's, also in an inline table) or, in an array, after '[' or ','
    // (in an inline table a ',' is followed by a key).
    const bool value_start = last == '=' || (in_array() && (last == '[' || last == ','));
    if (value_start && (std::isdigit(static_cast<unsigned char>(ch)) != 0 || ch == '-' || ch == '+')) {
      std::size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) != 0 || text[j] == '.' ||
                                 text[j] == '-' || text[j] == '+' || text[j] == '_' || text[j] == ':')) {
        ++j;
      }
      const std::string_view token = text.substr(i, j - i);
      const bool is_float = token.find_first_of(".eE") != std::string_view::npos &&
                            token.find_first_of("_xobnaiT:Z") == std::string_view::npos;
      double v = 0.0;
      const char* first = token.data() + (token.front() == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(first, token.data() + token.size(), v);
      if (is_float && ec == std::errc() && end == token.data() + token.size() && std::isfinite(v)) {
        std::string shortest = fmt::format("{}", v);
        if (shortest.find_first_of(".e") == std::string::npos) shortest += ".0";
        out += shortest;
      } else {
        out.append(token);
      }
      last = token.back();
      i = j;
      continue;
    }
    if (ch == '[' && (last == '=' || (in_array() && (last == '[' || last == ',')))) {
      open.push_back('[');  // a value array (not a table header)
    } else if (ch == '{') {
      open.push_back('{');
    } else if ((ch == ']' && in_array()) || (ch == '}' && !open.empty() && open.back() == '{')) {
      open.pop_back();
    }
    out += ch;
    const bool blank = ch == ' ' || ch == '\t' || ch == '\r' || (ch == '\n' && !open.empty());
    if (!blank) last = ch;
    ++i;
  }
  return out;
}
}  // namespace

std::string Config::resolved_toml() const {
  toml::table t;
  for (const auto& [k, v] : resolved_.items()) put_toml(t, k, v);
  std::ostringstream out;
  out << t << '\n';
  return shortest_floats(out.str());
}

}  // namespace soc
