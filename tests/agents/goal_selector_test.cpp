#include "soc/agents/goal_selector.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

constexpr Regime C = Regime::kControl;
constexpr Regime F = Regime::kFrustrated;
constexpr Regime H = Regime::kHelpless;

TEST(GoalSelector, LowersInHelplessnessAndRaisesAfterARecordOfSuccess) {
  GoalSelector g({.goals = 3, .start = 2, .raise_after = 3, .min_dwell = 0});
  EXPECT_EQ(g.update(false, F), GoalChange::kNone);
  EXPECT_EQ(g.current(), 2);
  EXPECT_EQ(g.update(false, H), GoalChange::kLowered);
  EXPECT_EQ(g.current(), 1);
  EXPECT_EQ(g.update(false, H), GoalChange::kLowered);
  EXPECT_EQ(g.current(), 0);
  EXPECT_EQ(g.update(false, H), GoalChange::kNone);  // nothing easier
  EXPECT_EQ(g.current(), 0);
  // Successes count only in control; a failure resets the record.
  g.update(true, C);
  g.update(true, F);
  g.update(true, C);
  EXPECT_EQ(g.current(), 0);
  g.update(false, C);
  g.update(true, C);
  g.update(true, C);
  EXPECT_EQ(g.current(), 0);
  EXPECT_EQ(g.update(true, C), GoalChange::kRaised);
  EXPECT_EQ(g.current(), 1);
}

TEST(GoalSelector, HysteresisHoldsAGoalAfterAChange) {
  GoalSelector g({.goals = 3, .start = 2, .raise_after = 1, .min_dwell = 5});
  EXPECT_EQ(g.update(false, H), GoalChange::kLowered);  // the first change needs no wait
  // Four more updates in helplessness: held.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g.update(false, H), GoalChange::kNone) << i;
  EXPECT_EQ(g.current(), 1);
  EXPECT_EQ(g.update(false, H), GoalChange::kLowered);  // the fifth update since the change
  EXPECT_EQ(g.current(), 0);
  // A success right after the change does not raise it back at once.
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g.update(true, C), GoalChange::kNone) << i;
  EXPECT_EQ(g.update(true, C), GoalChange::kRaised);
  EXPECT_EQ(g.current(), 1);
}

TEST(GoalSelector, RespectsItsLowestGoalAndValidates) {
  GoalSelector g({.goals = 4, .start = 3, .raise_after = 1, .min_dwell = 0, .lowest = 2});
  g.update(false, H);
  g.update(false, H);
  g.update(false, H);
  EXPECT_EQ(g.current(), 2);
  g.reset();
  EXPECT_EQ(g.current(), 3);
  EXPECT_THROW(GoalSelector({.goals = 0}), std::invalid_argument);
  EXPECT_THROW(GoalSelector({.goals = 2, .start = 2}), std::invalid_argument);
  EXPECT_THROW(GoalSelector({.goals = 2, .raise_after = 0}), std::invalid_argument);
  EXPECT_THROW(GoalSelector({.goals = 2, .min_dwell = -1}), std::invalid_argument);
}

}  // namespace
}  // namespace soc
