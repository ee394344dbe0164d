#include "soc/agents/q_softmax.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "soc/envs/maze.hpp"

namespace soc {
namespace {

QSoftmaxSpec frustration_spec() {
  QSoftmaxSpec s;
  s.controller = ControllerParams{.frustration = {.leak = 1.0}, .temperature = {.floor = 0.001, .scale = 1.0}};
  s.outcomes = {0.1, -0.5, 10.0};
  return s;
}

TEST(QSoftmaxAgent, FrustrationAgentFeedsEventOutcomesToItsIntegrator) {
  QSoftmaxAgent agent(frustration_spec(), 4, 4);
  EXPECT_EQ(agent.temperature(), 0.001);  // f = 0: the floor
  agent.observe({.state = 0, .action = 1, .reward = 0.0, .next_state = 1, .terminated = false, .event = 0});
  EXPECT_DOUBLE_EQ(agent.frustration(), 0.06321205588285576);  // a move: A_o = 0.1
  EXPECT_DOUBLE_EQ(agent.temperature(), 0.06321205588285576);
  agent.observe({.state = 1, .action = 0, .reward = -0.5, .next_state = 1, .terminated = false, .event = 1});
  EXPECT_DOUBLE_EQ(agent.frustration(), -0.29280586362079586);  // a bump: A_o = -0.5
  EXPECT_EQ(agent.temperature(), 0.001);
  EXPECT_DOUBLE_EQ(agent.q().value(1, 0), -0.5);  // -0.5 + 0.99 * max Q(1,.) = -0.5 + 0
  EXPECT_TRUE(agent.regime().has_value());
  agent.reset();
  EXPECT_EQ(agent.frustration(), 0.0);
  EXPECT_EQ(agent.q().value(1, 0), 0.0);
}

TEST(QSoftmaxAgent, AnnealedAgentCountsItsSteps) {
  QSoftmaxSpec s;
  s.temperature = {.kind = TemperatureKind::kAnnealed, .tau0 = 9.0, .decay = 0.9, .floor = 0.05};
  QSoftmaxAgent agent(s, 2, 2);
  EXPECT_EQ(agent.temperature(), 9.0);
  agent.observe({0, 0, 0.0, 1, false, 0});
  EXPECT_DOUBLE_EQ(agent.temperature(), 8.1);
  EXPECT_TRUE(std::isnan(agent.frustration()));
  EXPECT_FALSE(agent.regime().has_value());
}

TEST(QSoftmaxAgent, FrustrationCanScaleTheLearningRate) {
  QSoftmaxSpec s = frustration_spec();
  s.controller->learning_rate = {.kind = LearningRateKind::kFrustration, .alpha = 1.0, .k = 2.0};
  QSoftmaxAgent agent(s, 2, 2);
  // f = 0 at the start: E_f = 0, nothing is learned from the first transition.
  agent.observe({0, 0, 10.0, 1, true, 2});
  EXPECT_EQ(agent.q().value(0, 0), 0.0);
  // Now f = 6.32 (the goal outcome): alpha = E_f(6.32) = 0.9576.
  agent.observe({0, 0, 10.0, 1, true, 2});
  EXPECT_NEAR(agent.q().value(0, 0), 10.0 * -std::expm1(-6.321205588285577 / 2.0), 1e-12);
}

TEST(QSoftmaxAgent, ActsGreedilyAtTheFloor) {
  QSoftmaxAgent agent(frustration_spec(), 1, 4);
  agent.observe({0, 2, 10.0, 0, true, 1});  // Q(0,2) = 10, f < 0: tau = floor
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(agent.act(0, rng), 2);
}

}  // namespace
}  // namespace soc
