#pragma once
// An output folder that appears whole or not at all.
//
// Files are written into a hidden sibling folder ".<name>.tmp-<pid>"; commit()
// renames it to <dir> (replacing an earlier soc output there). If the run fails
// with an error, the destructor removes the staging folder. If the process is
// killed, the staging folder stays behind, hidden, and the next soc run that
// writes beside it removes it (its process is gone). So <dir> itself is only
// ever absent, the earlier output, or the whole new output. A <dir> that exists
// and is not a soc output (no manifest.json written by soc, see
// is_soc_manifest) is never replaced: that is an error, and so is the working
// folder itself.
#include <filesystem>

namespace soc {

/// True when `file` is a manifest.json written by soc: a JSON object with the
/// string fields "experiment" and "version", and the list of its "files" (an
/// experiment's folder) or of its "experiments" (a replicate folder).
[[nodiscard]] bool is_soc_manifest(const std::filesystem::path& file);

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
