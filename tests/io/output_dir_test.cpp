#include "soc/io/output_dir.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "soc/core/error.hpp"
#include "soc/experiments/common.hpp"
#include "support.hpp"

namespace soc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch_dir(name) / "out"; }

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

// What an experiment does: files, then a manifest that records the folder's id and lists them.
void write_output(const fs::path& out, const std::vector<std::string>& files) {
  OutputDir dir(out);
  for (const auto& f : files) std::ofstream(dir / f) << "1\n";
  nlohmann::json m = {{"experiment", "maze"}, {"version", "0.1.0"}};
  record_output(m, dir.staging());
  std::ofstream(dir / "manifest.json") << m.dump();
  dir.commit();
}

// The id of a process that has exited (and been reaped).
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

TEST(OutputDir, AppearsOnlyOnCommit) {
  const fs::path out = scratch("a");
  {
    OutputDir dir(out);
    std::ofstream(dir / "x.csv") << "1\n";
    EXPECT_FALSE(fs::exists(out));
    dir.commit();
  }
  EXPECT_TRUE(fs::exists(out / "x.csv"));
  EXPECT_EQ(output_id(out).size(), 32u);      // the marker came along
  EXPECT_EQ(entries(out.parent_path()), 1u);  // no staging folder left
}

TEST(OutputDir, NothingIsLeftWhenTheRunFails) {
  const fs::path out = scratch("b");
  try {
    OutputDir dir(out);
    std::ofstream(dir / "half.csv") << "1\n";
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(entries(out.parent_path()), 0u);
}

TEST(OutputDir, ReplacesItsOwnEarlierOutput) {
  const fs::path out = scratch("c");
  write_output(out, {"old.csv"});
  ASSERT_TRUE(is_soc_output(out));
  EXPECT_TRUE(foreign_files(out).empty());
  const std::string first_id = output_id(out);
  write_output(out, {"new.csv"});
  EXPECT_FALSE(fs::exists(out / "old.csv"));
  EXPECT_TRUE(fs::exists(out / "new.csv"));
  EXPECT_NE(output_id(out), first_id);
}

TEST(OutputDir, AForeignManifestDoesNotMakeAFolderSocs) {
  const fs::path foreign = scratch("d");
  fs::create_directories(foreign);
  std::ofstream(foreign / "thesis.tex") << "precious";
  EXPECT_THROW(OutputDir{foreign}, ConfigError);
  // Fields that look like soc's (experiment, version, files) without soc's marker.
  for (const char* other : {"{}", "not json", R"({"experiment": "maze", "version": "0.1.0", "files": ["thesis.tex"]})",
                            R"({"experiment": "maze", "version": "0.1.0", "files": ["thesis.tex"],
                                "output": {"format": "soc-output-1", "id": "0123456789abcdef0123456789abcdef"}})"}) {
    std::ofstream(foreign / "manifest.json", std::ios::trunc) << other;
    EXPECT_FALSE(is_soc_output(foreign)) << other;
    EXPECT_THROW(OutputDir{foreign}, ConfigError) << other;
    EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));
  }
  // A marker copied from another output does not match this manifest's id either.
  const fs::path other = scratch("d2");
  write_output(other, {"x.csv"});
  fs::copy_file(other / kOutputMarker, foreign / kOutputMarker);
  EXPECT_FALSE(is_soc_output(foreign));
  EXPECT_THROW(OutputDir{foreign}, ConfigError);
  EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));
}

TEST(OutputDir, AFileTheUserAddedIsNeverDeletedWithoutForce) {
  const fs::path out = scratch("e");
  write_output(out, {"steps.csv"});
  std::ofstream(out / "notes.txt") << "my analysis";
  fs::create_directories(out / "plots");
  EXPECT_EQ(foreign_files(out), (std::vector<std::string>{"notes.txt", "plots"}));
  try {
    OutputDir dir(out);
    FAIL() << "a folder with the user's files was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.txt, plots"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  // A symlink where soc wrote a file is not soc's either.
  fs::remove(out / "notes.txt");
  fs::remove(out / "plots");
  fs::remove(out / "steps.csv");
  fs::create_symlink("/etc/hostname", out / "steps.csv");
  EXPECT_EQ(foreign_files(out), (std::vector<std::string>{"steps.csv"}));
  OutputDir forced(out, /*force=*/true);  // --force replaces it all
  forced.commit();
  EXPECT_FALSE(fs::exists(fs::symlink_status(out / "steps.csv")));
}

TEST(OutputDir, ChecksTheFoldersInsideAReplicateOutput) {
  const fs::path out = scratch("f");
  {
    OutputDir dir(out);
    write_output(dir.staging() / "maze", {"steps.csv"});
    nlohmann::json m = {{"experiment", "replicate"}, {"version", "0.1.0"}};
    record_output(m, dir.staging());
    std::ofstream(dir / "manifest.json") << m.dump();
    dir.commit();
  }
  EXPECT_TRUE(foreign_files(out).empty());
  std::ofstream(out / "maze" / "mine.csv") << "1\n";
  EXPECT_EQ(foreign_files(out), (std::vector<std::string>{"maze/mine.csv"}));
  EXPECT_THROW(OutputDir{out}, ConfigError);
}

TEST(OutputDir, RemovesOnlyStagingFoldersSocLeftBehind) {
  const fs::path out = scratch("g");
  const fs::path parent = out.parent_path();
  const pid_t dead = dead_pid();
  // A staging folder of a soc process that died: its marker says so.
  const fs::path stale = parent / (".out.tmp-" + std::to_string(dead));
  {
    OutputDir dir(parent / "elsewhere");
    fs::rename(dir.staging(), stale);
    fs::create_directories(dir.staging());  // so that its destructor has something to remove
  }
  ASSERT_FALSE(output_id(stale).empty());
  // A user's folder that only has such a name, and a name whose number is not a process id.
  const fs::path lookalike = parent / (".out.tmp-" + std::to_string(dead + 1 == ::getpid() ? dead + 2 : dead + 1));
  fs::create_directories(lookalike);
  std::ofstream(lookalike / "data.csv") << "mine";
  const fs::path huge = parent / ".out.tmp-99999999999999999999";
  fs::create_directories(huge);
  {
    OutputDir dir(out);  // must not throw on the huge number
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(lookalike / "data.csv"));
  EXPECT_TRUE(fs::exists(huge));
}

}  // namespace
}  // namespace soc

namespace soc {
namespace {

TEST(TemporaryFolder, IsFreshAndGoesWithItsGuard) {
  const std::filesystem::path parent = testing::scratch_dir("tmpfolder");
  std::filesystem::path first;
  {
    const TemporaryFolder a(parent, ".soc-plot-");
    const TemporaryFolder b(parent, ".soc-plot-");
    first = a.path();
    EXPECT_TRUE(std::filesystem::is_directory(a.path()));
    EXPECT_NE(a.path(), b.path());
    EXPECT_EQ(a.path().parent_path(), parent);
    std::ofstream(a.path() / "fig.svg") << "x";
  }
  EXPECT_FALSE(std::filesystem::exists(first));
  EXPECT_TRUE(std::filesystem::is_empty(parent));
}

}  // namespace
}  // namespace soc
