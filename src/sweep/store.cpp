#include "store.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "soc/core/error.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/names.hpp"
#include "soc/io/parse.hpp"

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

namespace fs = std::filesystem;

namespace {

// A file: URI for SQLite: the absolute path with every byte but the unreserved ones and '/'
// percent-encoded, so that '#', '?', '%' or a space in a name stay part of the name.
std::string file_uri(const fs::path& file, bool immutable) {
  std::string out = "file:";
  for (unsigned char c : fs::absolute(file).string()) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' ||
                       c == '-' || c == '_' || c == '.' || c == '~';
    out += plain ? std::string(1, static_cast<char>(c)) : fmt::format("%{:02X}", c);
  }
  return out + (immutable ? "?mode=ro&immutable=1" : "?mode=ro");
}

std::string text_of(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : std::string(); }

// The pid written in a lock file, or "?".
std::string lock_owner(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? "?" : pid;
}

fs::path sibling(const fs::path& file, const std::string& suffix, const std::string& prefix = "") {
  return file.parent_path() / (prefix + file.filename().string() + suffix);
}

// Refuses what a store may not be: for writing, a symbolic link (the store would be another file
// than the one named, and its lock beside another name); for either, a folder, a FIFO, a device.
void check_kind(const fs::path& file, bool must_exist, StoreMode mode) {
  std::error_code ec;
  const fs::file_status st = mode == StoreMode::kWrite ? fs::symlink_status(file, ec) : fs::status(file, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    throw ConfigError(fmt::format("{}: cannot be read: {}", file.string(), ec.message()));
  }
  if (fs::is_symlink(st)) {
    throw ConfigError(fmt::format("{}: is a symbolic link; soc writes a store only by its own name, never through "
                                  "a link", file.string()));
  }
  if (!fs::exists(st)) {
    if (must_exist) throw ConfigError(fmt::format("{}: no such store", file.string()));
    return;
  }
  if (!fs::is_regular_file(st)) throw ConfigError(fmt::format("{}: not a soc sweep store (not a regular file)", file.string()));
}

// The tables a soc store may hold.
bool known_table(const std::string& name) {
  for (const char* t : {"meta", "cells", "runs", "summary", "claims", "epochs"}) {
    if (name == t) return true;
  }
  return false;
}

}  // namespace

fs::path scratch_of(const fs::path& store) { return sibling(store, ".scratch", "."); }

void Store::fail(int rc, const std::string& context) {
  const int primary = rc & 0xff;
  const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
  // What shows the file is not a store soc can read, as opposed to a failure of the machine.
  switch (primary) {
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
    case SQLITE_FORMAT:
      throw ConfigError(fmt::format("{}: not a readable soc sweep store ({}{})", file_.string(), message, context));
    case SQLITE_CANTOPEN:
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_AUTH:
      throw ConfigError(fmt::format("{}: {}{}", file_.string(), message, context));
    default:
      throw std::runtime_error(fmt::format("{}: {}{}", file_.string(), message, context));
  }
}

