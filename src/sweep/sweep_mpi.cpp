// soc sweep on an MPI job: rank 0 schedules, is the store's only writer and computes cells on a
// thread of its own; every other rank computes whole cells with its threads and sends their
// tables back. Built with -DSOC_MPI=ON
// (Open MPI, Debian's libopenmpi-dev); otherwise mpi_launched() is false and the sweep runs in one
// process.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "soc/core/error.hpp"
#include "soc/io/progress.hpp"
#include "sweep_internal.hpp"

#ifdef SOC_HAVE_MPI
#include <mpi.h>
#endif

namespace soc::sweep {

namespace {
void put(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }
template <class T>
void put_value(std::string& out, T v) {
  put(out, &v, sizeof v);
}
template <class T>
T get_value(const std::string& in, std::size_t& at) {
  if (at + sizeof(T) > in.size()) throw std::runtime_error("soc sweep: a truncated message from a rank");
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}
std::string get_text(const std::string& in, std::size_t& at) {
  const auto n = get_value<std::uint64_t>(in, at);
  if (at + n > in.size()) throw std::runtime_error("soc sweep: a truncated message from a rank");
  std::string s = in.substr(at, n);
  at += n;
  return s;
}
}  // namespace

std::string serialize(const CellResult& r) {
  std::string out;
  put_value<std::uint64_t>(out, r.cell);
  put_value<double>(out, r.steps);
  put_value<std::uint64_t>(out, r.tables.size());
  for (const CellTable& t : r.tables) {
    put_value<std::uint64_t>(out, t.name.size());
    put(out, t.name.data(), t.name.size());
    put_value<std::uint64_t>(out, t.csv.size());
    put(out, t.csv.data(), t.csv.size());
  }
  return out;
}

CellResult deserialize(const std::string& bytes) {
  CellResult r;
  std::size_t at = 0;
  r.cell = get_value<std::uint64_t>(bytes, at);
  r.steps = get_value<double>(bytes, at);
  const auto n = get_value<std::uint64_t>(bytes, at);
  for (std::uint64_t i = 0; i < n; ++i) {
    CellTable t;
    t.name = get_text(bytes, at);
    t.csv = get_text(bytes, at);
    r.tables.push_back(std::move(t));
  }
  return r;
}

#ifdef SOC_HAVE_MPI

namespace {
// kRefused: the cell failed with soc::ConfigError (a bad input, exit 2 on rank 0 as in one process);
// kFailed: any other failure (exit 3).
enum Tag : int { kRequest = 1, kTask = 2, kStop = 3, kResult = 4, kFailed = 5, kRefused = 6 };

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

std::string receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}
}  // namespace

bool mpi_launched() {
  static const bool launched = [] {
    const bool by_launcher = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
                             std::getenv("PMI_RANK") != nullptr;
    if (!by_launcher) return false;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    std::atexit([] {
      int finalized = 0;
      MPI_Finalized(&finalized);
      if (finalized == 0) MPI_Finalize();
    });
    return world_size() > 1;
  }();
  return launched;
}

int mpi_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

void mpi_abort(int code) {
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // MPI_Abort does not return
}

