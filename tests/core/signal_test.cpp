// The frustration signal's variants (soc::SignalParams in controller.hpp), against values computed
// by hand: the integrator fed A_o - w * delta, the lower bound, and two integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "soc/agents/q_softmax.hpp"
#include "soc/core/controller.hpp"

namespace soc {
namespace {

ControllerParams no_leak() {
  return {.frustration = {.leak = 0.0, .dt = 1.0}, .temperature = {.floor = 0.001, .scale = 1.0}};
}

TEST(Signal, DefaultsAreThePapersIntegrator) {
  ControllerParams p = no_leak();
  p.frustration.leak = 1.0;
  FrustrationController paper(p), with_td(p);
  // Without a prediction-error weight the TD error is ignored.
  EXPECT_EQ(paper.observe(0.1), with_td.observe(0.1, -7.0));
  EXPECT_DOUBLE_EQ(paper.frustration(), 0.1 * (1.0 - std::exp(-1.0)));
  EXPECT_FALSE(paper.wants_td_error());
}

TEST(Signal, PredictionErrorFeedsDisappointment) {
  ControllerParams p = no_leak();
  p.signal.prediction_error = 2.0;
  FrustrationController c(p);
  EXPECT_TRUE(c.wants_td_error());
  // x = A_o - w * delta = 0.1 - 2 * (-0.5) = 1.1; with L = 0, f = f + x.
  EXPECT_DOUBLE_EQ(c.observe(0.1, -0.5), 1.1);
  // A better outcome than expected (delta = +1): x = 0 - 2 = -2, f = -0.9.
  EXPECT_DOUBLE_EQ(c.observe(0.0, 1.0), -0.9);
  EXPECT_EQ(c.temperature(), 0.001);  // the floor
}

TEST(Signal, MinimumBoundsTheIntegrator) {
  ControllerParams p = no_leak();
  p.signal.minimum = 0.0;
  FrustrationController c(p);
  EXPECT_DOUBLE_EQ(c.observe(0.25), 0.25);
  EXPECT_DOUBLE_EQ(c.observe(0.25), 0.5);
  // The goal of prolonged non-reward: a very negative outcome brings f back to the minimum.
  EXPECT_EQ(c.observe(-1e6), 0.0);
  EXPECT_EQ(c.fast(), 0.0);
  EXPECT_DOUBLE_EQ(c.observe(0.25), 0.25);  // and it grows again from there
}

TEST(Signal, TwoIntegratorsCompareTheirAverages) {
  ControllerParams p = no_leak();
  p.frustration.leak = 1.0;
  p.signal.slow_leak = 0.5;
  FrustrationController c(p);
  EXPECT_EQ(c.frustration(), 0.0);
  // x = 1: f = (1 - e^-1) = 0.63212, g = (1 - e^-0.5) / 0.5 = 0.78694, and the signal
  // f - (0.5 / 1) g = (1 - e^-1) - (1 - e^-0.5) = e^-0.5 - e^-1 = 0.23865.
  EXPECT_NEAR(c.observe(1.0), std::exp(-0.5) - std::exp(-1.0), 1e-15);
  EXPECT_NEAR(c.fast(), 1.0 - std::exp(-1.0), 1e-15);
  EXPECT_NEAR(c.slow(), 2.0 * (1.0 - std::exp(-0.5)), 1e-15);
  EXPECT_NEAR(c.temperature(), std::exp(-0.5) - std::exp(-1.0), 1e-15);
  // x = 0: f = e^-1 (1 - e^-1) = 0.23254, g = e^-0.5 * 0.78694 = 0.47730, signal -0.00611: the
  // fast integrator forgets the good outcome first.
  EXPECT_NEAR(c.observe(0.0), std::exp(-1.0) * (1.0 - std::exp(-1.0)) - std::exp(-0.5) * (1.0 - std::exp(-0.5)),
              1e-15);
  EXPECT_EQ(c.temperature(), 0.001);
  c.reset();
  EXPECT_EQ(c.frustration(), 0.0);
  EXPECT_EQ(c.fast(), 0.0);
  EXPECT_EQ(c.slow(), 0.0);
}

TEST(Signal, TwoIntegratorsStartAtTheSameAverage) {
  ControllerParams p = no_leak();
  p.frustration = {.leak = 0.5, .dt = 1.0, .initial = 0.3};
  p.signal.slow_leak = 0.01;
  FrustrationController c(p);
  EXPECT_DOUBLE_EQ(c.slow(), 0.3 * 0.5 / 0.01);  // g0 = f0 L / L' = 15
  EXPECT_NEAR(c.frustration(), 0.0, 1e-15);
  c.observe(1.0);
  c.observe(-2.0);
  c.reset();  // back to f0 and g0, not to 0
  EXPECT_EQ(c.fast(), 0.3);
  EXPECT_DOUBLE_EQ(c.slow(), 15.0);
  EXPECT_NEAR(c.frustration(), 0.0, 1e-15);
  // Setting the signal keeps the slow integrator and moves the fast one: f = 0.7 + 0.02 * 15 = 1.
  c.set_frustration(0.7);
  EXPECT_EQ(c.frustration(), 0.7);
  EXPECT_DOUBLE_EQ(c.slow(), 15.0);
  EXPECT_DOUBLE_EQ(c.fast(), 1.0);
}

TEST(Signal, TheMinimumBoundsBothIntegrators) {
  ControllerParams p = no_leak();
  p.frustration.leak = 1.0;
  p.signal = {.minimum = -1.0, .slow_leak = 0.5};
  FrustrationController c(p);
  // x = -3: f = (1 - e^-1) * -3 = -1.896 and g = 2 (1 - e^-0.5) * -3 = -2.361, both clamped to -1;
  // the signal is -1 - 0.5 * -1 = -0.5.
  EXPECT_DOUBLE_EQ(c.observe(-3.0), -0.5);
  EXPECT_EQ(c.fast(), -1.0);
  EXPECT_EQ(c.slow(), -1.0);
  // x = 1 from there: f = -e^-1 + (1 - e^-1) = 1 - 2 e^-1, g = -e^-0.5 + 2 (1 - e^-0.5) = 2 - 3 e^-0.5.
  EXPECT_NEAR(c.observe(1.0), (1.0 - 2.0 * std::exp(-1.0)) - 0.5 * (2.0 - 3.0 * std::exp(-0.5)), 1e-15);
}

TEST(Signal, TwoIntegratorsRiseWhenOutcomesGetWorse) {
  ControllerParams p = no_leak();
  p.frustration.leak = 0.5;
  p.signal.slow_leak = 0.01;
  FrustrationController c(p);
  // A long steady spell of x = -0.1: f -> -0.1 / 0.5 = -0.2 and g -> -0.1 / 0.01 = -10, so the
  // signal f - 0.02 g -> 0 (after 3000 steps g is within 10 e^-30 of its fixed point).
  for (int i = 0; i < 3000; ++i) c.observe(-0.1);
  EXPECT_NEAR(c.frustration(), 0.0, 1e-9);
  // Then a worse outcome (x = 0.5): f moves by (1 - e^-0.5) / 0.5 * (0.5 + 0.5 * 0.2) = 0.47216
  // and g by (1 - e^-0.01) / 0.01 * (0.5 + 0.01 * 10) = 0.59701, so the signal rises by
  // 0.47216 - 0.02 * 0.59701 = 0.46022.
  c.observe(0.5);
  const double df = (1.0 - std::exp(-0.5)) / 0.5 * 0.6;
  const double dg = (1.0 - std::exp(-0.01)) / 0.01 * 0.6;
  EXPECT_NEAR(c.frustration(), df - 0.02 * dg, 1e-9);
  EXPECT_NEAR(c.temperature(), df - 0.02 * dg, 1e-9);
}

TEST(Signal, RejectsBadParametersNamingThem) {
  auto message = [](const ControllerParams& p) {
    try {
      FrustrationController c(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ControllerParams p = no_leak();
  p.signal.prediction_error = -1.0;
  EXPECT_NE(message(p).find("prediction_error"), std::string::npos) << message(p);
  p = no_leak();
  p.signal.prediction_error = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(p).find("prediction_error"), std::string::npos);
  p = no_leak();
  p.signal.minimum = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p).find("minimum"), std::string::npos);
  p = no_leak();
  p.signal.minimum = 1.0;  // above the initial 0
  EXPECT_NE(message(p).find("minimum"), std::string::npos);
  p = no_leak();
  p.frustration.leak = 1.0;
  p.signal.slow_leak = 1.0;  // not slower than the fast one
  EXPECT_NE(message(p).find("slow_leak"), std::string::npos) << message(p);
  p.signal.slow_leak = 0.0;  // a slow integrator that never forgets has no average
  EXPECT_NE(message(p).find("slow_leak"), std::string::npos);
  p.signal.slow_leak = 0.5;
  EXPECT_EQ(message(p), "");
  // The slow integrator's start f0 L / L' below the minimum: f0 = -1 = minimum, g0 = -2.
  p.frustration.initial = -1.0;
  p.signal.minimum = -1.0;
  EXPECT_NE(message(p).find("slow_leak"), std::string::npos) << message(p);
  EXPECT_NE(message(p).find("below minimum"), std::string::npos) << message(p);
  // A start the integrator cannot hold: f0 L / L' overflows.
  p = no_leak();
  p.frustration = {.leak = 1.0, .dt = 1.0, .initial = 1e300};
  p.signal.slow_leak = 1e-300;
  EXPECT_NE(message(p).find("not finite"), std::string::npos) << message(p);
  // An invalid leak is reported as the leak's error, not as slow_leak's.
  p = no_leak();
  p.frustration.leak = -1.0;
  p.signal.slow_leak = 0.5;
  EXPECT_EQ(message(p).find("slow_leak"), std::string::npos) << message(p);
  EXPECT_NE(message(p).find("leak"), std::string::npos) << message(p);
}

TEST(Signal, TheAgentFeedsItsTdError) {
  QSoftmaxSpec s;
  s.controller = no_leak();
  s.controller->signal.prediction_error = 1.0;
  s.outcomes = {0.0, 0.0, 0.0};
  QSoftmaxAgent agent(s, 2, 4);
  // A bump in state 0 with Q = 0: delta = -0.5 + 0.99 * 0 - 0 = -0.5, x = 0.5, f = 0.5.
  agent.observe({.state = 0, .action = 1, .reward = -0.5, .next_state = 0, .terminated = false, .event = 1});
  EXPECT_DOUBLE_EQ(agent.frustration(), 0.5);
  EXPECT_DOUBLE_EQ(agent.q().value(0, 1), -0.5);
  // The goal, worth 10 where nothing was expected: delta = 10, x = -10, f = -9.5.
  agent.observe({.state = 0, .action = 0, .reward = 10.0, .next_state = 1, .terminated = true, .event = 2});
  EXPECT_DOUBLE_EQ(agent.frustration(), -9.5);
  // The same goal again: expected now (delta = 0), f unchanged.
  agent.observe({.state = 0, .action = 0, .reward = 10.0, .next_state = 1, .terminated = true, .event = 2});
  EXPECT_DOUBLE_EQ(agent.frustration(), -9.5);
}

// A controller that restores another's state continues exactly as it would: both integrators, the
// signal and the classifier (elation included).
TEST(ControllerState, RestoredControllerContinuesExactly) {
  ControllerParams p;
  p.frustration.leak = 0.5;
  p.signal.slow_leak = 0.1;
  p.regimes.elation_drop = 0.5;
  p.regimes.elation_after = 2;
  FrustrationController a(p);
  for (double x : {3.0, 3.0, 3.0, 3.0, -20.0}) a.observe(x);
  FrustrationController b(p);
  b.restore(a.state());
  EXPECT_EQ(b.frustration(), a.frustration());
  EXPECT_EQ(b.regime(), a.regime());
  for (double x : {0.0, -1.0, 4.0, 4.0, 4.0, -30.0, 0.0}) {
    EXPECT_EQ(b.observe(x), a.observe(x));
    EXPECT_EQ(b.regime(), a.regime());
  }
  FrustrationController::State bad = a.state();
  bad.regimes.above_helpless = -1;
  EXPECT_THROW(b.restore(bad), std::invalid_argument);
  bad = a.state();
  bad.fast = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(b.restore(bad), std::invalid_argument);
}

}  // namespace
}  // namespace soc
