#pragma once
// The sweep's SQLite store (internal to src/sweep): one file, one writer, one transaction per cell.
// The schema is in docs/sweep.md.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace soc::sweep {

/// A CSV table of a finished cell, as it goes into the store.
struct CellTable {
  std::string name;  ///< the store's table: runs, summary, claims, epochs
  std::string csv;   ///< the CSV text the experiment wrote
};

struct CellResult {
  std::size_t cell = 0;
  std::vector<CellTable> tables;
  double steps = 0.0;  ///< agent steps (for the progress line)
};

/// The raw C API, wrapped for errors: every failure throws std::runtime_error naming the store.
class Store {
 public:
  explicit Store(const std::filesystem::path& file);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  void exec(const std::string& sql);
  /// The rows of a query, each a vector of cells as JSON (null, integer, real, text).
  std::vector<std::vector<nlohmann::json>> query(const std::string& sql,
                                                  const std::vector<nlohmann::json>& params = {});
  /// Runs `sql` with `params` bound (?1, ?2, ...).
  void run(const std::string& sql, const std::vector<nlohmann::json>& params);
  [[nodiscard]] bool has_table(const std::string& name);
  /// The names of a table's columns, in order.
  std::vector<std::string> columns(const std::string& table);
  /// Inserts a finished cell's tables and marks it done, in one transaction.
  void commit_cell(const CellResult& result);
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  void insert_csv(std::size_t cell, const CellTable& table);
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
};

/// Query parameters, one per argument (a braced list of JSON values can turn into one JSON array).
template <class... Ts>
std::vector<nlohmann::json> params(const Ts&... values) {
  std::vector<nlohmann::json> out;
  (out.push_back(nlohmann::json(values)), ...);
  return out;
}

/// An SQL identifier, double-quoted ("agents.frustration.leak").
std::string quoted(const std::string& name);
/// A CSV cell as it is stored: NULL when empty, an integer or a real when it reads as one, else text.
nlohmann::json stored_value(const std::string& cell);

}  // namespace soc::sweep