void mpi_scheduler(const Sweep& s, const SweepOptions& o, const std::vector<std::size_t>& todo, Store& db,
                   Progress& progress, const std::vector<std::size_t>& groups) {
  // The cells are handed out from one counter, to the other ranks as they ask and to a thread of
  // this rank's own, which computes too (so that `mpirun -n 2` on two bound cores uses both). Only
  // this thread calls MPI and writes the store.
  std::mutex mutex;
  std::size_t next = 0;
  auto take = [&]() -> std::optional<std::size_t> {
    std::lock_guard lock(mutex);
    if (next >= todo.size()) return std::nullopt;
    return next++;
  };
  struct Done {
    std::size_t k;
    CellResult result;
    double seconds;
  };
  std::vector<Done> local_done;
  std::exception_ptr local_error;
  bool local_finished = false;
  std::thread local([&] {
    try {
      while (const auto k = take()) {
        const auto started = std::chrono::steady_clock::now();
        SweepCell cell = s.cells[todo[*k]];
        CellResult r = run_cell(s, cell, o);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::lock_guard lock(mutex);
        local_done.push_back({*k, std::move(r), seconds});
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      local_error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    local_finished = true;
  });
  struct Joiner {
    std::thread& t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } joiner{local};
  int working = world_size() - 1;
  std::vector<std::chrono::steady_clock::time_point> started(static_cast<std::size_t>(world_size()));
  std::vector<std::size_t> given(static_cast<std::size_t>(world_size()));
  bool local_running = true;
  while (working > 0 || local_running) {
    std::vector<Done> finished;
    {
      std::lock_guard lock(mutex);
      finished.swap(local_done);
      if (local_error) std::rethrow_exception(local_error);
      local_running = !local_finished;
    }
    for (const Done& d : finished) {
      db.commit_cell(d.result);
      progress.advance(1, d.result.steps, d.seconds, groups[d.k]);
    }
    MPI_Status st;
    int flag = 0;
    if (working > 0) MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    const std::string bytes = receive(st);
    const auto rank = static_cast<std::size_t>(st.MPI_SOURCE);
    if (st.MPI_TAG == kFailed) throw std::runtime_error(fmt::format("rank {}: {}", rank, bytes));
    if (st.MPI_TAG == kRefused) throw ConfigError(fmt::format("rank {}: {}", rank, bytes));
    if (st.MPI_TAG == kResult) {
      const CellResult r = deserialize(bytes);
      db.commit_cell(r);
      progress.advance(1, r.steps, std::chrono::duration<double>(std::chrono::steady_clock::now() - started[rank]).count(),
                       groups[given[rank]]);
    }
    if (const auto k = take()) {
      const std::uint64_t task[2] = {todo[*k], s.cells[todo[*k]].index};
      given[rank] = *k;
      started[rank] = std::chrono::steady_clock::now();
      MPI_Send(task, 2, MPI_UINT64_T, st.MPI_SOURCE, kTask, MPI_COMM_WORLD);
    } else {
      MPI_Send(nullptr, 0, MPI_UINT64_T, st.MPI_SOURCE, kStop, MPI_COMM_WORLD);
      --working;
    }
  }
}

std::size_t mpi_worker(const Sweep& s, const SweepOptions& o) {
  std::size_t done = 0;
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kRequest, MPI_COMM_WORLD);
  while (true) {
    MPI_Status st;
    int flag = 0;
    while (true) {  // a 1 ms poll: Open MPI's blocking receive would spin a core the cells need
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (flag != 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::uint64_t task[2] = {0, 0};
    MPI_Recv(task, st.MPI_TAG == kTask ? 2 : 0, MPI_UINT64_T, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == kStop) return done;
    try {
      SweepCell cell = s.cells.at(task[0]);
      cell.index = task[1];
      const std::string bytes = serialize(run_cell(s, cell, o));
      MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
      ++done;
    } catch (const std::exception& e) {
      const std::string message = e.what();
      const int tag = dynamic_cast<const ConfigError*>(&e) != nullptr ? kRefused : kFailed;
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
      return done;
    }
  }
}

#else  // without MPI

bool mpi_launched() { return false; }
int mpi_rank() { return 0; }
void mpi_abort(int code) { std::exit(code); }
void mpi_scheduler(const Sweep&, const SweepOptions&, const std::vector<std::size_t>&, Store&, Progress&,
                   const std::vector<std::size_t>&) {
  throw std::logic_error("soc was built without MPI");
}
std::size_t mpi_worker(const Sweep&, const SweepOptions&) { throw std::logic_error("soc was built without MPI"); }

#endif

}  // namespace soc::sweep
