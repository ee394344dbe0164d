#include "soc/core/frustration.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

// Hand-computed with e^-1 = 0.36787944117144233, 1 - e^-1 = 0.6321205588285577.
TEST(Frustration, ExactSchemeMatchesTheClosedForm) {
  Frustration f({.leak = 1.0, .dt = 1.0});
  EXPECT_DOUBLE_EQ(f.update(0.1), 0.06321205588285576);    // 0.1 (1 - e^-1)
  EXPECT_DOUBLE_EQ(f.update(-0.5), -0.29280586362079586);  // f e^-1 - 0.5 (1 - e^-1)
  EXPECT_DOUBLE_EQ(f.update(10.0), 6.213488330805037);     // f e^-1 + 10 (1 - e^-1)
}

TEST(Frustration, ExactSchemeWithOtherLeakAndStep) {
  // L = 2, dt = 0.5: keep = e^-1, gain = (1 - e^-1) / 2.
  Frustration f({.leak = 2.0, .dt = 0.5});
  EXPECT_DOUBLE_EQ(f.update(1.0), 0.31606027941427883);
  EXPECT_DOUBLE_EQ(f.update(1.0), 0.43233235838169365);
}

TEST(Frustration, ExactSchemeWithoutLeakIntegrates) {
  Frustration f({.leak = 0.0, .dt = 0.5, .initial = 1.0});
  EXPECT_DOUBLE_EQ(f.update(2.0), 2.0);   // 1 + 2 * 0.5
  EXPECT_DOUBLE_EQ(f.update(-1.0), 1.5);  // 2 - 1 * 0.5
}

TEST(Frustration, ExactSchemeConvergesToTheFixedPoint) {
  Frustration f({.leak = 0.5});
  for (int i = 0; i < 200; ++i) f.update(0.1);
  EXPECT_NEAR(f.value(), 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(f.steady_state(0.1), 0.2);
}

TEST(Frustration, EulerForgetsEverythingWhenLeakTimesStepIsOne) {
  Frustration f({.leak = 1.0, .dt = 1.0, .scheme = IntegrationScheme::kEuler});
  EXPECT_DOUBLE_EQ(f.update(0.1), 0.1);
  EXPECT_DOUBLE_EQ(f.update(-0.5), -0.5);
  EXPECT_DOUBLE_EQ(f.update(10.0), 10.0);
}

TEST(Frustration, EulerWithHalfLeak) {
  // f <- f + dt (-L f + A) = 0.5 f + A for L = 0.5, dt = 1.
  Frustration f({.leak = 0.5, .dt = 1.0, .scheme = IntegrationScheme::kEuler});
  EXPECT_DOUBLE_EQ(f.update(0.1), 0.1);
  EXPECT_DOUBLE_EQ(f.update(-0.5), -0.45);
}

TEST(Frustration, ResetAndSetValue) {
  Frustration f({.initial = 3.0});
  f.update(1.0);
  f.set_value(-2.0);
  EXPECT_EQ(f.value(), -2.0);
  f.reset();
  EXPECT_EQ(f.value(), 3.0);
}

TEST(Frustration, RejectsBadParameters) {
  EXPECT_THROW(Frustration({.leak = -1.0}), std::invalid_argument);
  EXPECT_THROW(Frustration({.dt = 0.0}), std::invalid_argument);
  EXPECT_THROW(Frustration({.leak = NAN}), std::invalid_argument);
  EXPECT_THROW(Frustration({.initial = INFINITY}), std::invalid_argument);
  try {
    Frustration({.leak = -1.0});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leak"), std::string::npos) << e.what();
  }
}

TEST(Frustration, ParsesSchemes) {
  EXPECT_EQ(parse_scheme("exact"), IntegrationScheme::kExact);
  EXPECT_EQ(parse_scheme("euler"), IntegrationScheme::kEuler);
  EXPECT_THROW(parse_scheme("rk4"), std::invalid_argument);
}

TEST(ErrorFactor, MatchesPaperEquationFive) {
  EXPECT_DOUBLE_EQ(error_factor(0.0), 0.0);
  EXPECT_DOUBLE_EQ(error_factor(2.0), 0.6321205588285577);   // 1 - e^-1
  EXPECT_DOUBLE_EQ(error_factor(-2.0), -1.718281828459045);  // 1 - e
  EXPECT_NEAR(error_factor(2.0 * std::log(2.0)), 0.5, 1e-15);
  EXPECT_NEAR(error_factor(40.0), 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(error_factor(1.0, 1.0), 0.6321205588285577);
  EXPECT_THROW(error_factor(1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace soc
