#include "soc/envs/body.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "soc/core/random.hpp"

namespace soc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Body, ForwardKinematicsOfEverySolutionLandsOnTheTarget) {
  const Body body;
  int reached = 0;
  for (double x = -10.0; x <= 60.0; x += 0.37) {
    for (double y = -20.0; y <= 60.0; y += 0.53) {
      const ReachSolution s = body.solve({x, y});
      ASSERT_TRUE(std::isfinite(s.lean) && std::isfinite(s.shoulder) && std::isfinite(s.elbow)) << x << "," << y;
      if (!s.reached()) continue;
      ++reached;
      const Point h = body.hand(s.lean, s.shoulder, s.elbow);
      ASSERT_NEAR(h.x, x, 1e-9) << x << "," << y;
      ASSERT_NEAR(h.y, y, 1e-9) << x << "," << y;
      const BodyParams& p = body.params();
      ASSERT_GE(s.lean, p.lean_min - 1e-9);
      ASSERT_LE(s.lean, p.lean_max + 1e-9);
      ASSERT_GE(s.shoulder, p.shoulder_min - 1e-9);
      ASSERT_LE(s.shoulder, p.shoulder_max + 1e-9);
      ASSERT_GE(s.elbow, p.elbow_min - 1e-9);
      ASSERT_LE(s.elbow, p.elbow_max + 1e-9);
    }
  }
  EXPECT_GT(reached, 1000);
  // At the edge of the reach the arm is nearly straight, where the law of cosines is ill-conditioned.
  for (double h = -10.0; h <= 40.0; h += 2.5) {
    BodyParams p;
    p.object_height = h;
    const Body edge(p);
    const double d = edge.max_reach();
    ASSERT_TRUE(std::isfinite(d)) << h;
    for (double x : {d - 1e-7, d - 1e-10}) {
      const ReachSolution s = edge.solve({x, h});
      ASSERT_TRUE(s.reached()) << x << "," << h;
      const Point hand = edge.hand(s.lean, s.shoulder, s.elbow);
      EXPECT_NEAR(hand.x, x, 1e-9) << h;
      EXPECT_NEAR(hand.y, h, 1e-9) << h;
    }
  }
}

TEST(Body, PrefersTheMostUprightPosture) {
  const Body body;
  EXPECT_EQ(body.solve_distance(30.0).lean, 0.0);  // within reach sitting straight
  const ReachSolution s = body.solve_distance(47.0);
  ASSERT_TRUE(s.reached());
  EXPECT_GT(s.lean, 0.0);
  // The arm is straight at the least lean that reaches: any less and it falls short.
  EXPECT_NEAR(s.elbow, 0.0, 1e-6);
}

TEST(Body, ReachBoundaryMatchesTheClosedForm) {
  const Body body;
  const BodyParams& p = body.params();
  // At full lean with a straight arm: x = T sin(lean_max) + sqrt((L1 + L2)^2 - (h - T cos(lean_max))^2).
  const double arm = p.upper_arm + p.forearm;
  const double expected = p.torso * std::sin(p.lean_max * kDeg) +
                          std::sqrt(arm * arm - std::pow(p.object_height - p.torso * std::cos(p.lean_max * kDeg), 2));
  EXPECT_NEAR(body.max_reach(), expected, 1e-8);
  EXPECT_NEAR(expected, 51.598, 1e-3);
  // The study's distances: 30, 37, 47 cm reachable; 60 and 70 cm too far.
  for (double d : {30.0, 37.0, 47.0}) EXPECT_TRUE(body.solve_distance(d).reached()) << d;
  for (double d : {60.0, 70.0}) EXPECT_EQ(body.solve_distance(d).outcome, ReachOutcome::kTooFar) << d;
  EXPECT_TRUE(body.solve_distance(expected - 1e-6).reached());
  EXPECT_FALSE(body.solve_distance(expected + 1e-6).reached());
}

TEST(Body, AWalkingStepExtendsTheReach) {
  BodyParams walking;
  walking.step = 15.0;
  const Body body(walking);
  EXPECT_NEAR(body.max_reach(), Body().max_reach() + 15.0, 1e-8);
  EXPECT_TRUE(body.solve_distance(60.0).reached());
  EXPECT_FALSE(body.solve_distance(70.0).reached());
  const ReachSolution s = body.solve_distance(60.0);
  const Point h = body.hand(s.lean, s.shoulder, s.elbow);
  EXPECT_NEAR(h.x, 60.0, 1e-9);
}

