#pragma once
// A progress line on stderr for long runs: "maze: 412/3000 runs (13%), 2.1 s, ~12 s left".
// On a terminal it rewrites one line; otherwise it prints a line at every tenth.
// Thread-safe: workers call advance() as they finish tasks.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace soc {

class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  void advance(std::size_t done = 1);
  /// Prints the final line (if enabled).
  void finish();

 private:
  void print(std::size_t done, bool final);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool tty_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  std::size_t last_tenth_ = 0;
};

}  // namespace soc
