#pragma once
// The one way soc parses JSON and TOML it did not just write itself (a manifest, a store's meta, a
// configuration, a sweep file, a --set): with a nesting limit. Both parsers recurse (nlohmann::json
// copies and compares nested values recursively; toml++ merges, prints and visits tables the same
// way), so a 400 KB file of brackets would otherwise end the process on its stack. soc's own files
// nest at most 4 deep; 64 leaves room for any hand-written one.
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

namespace soc {

/// The deepest nesting soc reads in JSON or TOML: arrays and tables (inline or not, dotted keys
/// included) inside one another.
inline constexpr int kMaxNesting = 64;

/// `text` as JSON. soc::ConfigError naming `what` (e.g. "out/manifest.json") when it is not JSON or
/// nests deeper than kMaxNesting; the depth is checked while parsing, before anything deep is built.
nlohmann::json parse_json(std::string_view text, const std::string& what);

/// `text` as TOML, `source` naming it in errors (file:line). soc::ConfigError when it is not TOML or
/// nests deeper than kMaxNesting (toml++ itself stops arrays at 256; tables are checked here).
toml::table parse_toml(std::string_view text, const std::string& source);

/// How deep `t` nests (a table of values only: 1); stops counting past `limit`.
int toml_depth(const toml::table& t, int limit = kMaxNesting);

}  // namespace soc
