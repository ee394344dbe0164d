#pragma once
// Tidy CSV: a header row, then one row per observation. Numbers are written in
// their shortest round-trip form, so the same values always give the same bytes.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace soc {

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
      return escape(std::string_view(v));
    } else {
      return fmt::format("{}", v);
    }
  }
  static std::string escape(std::string_view s);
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
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace soc
