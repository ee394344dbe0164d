#pragma once
// A progress line on stderr for long runs:
//   "maze runs: 412/3000, 2.6e+07 agent steps (31%), 2.1 s, ~4.6 s left"
// On a terminal it rewrites one line; otherwise it prints a line at every tenth of the work.
// Thread-safe: workers call advance() as they finish tasks.
//
// The share of the work done and the time left are estimated from what the finished runs cost,
// not from their count: a capped agent's run costs 400 times an uncapped one's, so counting runs
// is wrong by 2x when the expensive runs come first. Runs of similar cost form a group (one agent
// on one maze, add_group()); a group's unfinished runs are expected to cost what its finished
// ones did on average (a group with none finished: the mean over all finished runs). The share
// is of agent steps; the time left is of thread time (a step with planning, of a model-based
// agent, costs more than a Q-learning one), scaled by the wall time per thread second so far.
//
// A ProgressMonitor lets someone else watch and stop a run (soc.run in Python): every advance()
// publishes the state to it, and once it is cancelled the next advance() throws soc::Cancelled,
// which stops the thread pool at the end of the tasks under way.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace soc {

/// A run stopped on request (ProgressMonitor::cancel); nothing is written.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the run was cancelled") {}
};

struct ProgressState {
  std::string label;
  std::size_t runs_done = 0;
  std::size_t runs_total = 0;
  double steps_done = 0.0;  ///< agent steps of the finished runs (0 when the experiment does not count them)
  double fraction = 0.0;    ///< estimated share of the work done, in [0, 1]
  double elapsed_s = 0.0;
  double left_s = std::numeric_limits<double>::quiet_NaN();  ///< estimated; NaN before the first run ends
  bool finished = false;
};

/// Shared by a run and whoever watches it from another thread.
class ProgressMonitor {
 public:
  void cancel() noexcept { cancelled_.store(true); }
  [[nodiscard]] bool cancelled() const noexcept { return cancelled_.load(); }
  /// The flag itself, for loops that check it between advances (the maze engine's batches).
  [[nodiscard]] const std::atomic<bool>* flag() const noexcept { return &cancelled_; }
  /// The last state published; `version` counts publications (0: none yet).
  [[nodiscard]] ProgressState latest(std::size_t* version = nullptr) const;
  void publish(const ProgressState& state);

 private:
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  ProgressState state_;
  std::size_t version_ = 0;
};

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled, ProgressMonitor* monitor = nullptr);
  /// A group of `runs` runs of similar cost; returns its id for advance(). Call before they start.
  /// `prior` (optional, > 0) is what the group's runs are expected to cost together, in any unit (an
  /// upper bound of their agent steps): a group with nothing finished is then expected to cost its
  /// prior times the ratio of cost to prior of the finished groups that had one.
  std::size_t add_group(std::size_t runs, double prior = 0.0);
  static constexpr std::size_t kNoGroup = std::numeric_limits<std::size_t>::max();
  /// `runs` runs finished, which took `steps` agent steps (negative: not counted; each run then
  /// counts as one step) and `thread_seconds` of one thread's time (negative: not measured).
  /// Throws soc::Cancelled when the monitor was cancelled.
  void advance(std::size_t runs = 1, double steps = -1.0, double thread_seconds = -1.0,
               std::size_t group = kNoGroup);
  /// Prints the final line (if enabled) and publishes the final state.
  void finish();
  /// The monitor's cancellation flag, or nullptr without a monitor.
  [[nodiscard]] const std::atomic<bool>* cancel_flag() const noexcept {
    return monitor_ != nullptr ? monitor_->flag() : nullptr;
  }
  /// The estimate now (what the line prints).
  [[nodiscard]] ProgressState state() const;

 private:
  struct Tally {
    std::size_t planned = 0, runs = 0;
    double steps = 0.0, seconds = 0.0, prior = 0.0;
  };
  ProgressState state_locked(bool final) const;
  void print(const ProgressState& s);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool tty_;
  ProgressMonitor* monitor_;
  mutable std::mutex mutex_;
  std::vector<Tally> groups_;  // the last one: runs in no group
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::size_t last_tenth_ = 0;
};

}  // namespace soc
