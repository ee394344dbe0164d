#include "soc/io/output_dir.hpp"

#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/random.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "soc/core/error.hpp"
#include "soc/io/files.hpp"
#include "soc/io/parse.hpp"

namespace soc {

namespace fs = std::filesystem;

namespace {

// The staging folders of this process that exist now, for the signal thread.
std::mutex live_mutex;
std::set<fs::path>& live_staging() {
  static std::set<fs::path> live;
  return live;
}

std::string random_id() {
  unsigned char bytes[16];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::system_error(errno, std::generic_category(), "getrandom");
    }
    got += static_cast<std::size_t>(n);
  }
  std::string id;
  for (unsigned char b : bytes) id += fmt::format("{:02x}", b);
  return id;
}

bool is_hex_id(std::string_view s) {
  return s.size() == 32 && s.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

std::optional<nlohmann::json> read_manifest(const fs::path& dir) {
  try {
    nlohmann::json m = parse_json(read_input_file(dir / "manifest.json", "the manifest"), (dir / "manifest.json").string());
    if (!m.is_object()) return std::nullopt;
    return m;
  } catch (const ConfigError&) {
    return std::nullopt;
  }
}

// A folder of a soc process that is gone: ".<name>.tmp-<pid>" or ".<name>.old-<pid>",
// holding soc's marker, whose process no longer exists.
bool is_stale(const fs::path& entry, const std::string& prefix_tmp, const std::string& prefix_old) {
  const std::string f = entry.filename().string();
  std::string_view pid_text;
  if (f.rfind(prefix_tmp, 0) == 0) {
    pid_text = std::string_view(f).substr(prefix_tmp.size());
  } else if (f.rfind(prefix_old, 0) == 0) {
    pid_text = std::string_view(f).substr(prefix_old.size());
  } else {
    return false;
  }
  long long pid = 0;
  const auto [end, ec] = std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
  if (ec != std::errc() || end != pid_text.data() + pid_text.size() || pid <= 0 ||
      pid > std::numeric_limits<pid_t>::max()) {
    return false;  // not a process id (an overflowing number included): not ours
  }
  if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) return false;
  std::error_code ec2;
  return fs::is_directory(fs::symlink_status(entry, ec2)) && !output_id(entry).empty();
}

void sweep_stale(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  const std::string tmp = "." + name + ".tmp-";
  const std::string old = "." + name + ".old-";
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    if (is_stale(e.path(), tmp, old)) fs::remove_all(e.path(), ec);
  }
}

void write_marker(const fs::path& dir, const std::string& id) {
  std::ofstream out(dir / kOutputMarker, std::ios::binary | std::ios::trunc);
  out << kOutputFormat << ' ' << id << '\n';
  out.close();
  if (!out) throw std::runtime_error(fmt::format("{}: cannot write the output marker", dir.string()));
}

}  // namespace

std::string output_id(const fs::path& dir) {
  std::string text;
  try {
    text = read_input_file(dir / kOutputMarker, "the output marker", 4096);
  } catch (const ConfigError&) {
    return "";
  }
  const std::string head = std::string(kOutputFormat) + ' ';
  if (text.rfind(head, 0) != 0) return "";
  std::string id = text.substr(head.size());
  if (!id.empty() && id.back() == '\n') id.pop_back();
  return is_hex_id(id) ? id : "";
}

bool is_soc_output(const fs::path& dir) {
  const std::string id = output_id(dir);
  if (id.empty()) return false;
  const auto m = read_manifest(dir);
  if (!m || !m->contains("output") || !(*m)["output"].is_object()) return false;
  const nlohmann::json& o = (*m)["output"];
  return o.value("format", "") == kOutputFormat && o.value("id", "") == id && m->contains("files") &&
         (*m)["files"].is_array();
}

std::vector<std::string> foreign_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  std::set<std::string> listed;
  if (is_soc_output(dir)) {
    listed = {"manifest.json", kOutputMarker};
    const nlohmann::json manifest = *read_manifest(dir);
    for (const auto& f : manifest["files"]) {
      if (f.is_string()) listed.insert(f.get<std::string>());
    }
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const fs::file_status st = fs::symlink_status(e.path(), ec);
    if (listed.count(name) == 0 || fs::is_symlink(st)) {
      out.push_back(name);
    } else if (fs::is_directory(st)) {
      for (const std::string& sub : foreign_files(e.path())) out.push_back(name + "/" + sub);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void remove_staging_on_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGHUP);
    ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int sig = 0;
      while (::sigwait(&set, &sig) != 0) {
      }
      {
        std::lock_guard<std::mutex> lock(live_mutex);
        for (const fs::path& p : live_staging()) {
          // Workers may still be writing into it: try again until it is gone.
          std::error_code ec;
          for (int attempt = 0; attempt < 20 && fs::exists(fs::symlink_status(p, ec)); ++attempt) fs::remove_all(p, ec);
        }
      }
      ::_exit(128 + sig);
    }).detach();
  });
}

