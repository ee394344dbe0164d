#include "soc/core/stats.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(Stats, MeanMedianQuantile) {
  const std::vector<double> xs = {4.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(mean(xs), 2.5);
  EXPECT_EQ(median(xs), 2.5);
  EXPECT_EQ(median(std::vector<double>{5.0, 1.0, 3.0}), 3.0);
  const std::vector<double> sorted = {0.0, 10.0, 20.0};
  EXPECT_EQ(quantile_sorted(sorted, 0.25), 5.0);
  EXPECT_EQ(quantile_sorted(sorted, 1.0), 20.0);
  EXPECT_THROW(mean(std::vector<double>{}), std::invalid_argument);
}

TEST(Stats, BootstrapOfAConstantSampleHasZeroWidth) {
  Rng rng(1);
  const std::vector<double> xs(50, 7.0);
  const Interval ci = bootstrap_mean_ci(xs, 200, 0.95, rng);
  EXPECT_EQ(ci.low, 7.0);
  EXPECT_EQ(ci.high, 7.0);
}

TEST(Stats, BootstrapIntervalIsNearTheNormalApproximation) {
  // 0..99: mean 49.5, standard error sd/sqrt(n) = 28.87/10 = 2.887; 95% half-width ~5.66.
  std::vector<double> xs;
  for (int i = 0; i < 100; ++i) xs.push_back(i);
  Rng rng(2);
  const Interval ci = bootstrap_mean_ci(xs, 4000, 0.95, rng);
  EXPECT_NEAR(ci.low, 49.5 - 5.66, 0.6);
  EXPECT_NEAR(ci.high, 49.5 + 5.66, 0.6);
  Rng again(2);
  const Interval same = bootstrap_mean_ci(xs, 4000, 0.95, again);
  EXPECT_EQ(ci.low, same.low);
  EXPECT_EQ(ci.high, same.high);
}

}  // namespace
}  // namespace soc
