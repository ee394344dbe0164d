#include "soc/io/output_dir.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <string>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "soc/core/error.hpp"

namespace soc {

namespace fs = std::filesystem;

namespace {
// Removes staging folders of earlier soc processes that died (killed, or a power cut)
// before they could clean up: ".<name>.tmp-<pid>" whose process no longer exists.
void sweep_stale(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  const std::string prefix = "." + name + ".tmp-";
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = f.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(pid_text);
    if (pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
  }
}
}  // namespace

bool is_soc_manifest(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object()) return false;
  const auto is_string = [&](const char* key) { return m.contains(key) && m[key].is_string(); };
  const auto is_array = [&](const char* key) { return m.contains(key) && m[key].is_array(); };
  return is_string("experiment") && is_string("version") && (is_array("files") || is_array("experiments"));
}

OutputDir::OutputDir(fs::path dir) : final_(std::move(dir)) {
  if (final_.empty()) throw ConfigError("--out: the output folder name is empty");
  if (final_.filename().empty()) final_ = final_.parent_path();
  std::error_code ec;
  const fs::path name = final_.filename();
  if (name == "." || name == ".." || fs::weakly_canonical(final_, ec) == fs::current_path()) {
    throw ConfigError(fmt::format("--out {}: name a new or an earlier output folder, not the working folder or its "
                                  "parent",
                                  final_.string()));
  }
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec)) {
      throw ConfigError(fmt::format("--out {}: exists and is not a folder", final_.string()));
    }
    if (!fs::is_empty(final_, ec) && !is_soc_manifest(final_ / "manifest.json")) {
      throw ConfigError(fmt::format("--out {}: the folder exists and is not a soc output (no manifest.json written "
                                    "by soc); choose another folder",
                                    final_.string()));
    }
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw ConfigError(fmt::format("--out {}: cannot create {}: {}", final_.string(), parent.string(), ec.message()));
  sweep_stale(parent, final_.filename().string());
  staging_ = parent / fmt::format(".{}.tmp-{}", final_.filename().string(), ::getpid());
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw ConfigError(fmt::format("--out {}: cannot create {}: {}", final_.string(), staging_.string(), ec.message()));
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void OutputDir::commit() {
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    // Move the earlier output aside, put the new one in place, then delete the old one;
    // if the second rename fails, the earlier output goes back where it was.
    const fs::path old = final_.parent_path() / fmt::format(".{}.old-{}", final_.filename().string(), ::getpid());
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
}

}  // namespace soc
