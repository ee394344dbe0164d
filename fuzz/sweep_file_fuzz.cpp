// Fuzzes soc sweep's reader of sweep files, read_sweep, and, for a sweep small enough to run in
// milliseconds, soc sweep itself: the input is a sweep file (TOML). Every input is read; a sweep
// of at most 2 runs a cell and 4 cells has its cells validated as the experiment reads them (what
// run_sweep does first, with --print-config), and when their estimated work (the experiments'
// upper bounds summed over the cells: agent steps, bootstrap values drawn, bytes of results) is
// tiny (kTinySteps, kTinyResampled, kTinyBytes), it is run end to end with run_sweep (threads 1,
// quiet) into a fresh store, then run again over that store, which must have nothing left to run.
// A sweep with a cell the experiment refuses goes to run_sweep too, which must refuse it before
// it writes a store. Larger sweeps are only read.
//
// A finding: any exception other than soc::ConfigError, a violated property, a crash or a
// sanitizer report. The sweep file is one file of a private folder of this process (removed at
// exit, or after a finding by the next run: fuzz_common.hpp), next to links to the source tree's
// configs/ and data/, so that a base configuration such as
// config = "configs/sweeps/variants_agents.toml" resolves; the store goes to a folder of its own
// there, removed after each input with the store's -wal, -shm and lock.
#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_common.hpp"
#include "soc/experiments/common.hpp"
#include "soc/experiments/registry.hpp"
#include "soc/io/files.hpp"
#include "soc/sweep/sweep.hpp"

namespace {

namespace fs = std::filesystem;

/// The most a sweep may cost, by the experiments' estimates summed over its cells, to be run end
/// to end: agent steps, bootstrap values drawn, bytes of results.
constexpr double kTinySteps = 20'000.0;
constexpr double kTinyResampled = 200'000.0;
constexpr double kTinyBytes = 1 << 20;

struct Scratch {
  soc::TempDir dir{soc::fuzz::private_prefix("soc-fuzz-sweep")};
  fs::path file;
  Scratch() {
    std::string pattern = (dir.path() / "sweep-XXXXXX.toml").string();
    const int fd = ::mkstemps(pattern.data(), 5);
    if (fd < 0) throw std::runtime_error("fuzz: cannot create the sweep file in " + dir.path().string());
    ::close(fd);
    file = pattern;
    fs::create_directory_symlink(SOC_SOURCE_DIR "/configs", dir.path() / "configs");
    fs::create_directory_symlink(SOC_SOURCE_DIR "/data", dir.path() / "data");
  }
};

Scratch& scratch() {
  static Scratch s;  // removed, with everything in it, when the process exits
  return s;
}

/// Whether the cells' estimated work is tiny, each cell validated as run_sweep validates it;
/// soc::ConfigError for a cell the experiment refuses.
bool tiny(const soc::Sweep& sweep) {
  const soc::ExperimentDef& def = soc::find_experiment(sweep.experiment);
  double steps = 0.0, resampled = 0.0, bytes = 0.0;
  for (const soc::SweepCell& cell : sweep.cells) {
    soc::RunOptions r;
    r.config = sweep.config;
    r.sets = cell.sets;
    r.agents = sweep.agents;
    r.runs = sweep.runs;
    r.seed = static_cast<std::int64_t>(sweep.seed);
    r.threads = 1;
    r.quiet = true;
    r.figures = false;
    r.yes = true;
    r.force = true;
    r.print_config = true;
    const soc::WorkEstimate work = def.run(r).work;
    steps += work.steps;
    resampled += work.resampled;
    bytes += work.bytes;
  }
  return steps <= kTinySteps && resampled <= kTinyResampled && bytes <= kTinyBytes;
}

/// The store's folder, with the store and whatever goes next to it (-wal, -shm, its lock).
void remove_store(const fs::path& store) {
  std::error_code ec;
  fs::remove_all(store.parent_path(), ec);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Scratch& s = scratch();
  {
    std::ofstream out(s.file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) soc::fuzz::violated("the sweep file can be written");
  }
  const fs::path store = s.dir.path() / "store" / "sweep.sqlite";
  remove_store(store);
  soc::fuzz::only_config_errors([&] {
    const soc::Sweep sweep = soc::read_sweep(s.file);
    if (sweep.cells.empty()) soc::fuzz::violated("a sweep has at least one cell");
    if (sweep.runs > 2 || sweep.cells.size() > 4) return;
    bool valid = true;
    try {
      if (!tiny(sweep)) return;
    } catch (const soc::ConfigError&) {
      valid = false;
    }
    soc::SweepOptions options;
    options.store = store;
    options.quiet = true;
    options.threads = 1;
    std::size_t ran = 0;
    try {
      ran = soc::run_sweep(sweep, options);
    } catch (const soc::ConfigError&) {
      if (!valid && fs::exists(store)) soc::fuzz::violated("a sweep refused at validation writes no store");
      throw;
    }
    if (!valid) soc::fuzz::violated("run_sweep refuses a sweep with a cell its experiment refuses");
    if (ran != sweep.cells.size()) soc::fuzz::violated("a sweep into a fresh store runs every cell");
    if (soc::run_sweep(sweep, options) != 0) soc::fuzz::violated("a finished sweep, run again, runs no cell");
  });
  remove_store(store);
  return 0;
}
