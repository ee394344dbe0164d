#pragma once
// Tidy CSV: a header row, then one row per observation. Numbers are written in
// their shortest round-trip form, so the same values always give the same bytes.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "soc/io/files.hpp"

namespace soc {

/// One cell as CsvWriter writes it: quoted (inner quotes doubled) when it holds a comma, a quote
/// or a newline, as is otherwise.
std::string csv_escape(std::string_view cell);

class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, std::initializer_list<std::string_view> header);
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header);

  /// Appends one row; each argument is formatted with fmt ("{}").
  template <class... Ts>
  void row(const Ts&... cells) {
    std::size_t i = 0;
    ((out_ << (i++ ? "," : "") << cell(cells)), ...);
    out_ << '\n';
  }
  /// Flushes and checks the stream; throws std::runtime_error on a write error.
  void close();

 private:
  template <class T>
  static std::string cell(const T& v) {
    if constexpr (std::is_convertible_v<T, std::string_view>) {
      return csv_escape(std::string_view(v));
    } else if constexpr (std::is_floating_point_v<T>) {
      // NaN is a result with no value (no run recovered): an empty field. Inputs are
      // bounded so that no result overflows; an infinity here is a bug, not data.
      if (std::isnan(v)) return {};
      if (std::isinf(v)) throw std::logic_error("an infinite value reached a CSV file");
      return fmt::format("{}", v);
    } else {
      return fmt::format("{}", v);
    }
  }
  std::filesystem::path file_;
  std::ofstream out_;
};

/// A CSV file read back: the header and the rows as strings (for `soc plot`).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column; throws soc::ConfigError naming the file when absent.
  [[nodiscard]] std::size_t column(std::string_view name) const;
  std::string source;
};
/// Reads CSV text; `source` names it in errors (soc::ConfigError "source:line: ..."). A quoted cell
/// may hold commas, doubled quotes and newlines; blank lines between rows are skipped.
CsvTable parse_csv(std::string_view text, std::string source);
/// Reads and parses a CSV file of at most `limit` bytes (io/files.hpp; soc.run raises it for the tables
/// a run of its own wrote, a trace among them).
CsvTable read_csv(const std::filesystem::path& file, std::size_t limit = kMaxInputBytes);

}  // namespace soc
