#include "soc/envs/body.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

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
  // Just in front of the hip, low: the arm would have to bend past the shoulder's range.
  const ReachSolution close = body.solve({5.0, 20.0});
  EXPECT_FALSE(close.reached());
  EXPECT_EQ(close.outcome, ReachOutcome::kJointLimit);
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
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("upper_arm"), std::string::npos);
  }
}

}  // namespace
}  // namespace soc
