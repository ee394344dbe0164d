// Fuzzes the CSV reader of `soc plot`, parse_csv. An accepted table must be rectangular, find each
// of its columns by name, and read back the same from the text the writer's quoting rule makes of
// it: the reader and CsvWriter agree on every table the reader can produce.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.hpp"
#include "soc/io/csv.hpp"

namespace {

std::string to_csv(const soc::CsvTable& table) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i)
      out += (i ? "," : "") + soc::csv_escape(cells[i]);
    // A lone empty cell would be a blank line, which the reader skips; CsvWriter never writes a
    // one-column table, so only this round trip needs it spelled as "".
    if (cells.size() == 1 && cells[0].empty()) out = "\"\"";
    return out + '\n';
  };
  std::string text = line(table.header);
  for (const auto& row : table.rows) text += line(row);
  return text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  soc::fuzz::only_config_errors([&] {
    const soc::CsvTable table = soc::parse_csv(soc::fuzz::as_text(data, size), "fuzz.csv");
    for (const auto& row : table.rows) {
      if (row.size() != table.header.size())
        soc::fuzz::violated("every row has the header's width");
    }
    for (const std::string& name : table.header) {
      if (table.header[table.column(name)] != name)
        soc::fuzz::violated("column() finds each header cell");
    }
    soc::CsvTable again;
    try {
      again = soc::parse_csv(to_csv(table), "fuzz.csv (written back)");
    } catch (const soc::ConfigError&) {
      soc::fuzz::violated("a table written back with the writer's quoting reads again");
    }
    if (again.header != table.header || again.rows != table.rows) {
      soc::fuzz::violated("a table written back with the writer's quoting reads the same");
    }
  });
  return 0;
}
