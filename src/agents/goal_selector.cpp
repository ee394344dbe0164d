#include "soc/agents/goal_selector.hpp"

#include <stdexcept>
#include <string>

namespace soc {

GoalSelector::GoalSelector(const GoalSelectorParams& p) : params_(p) {
  if (p.goals < 1) throw std::invalid_argument("goals must be >= 1");
  if (p.start < 0 || p.start >= p.goals) throw std::invalid_argument("start must be in [0, goals)");
  if (p.lowest < 0 || p.lowest >= p.goals) throw std::invalid_argument("lowest must be in [0, goals)");
  if (p.raise_after < 1) throw std::invalid_argument("raise_after must be >= 1");
  if (p.min_dwell < 0) throw std::invalid_argument("min_dwell must be >= 0");
  reset();
}

void GoalSelector::reset() noexcept {
  goal_ = params_.start;
  since_change_ = params_.min_dwell;  // the first change needs no wait
  successes_ = 0;
}

GoalChange GoalSelector::update(bool success, Regime regime) noexcept {
  ++since_change_;
  successes_ = success && regime == Regime::kControl ? successes_ + 1 : success ? successes_ : 0;
  if (since_change_ < params_.min_dwell) return GoalChange::kNone;
  if (regime == Regime::kHelpless && goal_ > params_.lowest) {
    --goal_;
    since_change_ = 0;
    successes_ = 0;
    return GoalChange::kLowered;
  }
  if (regime == Regime::kControl && successes_ >= params_.raise_after && goal_ + 1 < params_.goals) {
    ++goal_;
    since_change_ = 0;
    successes_ = 0;
    return GoalChange::kRaised;
  }
  return GoalChange::kNone;
}

}  // namespace soc
