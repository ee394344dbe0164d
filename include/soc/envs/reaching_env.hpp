#pragma once
// The reaching task as a step-by-step environment in the Gymnasium convention: the
// trials soc reaching plays (a session an episode), for agents of one's own and the
// Python bindings. An episode is one session: each distance presented `repeats` times,
// in blocks of every distance, shuffled within each block when `shuffled`. The
// observation is the index of the distance presented; the action is 0 (do not reach)
// or 1 (reach); the know-how module (envs/body.hpp) decides whether a reach succeeds,
// and a success is rewarded 1. The episode terminates after the last trial.
//
// A block's order is drawn from the stream given to reset() when its first trial is
// due: the first at reset(), each next one in the step() that ends the block before
// it. An agent that draws from the same stream before each step (soc reaching's
// learner does) therefore interleaves its draws with the blocks' in the order of the
// trials; the stream must outlive the episode.
#include <vector>

#include "soc/core/outcomes.hpp"
#include "soc/core/random.hpp"
#include "soc/envs/body.hpp"

namespace soc {

struct ReachingEnvParams {
  BodyParams body{};
  std::vector<double> distances = {30, 37, 47, 60, 70};
  int repeats = 6;
  bool shuffled = true;
};

/// The reaching task's outcome events by index (failure, success, no_reach: a failed reach, a
/// successful one, a trial without a reach) and the outcome A_o of each in soc reaching's
/// configuration (0.3, 0, 0; docs/model.md).
const OutcomeEvents& reaching_outcome_events();
enum class ReachingEvent : int { kFailure = 0, kSuccess = 1, kNoReach = 2 };

struct ReachingStep {
  int observation = 0;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool reached_for = false;
  bool success = false;
  double distance = 0.0;  ///< of the trial just played
  ReachingEvent event = ReachingEvent::kNoReach;
};

class ReachingEnv {
 public:
  /// Throws std::invalid_argument naming a bad parameter.
  explicit ReachingEnv(const ReachingEnvParams& params);

  /// Starts a session; the trial order is drawn from `rng`, a block at a time (above), so `rng`
  /// must outlive the episode. Returns the first observation.
  int reset(Rng& rng);
  /// Plays the current trial; throws std::logic_error after the episode ended.
  ReachingStep step(int action);

  [[nodiscard]] int observations() const noexcept { return static_cast<int>(params_.distances.size()); }
  [[nodiscard]] int actions() const noexcept { return 2; }
  [[nodiscard]] const OutcomeEvents& events() const noexcept { return reaching_outcome_events(); }
  /// Trials of an episode: repeats x distances.
  [[nodiscard]] int trials() const noexcept {
    return params_.repeats * static_cast<int>(params_.distances.size());
  }
  [[nodiscard]] int trial() const noexcept { return next_; }
  [[nodiscard]] bool reachable(int observation) const { return reachable_.at(static_cast<std::size_t>(observation)) != 0; }
  [[nodiscard]] const ReachingEnvParams& params() const noexcept { return params_; }

  /// Where the episode is (a checkpoint): the trial orders drawn so far, the next trial, whether an
  /// episode has started. restore() continues it with the stream `rng` (which must be in the state
  /// the original's was, and outlive the episode); std::invalid_argument for an impossible state.
  struct State {
    std::vector<int> order;
    int next = 0;
    bool started = false;
  };
  [[nodiscard]] State state() const { return {order_, next_, started_}; }
  void restore(const State& s, Rng& rng);

 private:
  ReachingEnvParams params_;
  void draw_block();

  std::vector<std::uint8_t> reachable_;
  std::vector<int> order_;  // the blocks drawn so far
  Rng* rng_ = nullptr;      // the episode's stream
  int next_ = 0;
  bool started_ = false;
};

}  // namespace soc
