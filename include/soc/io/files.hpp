#pragma once
// Reading what a user hands soc (configurations, maze files, and the CSV files and
// manifest that `soc plot` reads) with limits: only regular files (a FIFO would
// block, /dev/zero would never end), and at most kMaxInputBytes. soc's own inputs
// are a few kilobytes and its largest CSV at 10^4 runs is a few megabytes.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace soc {

/// The largest input file soc reads: 16 MiB.
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;

/// The whole content of a regular file. Throws soc::ConfigError naming `file` (and
/// `what`, e.g. "the configuration file") when it cannot be opened, is not a regular
/// file, or holds more than `limit` bytes.
std::string read_input_file(const std::filesystem::path& file, const char* what = "the file",
                            std::size_t limit = kMaxInputBytes);

/// The SHA-256 of `data` as 64 lower-case hexadecimal digits (OpenSSL's libcrypto).
std::string sha256_hex(std::string_view data);

/// A private folder of its own under the system's temporary folder (mkdtemp: a fresh name, mode
/// 0700), removed with everything in it when the object goes, whatever happens. soc.run and soc
/// sweep run experiments into one. std::runtime_error when it cannot be made.
class TempDir {
 public:
  explicit TempDir(std::string_view prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace soc
