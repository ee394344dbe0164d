#pragma once
// Helpers the GoogleTest files share.
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <string>

#include "soc/core/error.hpp"

namespace soc::testing {

/// The message of the soc::ConfigError that `f` throws, or "(no error)".
inline std::string config_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

/// A fresh, empty folder under the temporary directory, private to this process.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("soc_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace soc::testing