void Store::open_db(const fs::path& file, StoreMode mode) {
  file_ = file;
  // Read as immutable (SQLite then makes no -shm or -wal file and takes no lock) only where the
  // folder cannot be written, so nothing can change the store while it is read; elsewhere as a
  // reader beside any writer. A writer leaves its store in DELETE mode when it ends (release()),
  // so reading a finished store makes nothing beside it either.
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const bool immutable = ::access(dir.c_str(), W_OK) != 0;
  info_.uri = file_uri(file, immutable);
  // A writer proves the file is a store on a read-only connection first: a connection that can
  // write would checkpoint a user's WAL database, or roll back its hot journal, before refusing it.
  int rc = sqlite3_open_v2(info_.uri.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  if (rc != SQLITE_OK) {
    if (db_ == nullptr) throw std::runtime_error(fmt::format("{}: cannot open the store: out of memory", file.string()));
    fail(rc, "");
  }
  harden();
  check();
  if (mode == StoreMode::kRead) return;
  sqlite3_close(db_);
  db_ = nullptr;
  // By its absolute name: this SQLite reads a name that starts with "file:" as a URI.
  rc = sqlite3_open_v2(fs::absolute(file).c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOFOLLOW, nullptr);
  if (rc != SQLITE_OK) {
    if (db_ == nullptr) throw std::runtime_error(fmt::format("{}: cannot open the store: out of memory", file.string()));
    fail(rc, "");
  }
  harden();
  check();
  // A crash or power loss between transactions loses no committed cell and leaves no partial one.
  exec("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;");
  if (query("PRAGMA application_id").at(0).at(0) == 0) exec(fmt::format("PRAGMA application_id = {}", kStoreApplicationId));
}

void Store::harden() {
  // A store is data: its schema runs no SQL function of a hostile file's choosing, and nothing can
  // write to the schema or to the file's header through SQL.
  sqlite3_busy_timeout(db_, 10'000);
  sqlite3_db_config(db_, SQLITE_DBCONFIG_TRUSTED_SCHEMA, 0, nullptr);
  sqlite3_db_config(db_, SQLITE_DBCONFIG_DEFENSIVE, 1, nullptr);
  sqlite3_db_config(db_, SQLITE_DBCONFIG_ENABLE_LOAD_EXTENSION, 0, nullptr);
}

void Store::check() {
  // Until it is proved a store, any failure to read the file is the file's: exit 2, naming it.
  try {
    check_store();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(fmt::format("{}: not a readable soc sweep store ({})", file_.string(), e.what()));
  }
}

void Store::check_store() {
  const std::string not_soc = fmt::format("{}: not a soc sweep store", file_.string());
  {
    std::ifstream in(file_, std::ios::binary);
    char magic[16] = {};
    in.read(magic, sizeof magic);
    if (in.gcount() == 0) throw ConfigError(not_soc + " (an empty file; soc makes a new store only where no file is)");
    if (std::string(magic, sizeof magic) != std::string("SQLite format 3\0", 16)) throw ConfigError(not_soc + " (not an SQLite file)");
  }
  const std::int64_t app = query("PRAGMA application_id").at(0).at(0).get<std::int64_t>();
  if (app != 0 && app != kStoreApplicationId) {
    throw ConfigError(fmt::format("{} (an SQLite database of another application: application id {:#x})", not_soc, app));
  }
  const auto integrity = query("PRAGMA quick_check(1)");
  if (integrity.empty() || text_of(integrity[0][0]) != "ok") {
    throw ConfigError(fmt::format("{}: the store is damaged (SQLite's quick_check: {})", file_.string(),
                                  integrity.empty() ? std::string("no answer") : printable(text_of(integrity[0][0]))));
  }
  if (!has_table("meta") || !has_table("cells")) throw ConfigError(not_soc + " (no meta and cells tables)");
  // Only soc's tables and SQLite's own indexes of them: no trigger, view or other table, which the
  // writer's statements would otherwise run or read.
  for (const auto& row : query("SELECT type, name FROM sqlite_master")) {
    const std::string type = text_of(row[0]), name = text_of(row[1]);
    const bool ok = (type == "table" && known_table(name)) || (type == "index" && name.rfind("sqlite_autoindex_", 0) == 0);
    if (!ok) throw ConfigError(fmt::format("{} (it holds the {} {}, which soc never makes)", not_soc, printable(type), printable(name)));
  }
  std::map<std::string, std::string> meta;
  for (const auto& row : query("SELECT key, value FROM meta")) {
    if (!row[0].is_string() || !row[1].is_string()) throw ConfigError(not_soc + " (meta holds a value that is not text)");
    meta[row[0].get<std::string>()] = row[1].get<std::string>();
  }
  for (const char* key : {"format", "experiment", "axes"}) {
    if (meta.count(key) == 0) throw ConfigError(fmt::format("{} (meta has no {})", not_soc, key));
  }
  if (meta["format"] != std::to_string(kStoreFormat)) {
    throw ConfigError(fmt::format("{}: a store of format {}; this soc reads format {}", file_.string(),
                                  printable(meta["format"]), kStoreFormat));
  }
  info_.format = kStoreFormat;
  info_.experiment = meta["experiment"];
  try {
    find_experiment(info_.experiment);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{} (meta: {})", not_soc, e.what()));
  }
  const nlohmann::json axes = parse_json(meta["axes"], file_.string() + ": meta axes");
  if (!axes.is_array()) throw ConfigError(not_soc + " (meta axes is not an array of keys)");
  info_.axes.clear();
  for (const auto& a : axes) {
    if (!a.is_string() || a.get<std::string>().empty()) throw ConfigError(not_soc + " (meta axes is not an array of keys)");
    info_.axes.push_back(a.get<std::string>());
  }
  std::vector<std::string> want = {"cell"};
  want.insert(want.end(), info_.axes.begin(), info_.axes.end());
  for (const char* c : {"identity", "config", "hash", "done"}) want.emplace_back(c);
  if (columns("cells") != want) {
    throw ConfigError(fmt::format("{} (the cells table's columns are not cell, the axes of meta, identity, config, "
                                  "hash, done)", not_soc));
  }
  const auto bad = query(
      "SELECT cell FROM cells WHERE typeof(cell) != 'integer' OR typeof(identity) != 'text' OR typeof(config) != 'text' "
      "OR typeof(hash) != 'text' OR typeof(done) != 'integer' OR done NOT IN (0, 1) OR cell < 0 OR cell > 1000000000 "
      "LIMIT 1");
  if (!bad.empty()) throw ConfigError(not_soc + " (a row of the cells table has values of the wrong type)");
  const auto counts = query("SELECT count(*), COALESCE(sum(done), 0) FROM cells");
  info_.cells = counts.at(0).at(0).get<std::int64_t>();
  info_.done = counts.at(0).at(1).get<std::int64_t>();
  info_.tables.clear();
  for (const auto& row : query("SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name")) {
    info_.tables.push_back(text_of(row[0]));
  }
}

Store::Store(const fs::path& file, StoreMode mode) {
  file_ = file;
  check_kind(file, true, mode);
  if (mode == StoreMode::kWrite) take_lock();
  try {
    open_db(file, mode);
  } catch (...) {
    release();
    throw;
  }
}

void Store::take_lock() {
  lock_file_ = sibling(file_, ".lock");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_file_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) {
      const int e = errno;
      if (e != EACCES && e != EROFS && e != ELOOP && e != EPERM && e != ENOENT && e != ENOTDIR) {
        throw std::runtime_error(fmt::format("{}: cannot make the store's lock file {}: {}", file_.string(),
                                             lock_file_.string(), std::strerror(e)));
      }
      throw ConfigError(fmt::format("{}: cannot make the store's lock file {}: {}", file_.string(), lock_file_.string(),
                                    std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string pid = lock_owner(fd);
      ::close(fd);
      if (e == EWOULDBLOCK) {
        throw ConfigError(fmt::format("{}: store in use by pid {} (another soc sweep is writing it); wait for it to "
                                      "finish, or give another --store", file_.string(), pid));
      }
      throw std::runtime_error(fmt::format("{}: cannot lock {}: {}", file_.string(), lock_file_.string(), std::strerror(e)));
    }
    // The file locked must still be the one of that name: a writer that finished removes its lock
    // file, and one that had opened it just before would otherwise hold a lock nobody else sees.
    struct stat held {}, named {};
    if (::fstat(fd, &held) == 0 && ::stat(lock_file_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string pid = fmt::format("{}\n", ::getpid());
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        ::close(fd);
        throw std::runtime_error(fmt::format("{}: cannot write {}", file_.string(), lock_file_.string()));
      }
      lock_fd_ = fd;
      // What a killed writer left under a private name beside the store.
      const std::string fresh_prefix = "." + file_.filename().string() + ".new-";
      const fs::path dir = file_.parent_path().empty() ? fs::path(".") : file_.parent_path();
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.path().filename().string().rfind(fresh_prefix, 0) == 0) fs::remove(e.path(), ec);
      }
      // On SIGINT, SIGTERM or SIGHUP the scratch folder goes too. The lock file stays until the
      // process has ended: the lock is released only then, and a file nobody holds is harmless.
      signal_guard_ = std::make_unique<RemovedOnSignals>(scratch_of(file_));
      // What a writer killed before it finished left beside the store: only a lock holder writes there.
      fs::remove_all(scratch_of(file_), ec);
      return;
    }
    ::close(fd);
  }
  throw std::runtime_error(fmt::format("{}: cannot lock {}", file_.string(), lock_file_.string()));
}