RemovedOnSignals::RemovedOnSignals(fs::path path) : path_(std::move(path)) {
  std::lock_guard<std::mutex> lock(live_mutex);
  live_staging().insert(path_);
}

RemovedOnSignals::~RemovedOnSignals() {
  std::lock_guard<std::mutex> lock(live_mutex);
  live_staging().erase(path_);
}

TemporaryFolder::TemporaryFolder(const fs::path& parent, const std::string& prefix) {
  std::string pattern = (parent / (prefix + "XXXXXX")).string();
  std::lock_guard<std::mutex> lock(live_mutex);
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error(fmt::format("{}: cannot create a temporary folder", parent.string()));
  }
  path_ = pattern;
  live_staging().insert(path_);
}

TemporaryFolder::~TemporaryFolder() {
  std::lock_guard<std::mutex> lock(live_mutex);
  std::error_code ec;
  fs::remove_all(path_, ec);
  live_staging().erase(path_);
}

OutputDir::OutputDir(fs::path dir, bool force) : final_(std::move(dir)) {
  if (final_.empty()) throw ConfigError("--out: the output folder name is empty");
  if (final_.filename().empty()) final_ = final_.parent_path();
  std::error_code ec;
  const fs::path name = final_.filename();
  if (name == "." || name == ".." || fs::weakly_canonical(final_, ec) == fs::current_path()) {
    throw ConfigError(fmt::format("--out {}: name a new or an earlier output folder, not the working folder or its "
                                  "parent",
                                  final_.string()));
  }
  const fs::file_status st = fs::symlink_status(final_, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) {
      throw ConfigError(fmt::format("--out {}: exists and is not a folder", final_.string()));
    }
    if (!force) {
      const std::vector<std::string> foreign = foreign_files(final_);
      if (!foreign.empty()) {
        const bool ours = is_soc_output(final_);
        std::string list;
        for (std::size_t i = 0; i < foreign.size() && i < 10; ++i) list += (i ? ", " : "") + foreign[i];
        if (foreign.size() > 10) list += fmt::format(" and {} more", foreign.size() - 10);
        throw ConfigError(fmt::format(
            "--out {}: {}; it holds {}. Choose another folder, or replace it with --force",
            final_.string(),
            ours ? "the folder is a soc output with files soc did not write" : "the folder exists and is not a soc output",
            list));
      }
    }
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw ConfigError(fmt::format("--out {}: cannot create {}: {}", final_.string(), parent.string(), ec.message()));
  sweep_stale(parent, final_.filename().string());
  staging_ = parent / fmt::format(".{}.tmp-{}", final_.filename().string(), ::getpid());
  id_ = random_id();
  {
    std::lock_guard<std::mutex> lock(live_mutex);
    fs::remove_all(staging_, ec);
    fs::create_directory(staging_, ec);
    if (ec) {
      throw ConfigError(fmt::format("--out {}: cannot create {}: {}", final_.string(), staging_.string(), ec.message()));
    }
    live_staging().insert(staging_);
  }
  write_marker(staging_, id_);
}

OutputDir::~OutputDir() {
  std::lock_guard<std::mutex> lock(live_mutex);
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  live_staging().erase(staging_);
}

void OutputDir::commit() {
  std::lock_guard<std::mutex> lock(live_mutex);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(final_, ec))) {
    // Move the earlier output aside, put the new one in place, then delete the old one;
    // if the second rename fails, the earlier output goes back where it was.
    const fs::path old = final_.parent_path() / fmt::format(".{}.old-{}", final_.filename().string(), ::getpid());
    fs::remove_all(old, ec);
    fs::rename(final_, old);
    try {
      fs::rename(staging_, final_);
    } catch (...) {
      fs::rename(old, final_, ec);
      throw;
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
  live_staging().erase(staging_);
}

}  // namespace soc
