// Replays fuzz inputs without libFuzzer: runs a target's LLVMFuzzerTestOneInput over every file of
// the folders (or the files) named on the command line, in name order. A target aborts on a
// finding, so a crash, an unexpected exception or a failed check of the target's own ends this
// program with a failure; a sanitizer report does too where there is a sanitizer, that is in the
// sanitizer stage's build (scripts/sanitize.sh), not in ./test.sh's. The name of the input it
// was running is printed before each run. Files whose name
// starts with '.' are skipped (.gitkeep keeps an empty regressions folder in git).
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const fs::path& arg) {
  std::vector<fs::path> files;
  if (fs::is_directory(arg)) {
    for (const fs::directory_entry& e : fs::directory_iterator(arg)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() && name.front() != '.') files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
  } else if (fs::is_regular_file(arg)) {
    files.push_back(arg);
  } else {
    std::fprintf(stderr, "replay: %s is neither a folder nor a file\n", arg.c_str());
    std::exit(2);
  }
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FOLDER_OR_FILE...\n", argv[0]);
    return 2;
  }
  std::size_t count = 0;
  double slowest = 0.0;
  std::string slowest_name;
  for (int a = 1; a < argc; ++a) {
    for (const fs::path& file : inputs_of(argv[a])) {
      std::ifstream in(file, std::ios::binary);
      // An exact-size heap copy, as libFuzzer hands it: a read past its end is a sanitizer report.
      const std::vector<std::uint8_t> data{std::istreambuf_iterator<char>(in), {}};
      if (!in.good() && !in.eof()) {
        std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
        return 2;
      }
      std::fprintf(stderr, "replay: %s (%zu bytes)\n", file.c_str(), data.size());
      std::fflush(stderr);
      const auto start = std::chrono::steady_clock::now();
      LLVMFuzzerTestOneInput(data.data(), data.size());
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (seconds > slowest) {
        slowest = seconds;
        slowest_name = file.string();
      }
      ++count;
    }
  }
  if (count == 0) {
    std::fprintf(stderr, "replay: no inputs found\n");
    return 2;
  }
  std::printf("replay: %zu inputs, no finding; slowest %.3f s (%s)\n", count, slowest,
              slowest_name.c_str());
  return 0;
}
