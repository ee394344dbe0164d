#include "soc/io/parse.hpp"

#include <algorithm>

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
// The most dots in one dotted key of `text` (an over-count: every stretch between TOML's separators
// outside strings and comments). toml++ makes one table per part of a dotted key and frees them
// recursively, so `[a.a.a...]` with 10^5 parts ends the process on its stack: this runs first.
int longest_dotted(std::string_view text) {
  int longest = 0, dots = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string_view(c == '"' ? "\"\"\"" : "'''");
      const std::string_view close = multi ? text.substr(i, 3) : text.substr(i, 1);
      std::size_t j = i + close.size();
      while (j < text.size() && text.substr(j, close.size()) != close) j += (c == '"' && text[j] == '\\') ? 2 : 1;
      i = std::min(text.size(), j + close.size()) - 1;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      dots = 0;
    } else if (c == '.') {
      longest = std::max(longest, ++dots);
    } else if (c == '=' || c == '[' || c == ']' || c == '{' || c == '}' || c == ',' || c == '\n') {
      dots = 0;
    }
  }
  return longest;
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& what) {
  // The callback sees the depth of every value as it is parsed: the parser itself keeps its own
  // stack, so stopping here comes before any recursion over the result.
  const nlohmann::json::parser_callback_t limit = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxNesting) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const TooDeep&) {
    throw ConfigError(fmt::format("{}: nests deeper than {} levels; soc reads at most {}", what, kMaxNesting, kMaxNesting));
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(fmt::format("{}: not JSON (at byte {})", what, e.byte));
  }
}

int toml_depth(const toml::table& t, int limit) { return node_depth(t, 0, limit); }

toml::table parse_toml(std::string_view text, const std::string& source) {
  if (longest_dotted(text) >= kMaxNesting) {
    throw ConfigError(fmt::format("{}: a dotted key has {} or more parts; soc reads at most {} levels", source,
                                  kMaxNesting, kMaxNesting));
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
