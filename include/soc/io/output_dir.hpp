#pragma once
// An output folder that appears whole or not at all, and that soc replaces only
// when it can prove the folder is its own.
//
// Files are written into a hidden sibling folder ".<name>.tmp-<pid>"; commit()
// renames it to <dir>, replacing an earlier soc output there. Every folder soc
// makes holds a marker file, ".soc-output", with a random id; the manifest.json
// soc writes carries the same id and lists every file of the folder. So:
//
// - <dir> is replaced only when it is empty, or when its marker and its manifest
//   agree and it holds nothing but the files that manifest lists (recursively, for
//   the experiment folders of a replicate output). A folder holding anything else
//   is refused with the list of the other files, unless `force` (--force).
// - A staging folder of a soc process that died is recognised by its name, its
//   marker and its process being gone, and removed by the next soc run beside it; a
//   folder that merely has such a name is left alone.
// - On SIGINT, SIGTERM or SIGHUP (after remove_staging_on_signals()), the staging
//   folders of this process are removed before it exits.
// - If the run fails with an error, the destructor removes the staging folder.
#include <filesystem>
#include <string>
#include <vector>

namespace soc {

/// The marker file's name, and the format its first word and the manifest's
/// "output.format" name.
inline constexpr const char* kOutputMarker = ".soc-output";
inline constexpr const char* kOutputFormat = "soc-output-1";

/// The id in dir/.soc-output, or "" when there is no valid marker.
[[nodiscard]] std::string output_id(const std::filesystem::path& dir);

/// True when dir/manifest.json is a manifest soc wrote for the folder `dir`: its
/// "output" id equals the marker's. (The files it lists are checked by foreign_files.)
[[nodiscard]] bool is_soc_output(const std::filesystem::path& dir);

/// The entries of `dir` that its soc manifest does not list (paths relative to
/// `dir`; a listed subfolder is checked in turn). Every entry when `dir` is not a
/// soc output.
[[nodiscard]] std::vector<std::string> foreign_files(const std::filesystem::path& dir);

/// For the command line: blocks SIGINT, SIGTERM and SIGHUP in every thread and
/// waits for them on a thread of its own, which removes the staging folders of the
/// live OutputDirs and exits with 128 + the signal. Call it once, before any thread
/// starts. (Not for library users: it takes the signals from the host program.)
void remove_staging_on_signals();

/// A temporary folder of this process (soc plot draws in one): removed when the guard
/// goes, and on SIGINT, SIGTERM or SIGHUP like a staging folder.
class TemporaryFolder {
 public:
  /// Creates a fresh folder `parent`/<prefix>XXXXXX (mkdtemp); std::runtime_error otherwise.
  TemporaryFolder(const std::filesystem::path& parent, const std::string& prefix);
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  ~TemporaryFolder();
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

/// A file or folder of this process (a sweep store's lock file and scratch folder) removed, like a
/// staging folder, on SIGINT, SIGTERM or SIGHUP while the guard lives; the guard itself removes
/// nothing.
class RemovedOnSignals {
 public:
  explicit RemovedOnSignals(std::filesystem::path path);
  RemovedOnSignals(const RemovedOnSignals&) = delete;
  RemovedOnSignals& operator=(const RemovedOnSignals&) = delete;
  ~RemovedOnSignals();

 private:
  std::filesystem::path path_;
};

class OutputDir {
 public:
  /// Checks that `dir` can be (re)placed and creates the staging folder with its
  /// marker; throws soc::ConfigError otherwise.
  explicit OutputDir(std::filesystem::path dir, bool force = false);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();

  /// Where to write now.
  [[nodiscard]] const std::filesystem::path& staging() const noexcept { return staging_; }
  /// Where the output will be after commit().
  [[nodiscard]] const std::filesystem::path& final_path() const noexcept { return final_; }
  [[nodiscard]] std::filesystem::path operator/(const std::filesystem::path& name) const { return staging_ / name; }
  /// The folder's id, also in its marker; the manifest must record it (write_manifest does).
  [[nodiscard]] const std::string& id() const noexcept { return id_; }
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  std::string id_;
  bool committed_ = false;
};

}  // namespace soc
