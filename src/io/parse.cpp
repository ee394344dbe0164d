#include "soc/io/parse.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "soc/core/error.hpp"

namespace soc {

namespace {
struct TooDeep {};

int node_depth(const toml::node& n, int depth, int limit) {
  if (depth > limit) return depth;
  int deepest = depth;
  if (const toml::table* t = n.as_table()) {
    for (auto&& [k, v] : *t) deepest = std::max(deepest, node_depth(v, depth + 1, limit));
  } else if (const toml::array* a = n.as_array()) {
    for (const toml::node& e : *a) deepest = std::max(deepest, node_depth(e, depth + 1, limit));
  }
  return deepest;
}
// An upper bound of how deep `text` nests tables and arrays, read before toml++ builds anything:
// toml++ limits nested values (256) but not the parts of dotted keys, makes one table per part,
// and frees tables recursively, so `[a.a.a...]` with 10^5 parts, or inline tables nested under
// long dotted keys, would end the process on its stack. Every part of a dotted key counts one
// level, every array or inline table one more; strings and comments are skipped as TOML reads them
// (a multi-line string may end in up to two extra quotes). Stops past `limit`.
int prescan_depth(std::string_view text, int limit) {
  struct Open {
    char kind;  // '[' an array, '{' an inline table
    int level;  // the level of the keys around it
  };
  std::vector<Open> open;
  int base = 0;         // the level of the current [table] or [[array of tables]]
  int level = 0;        // the level keys are at here
  int value_level = 0;  // the level a value written here is at
  int dots = 0;         // the dots of the key being read
  bool line_start = true;
  int deepest = 0;
  auto note = [&](int d) { deepest = std::max(deepest, d); };
  auto skip_string = [&](std::size_t i) {  // i at the opening quote; returns the index of the last char
    const char q = text[i];
    const std::string_view three = q == '"' ? std::string_view("\"\"\"") : std::string_view("'''");
    std::size_t j = 0;
    if (text.substr(i, 3) == three) {
      j = i + 3;
      while (j < text.size() && text.substr(j, 3) != three) j += (q == '"' && text[j] == '\\') ? 2 : 1;
      j += 3;
      for (int extra = 0; extra < 2 && j < text.size() && text[j] == q; ++extra) ++j;
      return std::min(text.size(), j) - 1;
    }
    j = i + 1;
    while (j < text.size() && text[j] != q && text[j] != '\n') j += (q == '"' && text[j] == '\\') ? 2 : 1;
    return std::min(text.size() - 1, j);
  };
  for (std::size_t i = 0; i < text.size() && deepest <= limit; ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      i = skip_string(i);
      line_start = false;
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '\n') {
      if (open.empty()) {
        line_start = true;
        level = base;
        dots = 0;
      }
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (line_start && open.empty() && c == '[') {
      // A table header: its parts set the level of the keys under it.
      int parts = 1;
      std::size_t j = i + 1;
      while (j < text.size() && text[j] != '\n' && text[j] != ']') {
        if (text[j] == '"' || text[j] == '\'') {
          j = skip_string(j);
        } else if (text[j] == '.') {
          ++parts;
        }
        ++j;
      }
      base = level = parts;
      note(base);
      i = std::min(text.size() - 1, j);
      if (i + 1 < text.size() && text[i + 1] == ']') ++i;
      line_start = false;
      continue;
    }
    line_start = false;
    switch (c) {
      case '.': ++dots; break;
      case '=':
        value_level = level + dots + 1;
        note(value_level);
        dots = 0;
        break;
      case '[':
      case '{':
        open.push_back({c, level});
        level = value_level;
        value_level = level + 1;
        note(value_level);
        dots = 0;
        break;
      case ',':
        if (!open.empty() && open.back().kind == '[') value_level = level + 1;
        dots = 0;
        break;
      case ']':
      case '}':
        if (!open.empty()) {
          level = open.back().level;
          open.pop_back();
          value_level = !open.empty() && open.back().kind == '[' ? level + 1 : level;
        }
        dots = 0;
        break;
      default: break;
    }
  }
  return deepest;
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& what) {
  // The callback sees the depth of every value as it is parsed: the parser itself keeps its own
  // stack, so stopping here comes before any recursion over the result.
  const nlohmann::json::parser_callback_t limit = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth >= kMaxNesting) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const TooDeep&) {
    throw ConfigError(fmt::format("{}: nests deeper than {} levels; soc reads at most {}", what, kMaxNesting, kMaxNesting));
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(fmt::format("{}: not JSON (at byte {})", what, e.byte));
  } catch (const nlohmann::json::exception& e) {
    // A number past a double's range (1e400) is out_of_range, not parse_error.
    throw ConfigError(fmt::format("{}: not JSON soc reads ({})", what, e.what()));
  }
}

int toml_depth(const toml::table& t, int limit) { return node_depth(t, 0, limit); }

toml::table parse_toml(std::string_view text, const std::string& source) {
  if (prescan_depth(text, kMaxNesting) > kMaxNesting) {
    throw ConfigError(fmt::format("{}: nests deeper than {} levels (tables, dotted keys and arrays inside one "
                                  "another); soc reads at most {}", source, kMaxNesting, kMaxNesting));
  }
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    throw ConfigError(line > 0 ? fmt::format("{}:{}: {}", source, line, e.description())
                               : fmt::format("{}: {}", source, e.description()));
  }
  if (toml_depth(doc) > kMaxNesting) {
    throw ConfigError(fmt::format("{}: nests deeper than {} levels (tables and arrays inside one another); soc reads "
                                  "at most {}", source, kMaxNesting, kMaxNesting));
  }
  return doc;
}

}  // namespace soc
