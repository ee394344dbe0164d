#include "store.hpp"

#include <sqlite3.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "soc/io/csv.hpp"

namespace soc::sweep {

std::string quoted(const std::string& name) {
  std::string out = "\"";
  for (char c : name) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

nlohmann::json stored_value(const std::string& cell) {
  if (cell.empty()) return nullptr;
  std::int64_t i = 0;
  const auto [ie, iec] = std::from_chars(cell.data(), cell.data() + cell.size(), i);
  if (iec == std::errc() && ie == cell.data() + cell.size()) return i;
  double d = 0.0;
  const auto [de, dec] = std::from_chars(cell.data(), cell.data() + cell.size(), d);
  if (dec == std::errc() && de == cell.data() + cell.size() && std::isfinite(d)) return d;
  return cell;
}

Store::Store(const std::filesystem::path& file) : file_(file) {
  if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(fmt::format("{}: cannot open the store: {}", file.string(), message));
  }
  sqlite3_busy_timeout(db_, 10'000);
  // A crash or power loss between transactions loses no committed cell and leaves no partial one.
  exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;");
}

Store::~Store() { sqlite3_close(db_); }

void Store::exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : "unknown error";
    sqlite3_free(error);
    throw std::runtime_error(fmt::format("{}: {} (in: {})", file_.string(), message, sql.substr(0, 200)));
  }
}

namespace {
struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

void bind_params(sqlite3* db, sqlite3_stmt* s, const std::vector<nlohmann::json>& params, const std::filesystem::path& file) {
  for (std::size_t i = 0; i < params.size(); ++i) {
    const nlohmann::json& p = params[i];
    const int at = static_cast<int>(i + 1);
    int rc = SQLITE_OK;
    if (p.is_null()) {
      rc = sqlite3_bind_null(s, at);
    } else if (p.is_boolean()) {
      rc = sqlite3_bind_int64(s, at, p.get<bool>() ? 1 : 0);
    } else if (p.is_number_integer()) {
      rc = sqlite3_bind_int64(s, at, p.get<std::int64_t>());
    } else if (p.is_number()) {
      rc = sqlite3_bind_double(s, at, p.get<double>());
    } else {
      const std::string text = p.is_string() ? p.get<std::string>() : p.dump();
      rc = sqlite3_bind_text(s, at, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
    }
    if (rc != SQLITE_OK) throw std::runtime_error(fmt::format("{}: {}", file.string(), sqlite3_errmsg(db)));
  }
}
}  // namespace

std::vector<std::vector<nlohmann::json>> Store::query(const std::string& sql, const std::vector<nlohmann::json>& params) {
  Statement st;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) {
    throw std::runtime_error(fmt::format("{}: {} (in: {})", file_.string(), sqlite3_errmsg(db_), sql.substr(0, 200)));
  }
  bind_params(db_, st.s, params, file_);
  std::vector<std::vector<nlohmann::json>> rows;
  while (true) {
    const int rc = sqlite3_step(st.s);
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) throw std::runtime_error(fmt::format("{}: {}", file_.string(), sqlite3_errmsg(db_)));
    std::vector<nlohmann::json> row;
    for (int c = 0; c < sqlite3_column_count(st.s); ++c) {
      switch (sqlite3_column_type(st.s, c)) {
        case SQLITE_NULL: row.emplace_back(nullptr); break;
        case SQLITE_INTEGER: row.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(st.s, c))); break;
        case SQLITE_FLOAT: row.emplace_back(sqlite3_column_double(st.s, c)); break;
        default: row.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(st.s, c))); break;
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void Store::run(const std::string& sql, const std::vector<nlohmann::json>& params) { query(sql, params); }

bool Store::has_table(const std::string& name) {
  return !query("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1", params(name)).empty();
}

std::vector<std::string> Store::columns(const std::string& table) {
  std::vector<std::string> out;
  for (const auto& row : query(fmt::format("PRAGMA table_info({})", quoted(table)))) out.push_back(row[1].get<std::string>());
  return out;
}

void Store::insert_csv(std::size_t cell, const CellTable& table) {
  const CsvTable t = parse_csv(table.csv, table.name);
  // Columns untyped (any value as it is), keyed by (cell, row): the table's bytes do not depend on
  // the order in which cells are committed (threads, resumes or MPI ranks).
  if (!has_table(table.name)) {
    std::string cols = "cell INTEGER NOT NULL REFERENCES cells(cell), row INTEGER NOT NULL";
    for (const std::string& h : t.header) cols += ", " + quoted(h);
    exec(fmt::format("CREATE TABLE {} ({}, PRIMARY KEY (cell, row)) WITHOUT ROWID", quoted(table.name), cols));
  } else {
    const std::vector<std::string> have = columns(table.name);
    const std::vector<std::string> want = [&] {
      std::vector<std::string> w = {"cell", "row"};
      w.insert(w.end(), t.header.begin(), t.header.end());
      return w;
    }();
    if (have != want) {
      throw std::runtime_error(fmt::format("{}: table {} has other columns than this cell's {} (another soc version?)",
                                           file_.string(), table.name, table.name));
    }
  }
  std::string sql = fmt::format("INSERT INTO {} VALUES (?1, ?2", quoted(table.name));
  for (std::size_t c = 0; c < t.header.size(); ++c) sql += fmt::format(", ?{}", c + 3);
  sql += ")";
  Statement st;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) {
    throw std::runtime_error(fmt::format("{}: {}", file_.string(), sqlite3_errmsg(db_)));
  }
  std::vector<nlohmann::json> params(t.header.size() + 2);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    params[0] = static_cast<std::int64_t>(cell);
    params[1] = static_cast<std::int64_t>(r);
    for (std::size_t c = 0; c < t.header.size(); ++c) params[c + 2] = stored_value(t.rows[r][c]);
    bind_params(db_, st.s, params, file_);
    if (sqlite3_step(st.s) != SQLITE_DONE) throw std::runtime_error(fmt::format("{}: {}", file_.string(), sqlite3_errmsg(db_)));
    sqlite3_reset(st.s);
  }
}

void Store::commit_cell(const CellResult& result) {
  exec("BEGIN IMMEDIATE");
  try {
    for (const CellTable& t : result.tables) insert_csv(result.cell, t);
    run("UPDATE cells SET done = 1 WHERE cell = ?1", params(static_cast<std::int64_t>(result.cell)));
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace soc::sweep
