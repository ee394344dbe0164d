#include "soc/experiments/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "soc/io/progress.hpp"

namespace soc {

int resolve_threads(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void parallel_for(std::size_t tasks, int threads, const std::function<void(std::size_t)>& task,
                  Progress* progress) {
  const auto n_threads = static_cast<std::size_t>(std::max(1, threads));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    while (!failed.load(std::memory_order_relaxed)) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks) return;
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      if (progress != nullptr) progress->advance();
    }
  };
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < std::min(n_threads, tasks); ++t) pool.emplace_back(worker);
  } catch (...) {
    // The system refused a thread: stop the ones started, then report it.
    {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
    }
    failed = true;
  }
  if (!failed) worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace soc
