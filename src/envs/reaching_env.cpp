#include "soc/envs/reaching_env.hpp"

#include <algorithm>

#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "soc/envs/infant_protocol.hpp"

namespace soc {

ReachingEnv::ReachingEnv(const ReachingEnvParams& params) : params_(params) {
  if (params.distances.empty()) throw std::invalid_argument("distances must not be empty");
  // An episode's trial order is drawn up front: at most 10^8 trials.
  if (params.repeats < 1) throw std::invalid_argument("repeats must be >= 1");
  if (static_cast<double>(params.repeats) * static_cast<double>(params.distances.size()) > 1e8) {
    throw std::invalid_argument(fmt::format("repeats x distances = {} trials; at most 10^8",
                                            static_cast<double>(params.repeats) * static_cast<double>(params.distances.size())));
  }
  const Body body(params.body);
  for (double d : params.distances) {
    if (!(d > 0.0)) throw std::invalid_argument(fmt::format("distances must be > 0, got {}", d));
    reachable_.push_back(body.solve_distance(d).reached() ? 1 : 0);
  }
}

const OutcomeEvents& reaching_outcome_events() {
  static const OutcomeEvents events{{"failure", "success", "no_reach"}, {0.3, 0.0, 0.0}};
  return events;
}

void ReachingEnv::draw_block() {
  std::vector<int> block(params_.distances.size());
  std::iota(block.begin(), block.end(), 0);
  if (params_.shuffled) shuffle(block, *rng_);
  order_.insert(order_.end(), block.begin(), block.end());
}

void ReachingEnv::restore(const State& s, Rng& rng) {
  const auto n = static_cast<int>(params_.distances.size());
  const auto drawn = static_cast<int>(s.order.size());
  if (drawn % n != 0 || drawn > trials() || (s.started && drawn == 0) || (!s.started && (drawn != 0 || s.next != 0))) {
    throw std::invalid_argument(fmt::format("a reaching state's trial order has {} entries; it must be whole blocks of {}, "
                                            "at most {}, some once started", drawn, n, trials()));
  }
  for (int b = 0; b < drawn; b += n) {  // each block a permutation of the distances
    std::vector<int> block(s.order.begin() + b, s.order.begin() + b + n);
    std::sort(block.begin(), block.end());
    for (int i = 0; i < n; ++i) {
      if (block[static_cast<std::size_t>(i)] != i) {
        throw std::invalid_argument("a reaching state's trial order is not a permutation of the distances, block by block");
      }
    }
  }
  // Started, the next trial's block is drawn (next < drawn), or the episode is over (next = drawn = trials).
  const bool next_ok = !s.started ? s.next == 0
                                   : (s.next >= drawn - n && s.next < drawn) || (s.next == drawn && drawn == trials());
  if (!next_ok) {
    throw std::invalid_argument(fmt::format("a reaching state's next trial {} is outside the {} drawn", s.next, drawn));
  }
  order_ = s.order;
  next_ = s.next;
  started_ = s.started;
  rng_ = &rng;
}

int ReachingEnv::reset(Rng& rng) {
  rng_ = &rng;
  order_.clear();
  order_.reserve(static_cast<std::size_t>(trials()));
  draw_block();
  next_ = 0;
  started_ = true;
  return order_.front();
}

ReachingStep ReachingEnv::step(int action) {
  if (!started_ || next_ >= trials()) {
    throw std::logic_error("ReachingEnv::step called before reset() or after the episode ended");
  }
  if (action != 0 && action != 1) throw std::invalid_argument(fmt::format("action must be 0 or 1, got {}", action));
  const int obs = order_[static_cast<std::size_t>(next_)];
  ReachingStep s;
  s.distance = params_.distances[static_cast<std::size_t>(obs)];
  s.reached_for = action == 1;
  s.success = s.reached_for && reachable_[static_cast<std::size_t>(obs)] != 0;
  s.reward = s.success ? 1.0 : 0.0;
  s.event = !s.reached_for ? ReachingEvent::kNoReach : s.success ? ReachingEvent::kSuccess : ReachingEvent::kFailure;
  ++next_;
  s.terminated = next_ >= trials();
  // The next block's order is drawn when its first trial is due, after whatever the agent drew
  // for the trial just played.
  if (!s.terminated && next_ == static_cast<int>(order_.size())) draw_block();
  s.observation = s.terminated ? obs : order_[static_cast<std::size_t>(next_)];
  return s;
}

}  // namespace soc
