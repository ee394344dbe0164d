#pragma once
// The sweep's SQLite store (internal to src/sweep): one file, one writer, one transaction per cell.
// The schema is in docs/sweep.md.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soc/io/output_dir.hpp"
#include "soc/sweep/sweep.hpp"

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

/// What a store's opener is for.
enum class StoreMode {
  kRead,   ///< read-only (immutable where the folder cannot be written): nothing is ever changed
  kWrite,  ///< the one writer: holds the store's lock (STORE.lock) as long as it is open
};

/// A soc sweep store: an SQLite file soc can prove is its own. The raw C API, wrapped for errors:
/// what shows that the file is not a readable soc store (not SQLite, truncated, corrupted, another
/// application's, a format this soc does not read) is soc::ConfigError naming the file; any other
/// failure throws std::runtime_error naming it.
class Store {
 public:
  /// Opens an existing store, checked as inspect_store does (sweep.hpp). kWrite first takes the lock:
  /// a second writer is soc::ConfigError "store in use by pid N" at once.
  Store(const std::filesystem::path& file, StoreMode mode);
  /// The writer's opener: the existing store (checked), or, where no file exists, a new one made
  /// whole under a private name (the application id, meta and cells from `meta` and `cells_sql`)
  /// and linked into place only if still nothing is there. Never through a symbolic link.
  static std::unique_ptr<Store> create_or_open(const std::filesystem::path& file,
                                               const std::vector<std::pair<std::string, std::string>>& meta,
                                               const std::string& cells_sql);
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
  /// What the store says of itself (checked when it was opened).
  [[nodiscard]] const StoreInfo& info() const noexcept { return info_; }

 private:
  Store() = default;
  void open_db(const std::filesystem::path& file, StoreMode mode);
  void check();
  void check_store();
  void harden();
  void take_lock();
  void release() noexcept;
  [[noreturn]] void fail(int rc, const std::string& context);
  void insert_csv(std::size_t cell, const CellTable& table);
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
  StoreInfo info_;
  int lock_fd_ = -1;
  std::unique_ptr<RemovedOnSignals> signal_guard_;  ///< the scratch folder
  std::filesystem::path lock_file_;
};

/// The private folder beside a store (.NAME.scratch) where its cells are run: only the lock holder's
/// sweep writes there, so what is left there is from a writer that was killed, and the next writer
/// removes it when it takes the lock.
std::filesystem::path scratch_of(const std::filesystem::path& store);

/// The application id soc writes into a store's header ("soc1"); 0 in stores of soc before it.
inline constexpr std::int32_t kStoreApplicationId = 0x736f6331;
/// The store format this soc reads and writes (meta.format).
inline constexpr int kStoreFormat = 1;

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
