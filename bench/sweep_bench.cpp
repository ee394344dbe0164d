// What the sweep's store costs against the cells it stores: a maze cell of 100 runs (the paper's
// four agents) run by soc sweep (the experiment into a temporary folder, its tables read back), and
// the same cell's tables committed to a store, one transaction each. The store's share of a sweep's
// wall time is Store / (Cell + Store). Run: build/bench/soc_sweep_bench
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "../src/sweep/store.hpp"
#include "../src/sweep/sweep_internal.hpp"
#include "soc/sweep/sweep.hpp"

namespace {

soc::Sweep bench_sweep() {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "soc-sweep-bench.toml";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs("experiment = \"maze\"\nruns = 100\n[[axis]]\nkey = \"agents.frustration.leak\"\n"
               "logspace = [0.25, 4.0, 100]\n", f);
    std::fclose(f);
  }
  return soc::read_sweep(file);
}

// The store's path (its cells' scratch folder is beside it).
std::filesystem::path bench_store() {
  return std::filesystem::temp_directory_path() / fmt::format("soc-bench-{}.sqlite", ::getpid());
}

void Cell(benchmark::State& state) {
  const soc::Sweep s = bench_sweep();
  const soc::SweepOptions o{.store = bench_store(), .seed = {}, .threads = 1, .quiet = true};
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(soc::sweep::run_cell(s, s.cells[k++ % s.cells.size()], o));
  }
}
BENCHMARK(Cell)->Unit(benchmark::kMillisecond)->UseRealTime();

void Store(benchmark::State& state) {
  const soc::Sweep s = bench_sweep();
  const std::filesystem::path file = bench_store();
  const soc::SweepOptions o{.store = file, .seed = {}, .threads = 1, .quiet = true};
  std::vector<soc::sweep::CellResult> results;
  for (std::size_t k = 0; k < 4; ++k) results.push_back(soc::sweep::run_cell(s, s.cells[k], o));
  std::filesystem::remove(file);
  const auto store = soc::sweep::Store::create_or_open(
      file, {{"format", "1"}, {"experiment", "maze"}, {"axes", "[\"leak\"]"}},
      "CREATE TABLE cells (cell INTEGER PRIMARY KEY, leak, identity TEXT NOT NULL UNIQUE, config TEXT NOT NULL, "
      "hash TEXT NOT NULL, done INTEGER NOT NULL)");
  soc::sweep::Store& db = *store;
  std::int64_t cell = 0;
  for (auto _ : state) {
    soc::sweep::CellResult r = results[static_cast<std::size_t>(cell) % results.size()];
    r.cell = static_cast<std::size_t>(cell);
    db.run("INSERT INTO cells VALUES (?1, 0, ?1, '', '', 0)", soc::sweep::params(cell));
    db.commit_cell(r);
    ++cell;
  }
  std::size_t rows = 0;
  for (const auto& t : results.front().tables) rows += static_cast<std::size_t>(std::count(t.csv.begin(), t.csv.end(), '\n'));
  state.counters["rows_per_cell"] = static_cast<double>(rows);
  std::filesystem::remove(file);
  std::filesystem::remove(file.string() + "-wal");
  std::filesystem::remove(file.string() + "-shm");
}
BENCHMARK(Store)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
