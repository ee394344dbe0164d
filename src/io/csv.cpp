#include "soc/io/csv.hpp"

#include <sstream>
#include <stdexcept>

#include "soc/core/error.hpp"
#include "soc/io/files.hpp"

namespace soc {

namespace {
void write_header(std::ofstream& out, const std::vector<std::string>& header) {
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << csv_escape(header[i]);
  out << '\n';
}
}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& file,
                     std::initializer_list<std::string_view> header)
    : CsvWriter(file, std::vector<std::string>(header.begin(), header.end())) {}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header)
    : file_(file), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  write_header(out_, header);
}

void CsvWriter::close() {
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("{}: write error", file_.string()));
  out_.close();
}

std::string csv_escape(std::string_view cell) {
  if (cell.find_first_of(",\"\n") == std::string_view::npos) return std::string(cell);
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw ConfigError(fmt::format("{}: no column \"{}\"", source, name));
}

// Reads the text as a whole rather than line by line: the writer quotes a cell that holds a
// newline, so a record can span lines, and only the reader that sees the quotes knows where it
// ends.
CsvTable parse_csv(std::string_view text, std::string source) {
  CsvTable t;
  t.source = std::move(source);
  if (text.empty()) throw ConfigError(fmt::format("{}: empty file", t.source));
  std::vector<std::string> record;
  std::string cell;
  bool quoted = false;          // inside a quoted stretch of the current cell
  bool blank = true;            // the record so far is an empty line
  std::size_t line_no = 1;      // the line being read
  std::size_t record_line = 1;  // the line the current record started on
  std::size_t quote_line = 0;   // the line the open quote is on
  bool have_header = false;
  auto end_record = [&] {
    record.push_back(std::move(cell));
    cell.clear();
    if (!have_header) {
      t.header = std::move(record);
      have_header = true;
    } else if (!blank) {  // blank lines between rows are skipped
      if (record.size() != t.header.size()) {
        throw ConfigError(fmt::format("{}:{}: {} cells where the header has {}", t.source,
                                      record_line, record.size(), t.header.size()));
      }
      t.rows.push_back(std::move(record));
    }
    record.clear();
    blank = true;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line_no;
        cell += c;
      }
      continue;
    }
    if (c == '\n') {
      end_record();
      record_line = ++line_no;
      continue;
    }
    blank = false;
    if (c == '"') {
      quoted = true;
      quote_line = line_no;
    } else if (c == ',') {
      record.push_back(std::move(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (quoted) {
    throw ConfigError(fmt::format("{}:{}: a quoted cell is not closed", t.source, quote_line));
  }
  // The last record unless the text ends with its newline.
  if (!blank || !have_header) end_record();
  return t;
}

CsvTable read_csv(const std::filesystem::path& file, std::size_t limit) {
  return parse_csv(read_input_file(file, "the CSV file", limit), file.string());
}

}  // namespace soc
