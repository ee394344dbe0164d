#include "soc/io/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace soc {

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && total > 0),
      tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::advance(std::size_t done) {
  const std::size_t now_done = done_.fetch_add(done) + done;
  if (!enabled_ || now_done >= total_) return;  // finish() prints the last line
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  const std::size_t tenth = now_done * 10 / total_;
  if (tty_ ? now - last_print_ > std::chrono::milliseconds(200) : tenth > last_tenth_) {
    last_print_ = now;
    last_tenth_ = tenth;
    print(now_done, false);
  }
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  print(done_.load(), true);
}

void Progress::print(std::size_t done, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double pct = 100.0 * static_cast<double>(done) / static_cast<double>(total_);
  std::string line = fmt::format("{}: {}/{} ({:.0f}%), {:.1f} s", label_, done, total_, pct, elapsed);
  if (!final && done > 0) {
    line += fmt::format(", ~{:.0f} s left", elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace soc
