#pragma once
// The strings a user chooses that reach file names and figures: names of agents,
// groups, mazes and responses, display labels, and colours. Each has a pattern,
// checked where the string is read (a configuration, a --set, a manifest or a CSV
// that `soc plot` reads), so a name is data and never becomes a path or a command:
//
//   name    1-48 characters: letters, digits and _ . + -, starting with a letter or digit
//           ("annealed-0.05", "frustration+pe", "nine_months"); no '/', no space, no quote
//   label   1-80 characters, none of them a control character (no newline, tab or NUL)
//   colour  "#rrggbb", "#aarrggbb", or a colour name of lower-case letters, digits and '-'
//           ("dark-red"), at most 32 characters
//
// Strings that reach a gnuplot script also go through gnuplot_quote (io/plot.hpp),
// which cannot be escaped: the patterns give clear errors, the quoting is the guarantee.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace soc {

enum class TextKind { kName, kLabel, kColour };

/// The rule of a kind, as the error messages and the docs state it.
std::string_view text_rule(TextKind kind) noexcept;
/// True when `text` follows the rule of `kind`.
bool is_valid_text(std::string_view text, TextKind kind) noexcept;
/// `text` for an error message: printable ASCII as it is, everything else as \xNN,
/// and cut after 60 characters.
std::string printable(std::string_view text);
/// Throws soc::ConfigError "<where>: <what> "<text>" is not allowed: <rule>" when
/// `text` does not follow the rule of `kind`.
void require_text(std::string_view where, std::string_view what, std::string_view text, TextKind kind);

/// Levenshtein distance (insertions, deletions, substitutions) between two strings.
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The candidate nearest to `word` for a "did you mean" hint: the first at the smallest edit
/// distance, if that is at most max(2, its length / 3); empty otherwise.
std::string closest_name(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace soc
