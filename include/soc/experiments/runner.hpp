#pragma once
// Runs independent tasks (one run of one agent each) on a pool of threads.
// Tasks are handed out in index order from an atomic counter; each task writes
// only its own result slot, so the results do not depend on the thread count.
// The first exception a task throws stops the hand-out and is rethrown.
#include <cstddef>
#include <functional>

namespace soc {

class Progress;

/// The number of threads to use for `requested` (0 = every core).
int resolve_threads(int requested);

void parallel_for(std::size_t tasks, int threads, const std::function<void(std::size_t)>& task,
                  Progress* progress = nullptr);

}  // namespace soc
