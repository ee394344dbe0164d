#pragma once
// What every fuzz target shares. A reader may reject its input with soc::ConfigError, the error
// the command line reports as a bad input (exit code 2); any other exception escaping a reader is
// a finding. It is printed with its type and message and then abort() is called, so that libFuzzer
// and the replay driver (replay_main.cpp) both see a crash and keep the input.
#include <cxxabi.h>
#include <signal.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>
#include <typeinfo>

#include <unistd.h>

#include "soc/core/error.hpp"
#include "soc/io/config.hpp"

namespace soc::fuzz {

/// Where a fuzzed configuration claims to come from: a file in the source tree's configs/ folder,
/// so that relative maze paths such as "../data/mazes/m1.txt" resolve as in the shipped configs.
inline const std::string kConfigSource = SOC_SOURCE_DIR "/configs/fuzz.toml";

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The prefix of a private folder of this process (soc::TempDir(private_prefix("soc-fuzz-x")) makes
/// soc-fuzz-x-<pid>-XXXXXX under $TMPDIR or /tmp). A process that ends on a finding (abort, a
/// sanitizer report) never removes its folder, so the folders of `prefix` whose process is gone
/// are removed here first.
inline std::string private_prefix(const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string start = prefix + "-";
  for (const fs::directory_entry& e : fs::directory_iterator(fs::temp_directory_path(ec), ec)) {
    const std::string name = e.path().filename().string();
    if (name.compare(0, start.size(), start) != 0) continue;
    const std::size_t end = name.find('-', start.size());
    if (end == std::string::npos || end == start.size()) continue;
    const std::string pid = name.substr(start.size(), end - start.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    std::error_code gone;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), gone);
  }
  return start + std::to_string(::getpid());
}

[[noreturn]] inline void unexpected(const char* type, const char* what) {
  std::fprintf(stderr, "fuzz: unexpected exception %s: %s\n", type, what);
  std::fflush(stderr);
  std::abort();
}

[[noreturn]] inline void violated(const char* property) {
  std::fprintf(stderr, "fuzz: property violated: %s\n", property);
  std::fflush(stderr);
  std::abort();
}

/// Runs `read`; a soc::ConfigError is an accepted outcome, anything else aborts.
template <class Read>
void only_config_errors(Read&& read) {
  try {
    read();
  } catch (const ConfigError&) {
    // The expected rejection of a bad input.
  } catch (const std::exception& e) {
    int status = 0;
    const std::unique_ptr<char, decltype(&std::free)> name(
        abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), &std::free);
    unexpected(status == 0 && name ? name.get() : typeid(e).name(), e.what());
  } catch (...) {
    unexpected("(not a std::exception)", "");
  }
}

/// One experiment's configuration reader, as the program runs it: the TOML text, the experiment's
/// parser, the check for unknown keys, and the resolved record that goes into manifest.json.
template <class Parse>
void read_config(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  only_config_errors([&] {
    Config config = Config::from_string(as_text(data, size), kConfigSource);
    (void)parse(config);
    config.check_unknown();
    (void)config.resolved().dump(2);
  });
}

}  // namespace soc::fuzz