void Store::release() noexcept {
  if (db_ != nullptr && lock_fd_ >= 0) {
    // Back to one file: a reader of the finished store then makes no -wal or -shm beside it. (With
    // a reader still at work this fails and the store stays in WAL mode, which is as good.)
    sqlite3_exec(db_, "PRAGMA journal_mode = DELETE", nullptr, nullptr, nullptr);
  }
  if (db_ != nullptr) sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) {
    std::error_code ec;
    fs::remove_all(scratch_of(file_), ec);
    ::unlink(lock_file_.c_str());
    signal_guard_.reset();
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
}

std::unique_ptr<Store> Store::create_or_open(const fs::path& file,
                                             const std::vector<std::pair<std::string, std::string>>& meta,
                                             const std::string& cells_sql) {
  std::unique_ptr<Store> s(new Store());
  s->file_ = file;
  check_kind(file, false, StoreMode::kWrite);
  s->take_lock();
  try {
    check_kind(file, false, StoreMode::kWrite);
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) {
      // Made whole under a private name, then linked into place: the store appears complete or not
      // at all, and link() never replaces a file that appeared meanwhile.
      const fs::path fresh = sibling(file, fmt::format(".new-{}", ::getpid()), ".");
      {
        // Made by this process alone (O_EXCL, no link followed), then opened by its absolute name.
        const int fd = ::open(fresh.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd < 0) {
          throw std::runtime_error(fmt::format("{}: cannot make {}: {}", file.string(), fresh.string(), std::strerror(errno)));
        }
        ::close(fd);
        sqlite3* db = nullptr;
        const int rc = sqlite3_open_v2(fs::absolute(fresh).c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOFOLLOW, nullptr);
        s->db_ = db;
        s->file_ = fresh;
        if (rc != SQLITE_OK) s->fail(rc, " (making a new store)");
        s->harden();
        s->exec(fmt::format("PRAGMA application_id = {}; PRAGMA journal_mode = DELETE;", kStoreApplicationId));
        s->exec("BEGIN IMMEDIATE");
        s->exec("CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL) WITHOUT ROWID");
        for (const auto& [k, v] : meta) s->run("INSERT INTO meta VALUES (?1, ?2)", params(k, v));
        s->exec(cells_sql);
        s->exec("COMMIT");
        sqlite3_close(s->db_);
        s->db_ = nullptr;
        s->file_ = file;
      }
      if (::link(fresh.c_str(), file.c_str()) != 0) {
        const int e = errno;
        fs::remove(fresh, ec);
        if (e == EEXIST) throw ConfigError(fmt::format("{}: a file appeared there while soc made the store; left as it is", file.string()));
        throw std::runtime_error(fmt::format("{}: cannot make the store: {}", file.string(), std::strerror(e)));
      }
      fs::remove(fresh, ec);
    }
    s->open_db(file, StoreMode::kWrite);
  } catch (...) {
    const fs::path fresh = sibling(file, fmt::format(".new-{}", ::getpid()), ".");
    std::error_code ec;
    if (s->db_ != nullptr) sqlite3_close(s->db_);
    s->db_ = nullptr;
    fs::remove(fresh, ec);
    s->release();
    throw;
  }
  return s;
}

