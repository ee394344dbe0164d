#include "soc/io/names.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "soc/core/error.hpp"

namespace soc {

namespace {
bool is_alnum(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); }
bool is_hex(char c) noexcept { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
bool is_control(char c) noexcept {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f;
}

bool valid_name(std::string_view s) noexcept {
  if (s.empty() || s.size() > 48 || !is_alnum(s.front())) return false;
  for (char c : s) {
    if (!is_alnum(c) && c != '_' && c != '.' && c != '+' && c != '-') return false;
  }
  return true;
}

bool valid_label(std::string_view s) noexcept {
  if (s.empty() || s.size() > 80) return false;
  for (char c : s) {
    if (is_control(c)) return false;
  }
  return true;
}

bool valid_colour(std::string_view s) noexcept {
  if (!s.empty() && s.front() == '#') {
    if (s.size() != 7 && s.size() != 9) return false;
    for (char c : s.substr(1)) {
      if (!is_hex(c)) return false;
    }
    return true;
  }
  if (s.empty() || s.size() > 32 || !(s.front() >= 'a' && s.front() <= 'z')) return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  }
  return true;
}
}  // namespace

std::string_view text_rule(TextKind kind) noexcept {
  switch (kind) {
    case TextKind::kName:
      return "a name has 1 to 48 characters, letters, digits and _ . + -, and starts with a letter or digit";
    case TextKind::kLabel: return "a label has 1 to 80 characters and no control character (newline, tab, NUL)";
    case TextKind::kColour:
      return "a colour is \"#rrggbb\", \"#aarrggbb\" or a name of lower-case letters, digits and '-' (at most 32)";
  }
  return "";
}

bool is_valid_text(std::string_view text, TextKind kind) noexcept {
  switch (kind) {
    case TextKind::kName: return valid_name(text);
    case TextKind::kLabel: return valid_label(text);
    case TextKind::kColour: return valid_colour(text);
  }
  return false;
}

std::string printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == 60) return out + "...";
    const auto u = static_cast<unsigned char>(text[i]);
    if (u < 0x20 || u >= 0x7f || u == '\\') {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += text[i];
    }
  }
  return out;
}

void require_text(std::string_view where, std::string_view what, std::string_view text, TextKind kind) {
  if (is_valid_text(text, kind)) return;
  throw ConfigError(fmt::format("{}: {} \"{}\" is not allowed: {}", where, what, printable(text), text_rule(kind)));
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string closest_name(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best_name;
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best && d <= std::max<std::size_t>(2, c.size() / 3)) {
      best = d;
      best_name = c;
    }
  }
  return best_name;
}

}  // namespace soc
