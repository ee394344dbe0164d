// Fuzzes the CSV reader of `soc plot`, parse_csv, and its agreement with the writer's quoting
// (csv_escape, what CsvWriter writes a cell with), both ways:
//  - the input as CSV text: an accepted table is rectangular, finds each of its columns by name,
//    and reads back the same after being written out again;
//  - the input as cell contents (any bytes, newlines, quotes and commas included): written out,
//    they read back as the same table. Before parse_csv, the reader split records at every
//    newline, so a cell holding one, which the writer quotes, did not survive this.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.hpp"
#include "soc/io/csv.hpp"

namespace {

std::string to_csv(const soc::CsvTable& table) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      out += (i ? "," : "") + soc::csv_escape(cells[i]);
    }
    // A lone empty cell would be a blank line, which the reader skips; CsvWriter never writes a
    // one-column table, so only this round trip needs it spelled as "".
    if (cells.size() == 1 && cells[0].empty()) out = "\"\"";
    return out + '\n';
  };
  std::string text = line(table.header);
  for (const auto& row : table.rows) text += line(row);
  return text;
}

void same_after_writing(const soc::CsvTable& table, const char* property) {
  soc::CsvTable again;
  try {
    again = soc::parse_csv(to_csv(table), "fuzz.csv (written)");
  } catch (const soc::ConfigError&) {
    soc::fuzz::violated(property);
  }
  if (again.header != table.header || again.rows != table.rows) soc::fuzz::violated(property);
}

/// The input as a table: the first byte sets the width (1 to 4 columns), the rest is split into
/// cells at NUL bytes, the first row being the header; the last row is padded with empty cells.
soc::CsvTable cells_of(std::string_view text) {
  soc::CsvTable t;
  if (text.empty()) return t;
  const std::size_t width = 1 + static_cast<unsigned char>(text[0]) % 4;
  std::vector<std::string> cells;
  std::size_t begin = 1;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\0', begin), text.size());
    cells.emplace_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  while (cells.size() % width != 0) cells.emplace_back();
  t.header.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(width));
  for (std::size_t r = width; r < cells.size(); r += width) {
    t.rows.emplace_back(cells.begin() + static_cast<std::ptrdiff_t>(r),
                        cells.begin() + static_cast<std::ptrdiff_t>(r + width));
  }
  return t;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = soc::fuzz::as_text(data, size);
  soc::fuzz::only_config_errors([&] {
    const soc::CsvTable table = soc::parse_csv(text, "fuzz.csv");
    for (const auto& row : table.rows) {
      if (row.size() != table.header.size())
        soc::fuzz::violated("every row has the header's width");
    }
    for (const std::string& name : table.header) {
      if (table.header[table.column(name)] != name) {
        soc::fuzz::violated("column() finds each header cell");
      }
    }
    same_after_writing(table, "a table read from CSV reads the same after being written again");
  });
  if (!text.empty()) {
    soc::fuzz::only_config_errors([&] {
      same_after_writing(cells_of(text), "any cells written as CSV read back as the same table");
    });
  }
  return 0;
}
