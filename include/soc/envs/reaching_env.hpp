#pragma once
// The reaching task as a step-by-step environment in the Gymnasium convention,
// for agents of one's own (and the Python bindings). An episode is one session:
// each distance presented `repeats` times, shuffled within each block when
// `shuffled`. The observation is the index of the distance presented; the action
// is 0 (do not reach) or 1 (reach); the know-how module (envs/body.hpp) decides
// whether a reach succeeds, and a success is rewarded 1. The episode terminates
// after the last trial.
#include <vector>

#include "soc/core/random.hpp"
#include "soc/envs/body.hpp"

namespace soc {

struct ReachingEnvParams {
  BodyParams body{};
  std::vector<double> distances = {30, 37, 47, 60, 70};
  int repeats = 6;
  bool shuffled = true;
};

struct ReachingStep {
  int observation = 0;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool reached_for = false;
  bool success = false;
  double distance = 0.0;  ///< of the trial just played
};

class ReachingEnv {
 public:
  /// Throws std::invalid_argument naming a bad parameter.
  explicit ReachingEnv(const ReachingEnvParams& params);

  /// Starts a session; the trial order is drawn from `rng`. Returns the first observation.
  int reset(Rng& rng);
  /// Plays the current trial; throws std::logic_error after the episode ended.
  ReachingStep step(int action);

  [[nodiscard]] int observations() const noexcept { return static_cast<int>(params_.distances.size()); }
  [[nodiscard]] int actions() const noexcept { return 2; }
  [[nodiscard]] int trials() const noexcept { return static_cast<int>(order_.size()); }
  [[nodiscard]] int trial() const noexcept { return next_; }
  [[nodiscard]] bool reachable(int observation) const { return reachable_.at(static_cast<std::size_t>(observation)) != 0; }
  [[nodiscard]] const ReachingEnvParams& params() const noexcept { return params_; }

 private:
  ReachingEnvParams params_;
  std::vector<std::uint8_t> reachable_;
  std::vector<int> order_;
  int next_ = 0;
  bool started_ = false;
};

}  // namespace soc
