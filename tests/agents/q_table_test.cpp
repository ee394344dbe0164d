#include "soc/agents/q_table.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(QTable, PaperBackupForAMove) {
  QTable q(3, 4);
  // Give state 1 the values {0, 5, 2, 0} by terminal backups (alpha = 1 copies the target).
  q.backup(1, 1, 5.0, 0, true);
  q.backup(1, 2, 2.0, 0, true);
  EXPECT_EQ(q.max(1), 5.0);
  EXPECT_DOUBLE_EQ(q.backup(0, 3, 0.0, 1, false), 4.95);  // 0 + 0.99 * 5
  EXPECT_DOUBLE_EQ(q.value(0, 3), 4.95);
}

TEST(QTable, PaperBackupForABumpAndTheGoal) {
  QTable q(2, 4);
  for (int a = 0; a < 4; ++a) q.backup(0, a, 1.0 + a, 0, true);  // Q(0,.) = {1, 2, 3, 4}
  // A bump leaves the agent in place: Q(s,a) = -0.5 + 0.99 * max Q(s,.).
  EXPECT_DOUBLE_EQ(q.backup(0, 0, -0.5, 0, false), 3.46);
  // The move into the goal: Q = 10, no bootstrap.
  EXPECT_EQ(q.backup(1, 2, 10.0, 0, true), 10.0);
}

TEST(QTable, StandardAlphaForm) {
  QTable q(2, 2, {.gamma = 0.99, .alpha = 0.5});
  q.backup(1, 0, 10.0, 0, true);                           // 0 + 0.5 (10 - 0) = 5
  EXPECT_DOUBLE_EQ(q.backup(0, 1, 0.0, 1, false), 2.475);  // 0 + 0.5 (0.99 * 5 - 0)
  EXPECT_DOUBLE_EQ(q.backup(0, 1, 0.0, 1, false), 3.7125); // 2.475 + 0.5 (4.95 - 2.475)
  q.set_learning_rate(1.0);
  EXPECT_DOUBLE_EQ(q.backup(0, 1, 0.0, 1, false), 4.95);
}

TEST(QTable, StartsAtInitialAndResets) {
  QTable q(2, 3, {.initial = 0.0});
  for (double v : q.row(1)) EXPECT_EQ(v, 0.0);
  q.backup(1, 1, 3.0, 0, true);
  q.reset();
  EXPECT_EQ(q.value(1, 1), 0.0);
}

TEST(QTable, RejectsBadParameters) {
  EXPECT_THROW(QTable(0, 4), std::invalid_argument);
  EXPECT_THROW(QTable(4, 4, {.gamma = 1.5}), std::invalid_argument);
  EXPECT_THROW(QTable(4, 4, {.alpha = 0.0}), std::invalid_argument);
  QTable q(1, 1);
  EXPECT_THROW(q.set_learning_rate(2.0), std::invalid_argument);
}

}  // namespace
}  // namespace soc
