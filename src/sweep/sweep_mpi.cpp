// soc sweep on an MPI job: rank 0 schedules and is the store's only writer; every other rank
// computes whole cells with its threads and sends their tables back. Built with -DSOC_MPI=ON
// (Open MPI, Debian's libopenmpi-dev); otherwise mpi_launched() is false and the sweep runs in one
// process.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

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
enum Tag : int { kRequest = 1, kTask = 2, kStop = 3, kResult = 4, kFailed = 5 };

int world_size() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// Waits for a message without spinning a core (Open MPI's blocking receive polls): the scheduler
// shares the machine with the ranks that compute.
MPI_Status wait_for_message() {
  MPI_Status status;
  int flag = 0;
  while (true) {
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag != 0) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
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

void mpi_scheduler(const Sweep& s, const std::vector<std::size_t>& todo, Store& db, Progress& progress,
                   const std::vector<std::size_t>& groups) {
  std::size_t next = 0;
  int working = world_size() - 1;
  std::vector<std::chrono::steady_clock::time_point> started(static_cast<std::size_t>(world_size()));
  std::vector<std::size_t> given(static_cast<std::size_t>(world_size()));
  while (working > 0) {
    const MPI_Status st = wait_for_message();
    const std::string bytes = receive(st);
    const auto rank = static_cast<std::size_t>(st.MPI_SOURCE);
    if (st.MPI_TAG == kFailed) {
      fmt::print(stderr, "soc: failed: rank {}: {}\n", rank, bytes);
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    if (st.MPI_TAG == kResult) {
      const CellResult r = deserialize(bytes);
      db.commit_cell(r);
      progress.advance(1, r.steps, std::chrono::duration<double>(std::chrono::steady_clock::now() - started[rank]).count(),
                       groups[given[rank]]);
    }
    if (next < todo.size()) {
      const std::uint64_t task[2] = {todo[next], s.cells[todo[next]].index};
      given[rank] = next++;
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
    while (true) {  // as wait_for_message, from rank 0 only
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
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kFailed, MPI_COMM_WORLD);
      return done;
    }
  }
}

#else  // without MPI

bool mpi_launched() { return false; }
int mpi_rank() { return 0; }
void mpi_abort(int code) { std::exit(code); }
void mpi_scheduler(const Sweep&, const std::vector<std::size_t>&, Store&, Progress&, const std::vector<std::size_t>&) {
  throw std::logic_error("soc was built without MPI");
}
std::size_t mpi_worker(const Sweep&, const SweepOptions&) { throw std::logic_error("soc was built without MPI"); }

#endif

}  // namespace soc::sweep
