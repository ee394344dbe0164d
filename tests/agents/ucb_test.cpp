// The count-based agent (agents/ucb.hpp), step by step against hand-computed scores.
#include "soc/agents/ucb.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(Ucb, TriesEachActionThenMaximisesValuePlusBonus) {
  UcbAgent a({.q = {.gamma = 0.9, .alpha = 1.0}, .c = 2.0}, 1, 2);
  Rng rng(3);
  EXPECT_TRUE(std::isinf(a.score(0, 0)) && std::isinf(a.score(0, 1)));
  a.observe({0, 0, 1.0, 0, true, 0});  // Q(0,0) = 1, N(0) = 1, N(0,0) = 1
  EXPECT_EQ(a.act(0, rng), 1);          // the untried action
  a.observe({0, 1, 0.5, 0, true, 0});  // Q(0,1) = 0.5, N(0) = 2
  // 1 + 2 sqrt(ln 2 / 1) = 2.6651 against 0.5 + 2 sqrt(ln 2 / 1) = 2.1651.
  EXPECT_DOUBLE_EQ(a.score(0, 0), 1.0 + 2.0 * std::sqrt(std::log(2.0)));
  EXPECT_EQ(a.act(0, rng), 0);
  a.observe({0, 0, 1.0, 0, true, 0});  // N(0) = 3, N(0,0) = 2
  // 1 + 2 sqrt(ln 3 / 2) = 2.4823 against 0.5 + 2 sqrt(ln 3 / 1) = 2.5963: the less tried one.
  EXPECT_DOUBLE_EQ(a.score(0, 0), 1.0 + 2.0 * std::sqrt(std::log(3.0) / 2.0));
  EXPECT_DOUBLE_EQ(a.score(0, 1), 0.5 + 2.0 * std::sqrt(std::log(3.0)));
  EXPECT_EQ(a.act(0, rng), 1);
  EXPECT_EQ(a.visits(0), 3);
  EXPECT_EQ(a.tries(0, 0), 2);
}

TEST(Ucb, BacksUpLikeQLearning) {
  UcbAgent a({.q = {.gamma = 0.9, .alpha = 0.5}, .c = 1.0}, 2, 2);
  a.observe({1, 0, 10.0, 1, true, 0});   // Q(1,0) = 0.5 * 10 = 5
  a.observe({0, 1, -1.0, 1, false, 0});  // Q(0,1) = 0.5 * (-1 + 0.9 * 5) = 1.75
  EXPECT_DOUBLE_EQ(a.q().value(1, 0), 5.0);
  EXPECT_DOUBLE_EQ(a.q().value(0, 1), 0.5 * (-1.0 + 0.9 * 5.0));
  a.reset();
  EXPECT_EQ(a.visits(0), 0);
  EXPECT_EQ(a.q().value(0, 1), 0.0);
}

TEST(Ucb, UntriedActionsShareTheFirstChoice) {
  std::array<int, 4> n{};
  Rng rng(5);
  UcbAgent a({.c = 1.0}, 1, 4);
  for (int i = 0; i < 8000; ++i) ++n[static_cast<std::size_t>(a.act(0, rng))];
  for (int k : n) EXPECT_NEAR(k, 2000, 200);
}

TEST(Ucb, RejectsANegativeBonus) { EXPECT_THROW(UcbAgent({.c = -1.0}, 1, 2), std::invalid_argument); }

}  // namespace
}  // namespace soc
