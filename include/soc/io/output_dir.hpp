#pragma once
// An output folder that appears whole or not at all.
//
// Files are written into a hidden sibling folder "<dir>.tmp-<pid>"; commit()
// renames it to <dir> (replacing an earlier soc output there). If the run fails
// or is interrupted before commit(), the destructor removes the temporary
// folder, so no half-written output is left behind. A <dir> that exists and is
// not a soc output (no manifest.json) is never replaced: that is an error.
#include <filesystem>

namespace soc {

class OutputDir {
 public:
  /// Checks that `dir` can be (re)placed and creates the temporary folder;
  /// throws soc::ConfigError otherwise.
  explicit OutputDir(std::filesystem::path dir);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();

  /// Where to write now.
  [[nodiscard]] const std::filesystem::path& staging() const noexcept { return staging_; }
  /// Where the output will be after commit().
  [[nodiscard]] const std::filesystem::path& final_path() const noexcept { return final_; }
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& name) const { return staging_ / name; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace soc
