#include "soc/io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

namespace soc {

ProgressState ProgressMonitor::latest(std::size_t* version) const {
  std::lock_guard lock(mutex_);
  if (version != nullptr) *version = version_;
  return state_;
}

void ProgressMonitor::publish(const ProgressState& state) {
  std::lock_guard lock(mutex_);
  state_ = state;
  ++version_;
}

Progress::Progress(std::string label, std::size_t total, bool enabled, ProgressMonitor* monitor)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && total > 0),
      tty_(::isatty(STDERR_FILENO) != 0),
      monitor_(monitor),
      groups_(1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

std::size_t Progress::add_group(std::size_t runs, double prior) {
  std::lock_guard lock(mutex_);
  groups_.insert(groups_.end() - 1, Tally{runs, 0, 0.0, 0.0, prior > 0.0 ? prior : 0.0});
  return groups_.size() - 2;
}

ProgressState Progress::state_locked(bool final) const {
  ProgressState s;
  s.label = label_;
  s.runs_total = total_;
  s.finished = final;
  s.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  Tally all;
  std::size_t planned = 0;
  for (const Tally& g : groups_) {
    all.runs += g.runs;
    all.steps += g.steps;
    all.seconds += g.seconds;
    planned += g.planned;
  }
  s.runs_done = all.runs;
  s.steps_done = all.steps;
  if (final || all.runs >= total_) {
    s.fraction = 1.0;
    s.left_s = 0.0;
    return s;
  }
  if (all.runs == 0) return s;
  // The finished part of the groups with a prior: what it cost per unit of prior.
  double prior_done = 0.0, steps_per_prior = 0.0, seconds_per_prior = 0.0;
  for (const Tally& g : groups_) {
    if (g.prior > 0.0 && g.runs > 0) {
      const double share = static_cast<double>(std::min(g.runs, g.planned)) / static_cast<double>(g.planned);
      prior_done += g.prior * share;
      steps_per_prior += g.steps;
      seconds_per_prior += g.seconds;
    }
  }
  if (prior_done > 0.0) {
    steps_per_prior /= prior_done;
    seconds_per_prior /= prior_done;
  }
  // What the unfinished runs will cost, group by group, in steps and in thread seconds.
  double steps_left = 0.0;
  double seconds_left = 0.0;
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    const Tally& g = groups_[i];
    const bool ungrouped = i + 1 == groups_.size();
    const std::size_t planned_here = ungrouped ? (total_ > planned ? total_ - planned : 0) : g.planned;
    const std::size_t left = planned_here > g.runs ? planned_here - g.runs : 0;
    if (left == 0) continue;
    if (g.runs == 0 && g.prior > 0.0 && prior_done > 0.0) {
      const double prior_left = g.prior * static_cast<double>(left) / static_cast<double>(g.planned);
      steps_left += prior_left * steps_per_prior;
      seconds_left += prior_left * seconds_per_prior;
      continue;
    }
    const Tally& basis = g.runs > 0 ? g : all;
    steps_left += static_cast<double>(left) * basis.steps / static_cast<double>(basis.runs);
    seconds_left += static_cast<double>(left) * basis.seconds / static_cast<double>(basis.runs);
  }
  s.fraction = all.steps + steps_left > 0.0 ? all.steps / (all.steps + steps_left) : 0.0;
  // Wall time per thread second so far carries the thread time left over to the wall clock.
  if (all.seconds > 0.0) {
    s.left_s = s.elapsed_s / all.seconds * seconds_left;
  } else if (s.fraction > 0.0) {
    s.left_s = s.elapsed_s * (1.0 - s.fraction) / s.fraction;
  }
  return s;
}

ProgressState Progress::state() const {
  std::lock_guard lock(mutex_);
  return state_locked(false);
}

void Progress::advance(std::size_t runs, double steps, double thread_seconds, std::size_t group) {
  ProgressState s;
  {
    std::lock_guard lock(mutex_);
    Tally& g = group < groups_.size() - 1 ? groups_[group] : groups_.back();
    g.runs += runs;
    g.steps += steps < 0.0 ? static_cast<double>(runs) : steps;
    g.seconds += std::max(0.0, thread_seconds);
    if (!enabled_ && monitor_ == nullptr) return;
    s = state_locked(false);
    const auto now = std::chrono::steady_clock::now();
    const auto tenth = static_cast<std::size_t>(s.fraction * 10.0);
    const bool due = tty_ ? now - last_print_ > std::chrono::milliseconds(200) : tenth > last_tenth_;
    if (enabled_ && due && s.runs_done < total_) {  // finish() prints the last line
      last_print_ = now;
      last_tenth_ = tenth;
      print(s);
    }
  }
  if (monitor_ != nullptr) {
    monitor_->publish(s);
    if (monitor_->cancelled()) throw Cancelled();
  }
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  const ProgressState s = state_locked(true);
  if (monitor_ != nullptr) monitor_->publish(s);
  if (enabled_) print(s);
}

void Progress::print(const ProgressState& s) {
  std::string line = fmt::format("{}: {}/{}", s.label, s.runs_done, s.runs_total);
  if (s.steps_done > static_cast<double>(s.runs_done)) line += fmt::format(", {:.3g} agent steps", s.steps_done);
  line += fmt::format(" ({:.0f}%), {:.1f} s", 100.0 * s.fraction, s.elapsed_s);
  if (!s.finished && std::isfinite(s.left_s)) {
    line += s.left_s < 10.0 ? fmt::format(", ~{:.1f} s left", s.left_s) : fmt::format(", ~{:.0f} s left", s.left_s);
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), s.finished ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace soc