TEST(Body, ReportsWhyATargetIsOutOfReach) {
  const Body body;
  EXPECT_EQ(body.solve({200.0, 20.0}).outcome, ReachOutcome::kTooFar);
  EXPECT_EQ(body.solve({0.0, -80.0}).outcome, ReachOutcome::kTooFar);
  // A tight shoulder range that excludes every posture reaching the target: a joint limit.
  BodyParams tight;
  tight.shoulder_min = 100.0;
  tight.shoulder_max = 110.0;
  EXPECT_EQ(Body(tight).solve({40.0, 20.0}).outcome, ReachOutcome::kJointLimit);
  // With a stiff elbow (at most 10 degrees of flexion) a target near the shoulder is too close.
  BodyParams stiff;
  stiff.elbow_max = 10.0;
  stiff.lean_max = 0.0;
  EXPECT_EQ(Body(stiff).solve({0.0, 25.0 + 5.0}).outcome, ReachOutcome::kTooClose);
}

TEST(Body, RejectsBadDimensionsAndLimits) {
  auto bad = [](auto mutate) {
    BodyParams p;
    mutate(p);
    return p;
  };
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.torso = -1.0; })), std::invalid_argument);
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.forearm = 0.0; })), std::invalid_argument);
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.lean_min = 50.0; })), std::invalid_argument);
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.elbow_max = 200.0; })), std::invalid_argument);
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.shoulder_min = 10.0, p.shoulder_max = 0.0; })), std::invalid_argument);
  EXPECT_THROW(Body(bad([](BodyParams& p) { p.step = -5.0; })), std::invalid_argument);
  try {
    Body(bad([](BodyParams& p) { p.upper_arm = -2.0; }));
    ADD_FAILURE() << "no error for a negative upper arm";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("upper_arm"), std::string::npos);
  }
}

// Completeness: wherever a coarse brute-force search over the lean finds a posture that
// reaches the target with a margin of 1 degree on every limit, solve() must find one too.
TEST(Body, FindsEveryPostureABruteForceSearchFinds) {
  Rng rng(2024);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    BodyParams p;
    p.torso = in(10, 40);
    p.upper_arm = in(8, 25);
    p.forearm = in(8, 25);
    p.lean_min = in(-30, 20);
    p.lean_max = in(p.lean_min, 80);
    p.shoulder_min = in(-180, 60);
    p.shoulder_max = in(p.shoulder_min, 180);
    p.elbow_min = in(0, 30);
    p.elbow_max = in(p.elbow_min, 170);
    p.step = rng.uniform() < 0.3 ? in(0, 40) : 0.0;
    const Body body(p);
    const Point target{in(-20, 90), in(-40, 70)};
    bool brute = false;
    for (int i = 0; i <= 400 && !brute; ++i) {
      const double lean = p.lean_min + (p.lean_max - p.lean_min) * i / 400.0;
      // The elbow-below arm for this lean, as solve() would build it.
      const double th = lean * std::numbers::pi / 180.0;
      const double dx = target.x - p.step - p.torso * std::sin(th);
      const double dy = target.y - p.torso * std::cos(th);
      const double r = std::hypot(dx, dy);
      const double c = (p.upper_arm * p.upper_arm + p.forearm * p.forearm - r * r) / (2 * p.upper_arm * p.forearm);
      if (c < -1.0 || c > 1.0 || r < 1e-9) continue;
      const double q2 = std::numbers::pi - std::acos(c);
      const double a1 = std::atan2(dy, dx) - std::atan2(p.forearm * std::sin(q2), p.upper_arm + p.forearm * std::cos(q2));
      const double elbow = q2 * 180.0 / std::numbers::pi;
      double shoulder = a1 * 180.0 / std::numbers::pi + lean;
      shoulder -= 360.0 * std::floor((shoulder - p.shoulder_min) / 360.0);
      brute = elbow >= p.elbow_min + 1 && elbow <= p.elbow_max - 1 && shoulder >= p.shoulder_min + 1 &&
              shoulder <= p.shoulder_max - 1;
    }
    const ReachSolution s = body.solve(target);
    if (brute) {
      ++checked;
      ASSERT_TRUE(s.reached()) << "trial " << trial << ": target (" << target.x << ", " << target.y
                               << ") is reachable but solve() says " << to_string(s.outcome);
    }
    if (s.reached()) {
      const Point h = body.hand(s.lean, s.shoulder, s.elbow);
      ASSERT_NEAR(h.x, target.x, 1e-9) << trial;
      ASSERT_NEAR(h.y, target.y, 1e-9) << trial;
      ASSERT_GE(s.shoulder, p.shoulder_min - 1e-9) << trial;
      ASSERT_LE(s.shoulder, p.shoulder_max + 1e-9) << trial;
      ASSERT_GE(s.lean, p.lean_min - 1e-9) << trial;
      ASSERT_LE(s.lean, p.lean_max + 1e-9) << trial;
    }
  }
  EXPECT_GT(checked, 300);
}

}  // namespace
}  // namespace soc