Store::~Store() { release(); }

void Store::exec(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    sqlite3_free(error);
    fail(rc, fmt::format(" (in: {})", sql.substr(0, 200)));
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
  if (const int rc = sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr); rc != SQLITE_OK) {
    fail(rc, fmt::format(" (in: {})", sql.substr(0, 200)));
  }
  bind_params(db_, st.s, params, file_);
  std::vector<std::vector<nlohmann::json>> rows;
  while (true) {
    const int rc = sqlite3_step(st.s);
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) fail(rc, "");
    std::vector<nlohmann::json> row;
    for (int c = 0; c < sqlite3_column_count(st.s); ++c) {
      switch (sqlite3_column_type(st.s, c)) {
        case SQLITE_NULL: row.emplace_back(nullptr); break;
        case SQLITE_INTEGER: row.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(st.s, c))); break;
        case SQLITE_FLOAT: row.emplace_back(sqlite3_column_double(st.s, c)); break;
        default: {
          // Text (or a blob, read as its bytes): never a null pointer, whatever the store holds.
          const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(st.s, c));
          row.emplace_back(text != nullptr ? std::string(text, static_cast<std::size_t>(sqlite3_column_bytes(st.s, c)))
                                           : std::string());
          break;
        }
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
    fail(sqlite3_errcode(db_), "");
  }
  std::vector<nlohmann::json> params(t.header.size() + 2);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    params[0] = static_cast<std::int64_t>(cell);
    params[1] = static_cast<std::int64_t>(r);
    for (std::size_t c = 0; c < t.header.size(); ++c) params[c + 2] = stored_value(t.rows[r][c]);
    bind_params(db_, st.s, params, file_);
    if (const int rc = sqlite3_step(st.s); rc != SQLITE_DONE) fail(rc, "");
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
