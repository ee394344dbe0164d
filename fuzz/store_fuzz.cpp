// Fuzzes what soc reads of a sweep store: the input is a store file (SQLite), handed to
// inspect_store, which must leave the file's bytes as they were, and to soc sweep --report
// (report_sweep, quiet) into a fresh output folder. Both may refuse the file with soc::ConfigError.
//
// A finding: any exception other than soc::ConfigError, a violated property, a crash or a
// sanitizer report. The store is written to one file (*.sqlite) of a private folder of this
// process, removed at exit (or after a finding by the next run: fuzz_common.hpp); its -wal, -shm
// and the output folder are removed after each input.
// PATH is set to that folder, which holds no gnuplot: the report writes its figures' scripts but
// starts no gnuplot, a process per figure that would cost more than the rest of the report; and
// metric.csv's intervals have 20 resamples, not 1000 (the same code, 50 times faster).
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "fuzz_common.hpp"
#include "soc/io/files.hpp"
#include "soc/sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;

struct Scratch {
  soc::TempDir dir{soc::fuzz::private_prefix("soc-fuzz-store")};
  fs::path file;
  Scratch() {
    std::string pattern = (dir.path() / "store-XXXXXX.sqlite").string();
    const int fd = ::mkstemps(pattern.data(), 7);
    if (fd < 0) throw std::runtime_error("fuzz: cannot create the store file in " + dir.path().string());
    ::close(fd);
    file = pattern;
    ::setenv("PATH", dir.path().c_str(), 1);
  }
};

Scratch& scratch() {
  static Scratch s;  // removed, with everything in it, when the process exits
  return s;
}

void remove_side_files(const fs::path& store) {
  std::error_code ec;
  for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(store.string() + suffix, ec);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Scratch& s = scratch();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  {
    std::ofstream out(s.file, std::ios::binary | std::ios::trunc);
    out << bytes;
    if (!out) soc::fuzz::violated("the store file can be written");
  }
  remove_side_files(s.file);
  soc::fuzz::only_config_errors([&] { (void)soc::inspect_store(s.file); });
  {
    std::ifstream in(s.file, std::ios::binary);
    if (std::string(std::istreambuf_iterator<char>(in), {}) != bytes) {
      soc::fuzz::violated("inspect_store leaves the store's bytes as they were");
    }
  }
  const fs::path out = s.dir.path() / "report";
  std::error_code ec;
  fs::remove_all(out, ec);
  soc::fuzz::only_config_errors([&] { soc::report_sweep(s.file, out, /*quiet=*/true, /*resamples=*/20); });
  fs::remove_all(out, ec);
  remove_side_files(s.file);
  return 0;
}
