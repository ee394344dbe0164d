#pragma once
// Goal choice driven by the sense of control (paper, "Learned helplessness"; DESIGN 1.4).
//
// Goals are ordered by difficulty, 0 the easiest. The selector follows the regime
// classifier of the agent's frustration:
//
//   in helpless                       -> lower the goal by one level ("select a less
//                                        challenging goal", "lower its expectations")
//   in control after `raise_after`    -> raise the goal by one level (regain the
//   consecutive successes                challenge once control is back)
//
// Hysteresis: after any change the goal is held for at least `min_dwell` updates,
// and the success record restarts, so a goal is not dropped and re-taken at every
// step of a noisy trace. It works with any agent and any notion of goal: call
// update() once per attempt with its outcome and the current regime.
//
//   soc::GoalSelector goals({.goals = 4, .start = 3, .raise_after = 10, .min_dwell = 20});
//   for (...) {
//     bool ok = attempt(goal_distance[goals.current()]);
//     controller.observe(ok ? success_outcome : failure_outcome);
//     if (goals.update(ok, controller.regime()) != GoalChange::kNone) { /* new goal: new expectation */ }
//   }
//
//   parameter   | meaning                                            | valid
//   ------------+----------------------------------------------------+----------------
//   goals       | number of difficulty levels                        | >= 1
//   start       | the level to begin with                            | [0, goals)
//   raise_after | successes in control before raising (a failure     | >= 1
//               | resets the count; successes outside control don't  |
//               | count)                                             |
//   min_dwell   | updates a goal is held after a change              | >= 0
//   lowest      | the easiest level the selector may lower to        | [0, goals)
#include <cstdint>

#include "soc/core/regime.hpp"

namespace soc {

struct GoalSelectorParams {
  int goals = 1;
  int start = 0;
  int raise_after = 10;
  int min_dwell = 20;
  int lowest = 0;
};

enum class GoalChange : std::uint8_t { kNone, kLowered, kRaised };

class GoalSelector {
 public:
  /// Throws std::invalid_argument naming the bad parameter.
  explicit GoalSelector(const GoalSelectorParams& params);

  [[nodiscard]] int current() const noexcept { return goal_; }
  /// Records an attempt at the current goal; returns what changed.
  GoalChange update(bool success, Regime regime) noexcept;
  void reset() noexcept;
  [[nodiscard]] const GoalSelectorParams& params() const noexcept { return params_; }

 private:
  GoalSelectorParams params_;
  int goal_ = 0;
  int since_change_ = 0;  // updates since the last change
  int successes_ = 0;     // consecutive successes in control at this goal
};

}  // namespace soc
