#include "soc/io/output_dir.hpp"

#include <unistd.h>

#include <system_error>

#include <fmt/format.h>

#include "soc/core/error.hpp"

namespace soc {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path dir) : final_(std::move(dir)) {
  if (final_.empty()) throw ConfigError("--out: the output folder name is empty");
  if (final_.filename().empty()) final_ = final_.parent_path();
  std::error_code ec;
  if (fs::exists(final_, ec)) {
    if (!fs::is_directory(final_, ec)) {
      throw ConfigError(fmt::format("--out {}: exists and is not a folder", final_.string()));
    }
    if (!fs::is_empty(final_, ec) && !fs::exists(final_ / "manifest.json", ec)) {
      throw ConfigError(fmt::format("--out {}: the folder exists and is not a soc output (no manifest.json); "
                                    "choose another folder",
                                    final_.string()));
    }
  }
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw ConfigError(fmt::format("--out {}: cannot create {}: {}", final_.string(), parent.string(), ec.message()));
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
    const fs::path old = final_.string() + fmt::format(".old-{}", ::getpid());
    fs::rename(final_, old);
    fs::rename(staging_, final_);
    fs::remove_all(old, ec);
  } else {
    fs::rename(staging_, final_);
  }
  committed_ = true;
}

}  // namespace soc
