#include "soc/io/output_dir.hpp"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

#include "soc/core/error.hpp"

namespace soc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path parent = fs::temp_directory_path() / ("soc_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(parent);
  fs::create_directories(parent);
  return parent / "out";
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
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

TEST(OutputDir, ReplacesAnEarlierOutputButNotAForeignFolder) {
  const fs::path out = scratch("c");
  constexpr const char* kManifest = R"({"experiment": "maze", "version": "0.1.0", "files": ["old.csv"]})";
  fs::create_directories(out);
  std::ofstream(out / "manifest.json") << kManifest;
  std::ofstream(out / "old.csv") << "1\n";
  {
    OutputDir dir(out);
    std::ofstream(dir / "manifest.json") << kManifest;
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.csv"));
  EXPECT_TRUE(fs::exists(out / "manifest.json"));

  const fs::path foreign = scratch("d");
  fs::create_directories(foreign);
  std::ofstream(foreign / "thesis.tex") << "precious";
  EXPECT_THROW(OutputDir{foreign}, ConfigError);
  EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));
  // Somebody else's manifest.json does not make a folder a soc output.
  for (const char* other : {"{}", R"({"name": "my-web-app"})", "not json", R"(["experiment"])",
                            R"({"experiment": "maze", "version": "0.1.0"})"}) {
    std::ofstream(foreign / "manifest.json", std::ios::trunc) << other;
    EXPECT_FALSE(is_soc_manifest(foreign / "manifest.json")) << other;
    EXPECT_THROW(OutputDir{foreign}, ConfigError) << other;
    EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));
  }
  std::ofstream(foreign / "manifest.json", std::ios::trunc)
      << R"({"experiment": "replicate", "version": "0.1.0", "experiments": []})";
  EXPECT_TRUE(is_soc_manifest(foreign / "manifest.json"));
}

}  // namespace
}  // namespace soc
