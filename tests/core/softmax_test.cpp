#include "soc/core/softmax.hpp"

#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(Softmax, ProbabilitiesMatchHandComputedValues) {
  const std::array<double, 2> q = {0.0, 1.0};
  const auto p = softmax_probabilities(q, 1.0);
  EXPECT_DOUBLE_EQ(p[0], 0.2689414213699951);  // 1 / (1 + e)
  EXPECT_DOUBLE_EQ(p[1], 0.7310585786300049);  // e / (1 + e)
  const std::array<double, 3> ties = {2.0, 2.0, 2.0};
  for (double x : softmax_probabilities(ties, 0.3)) EXPECT_DOUBLE_EQ(x, 1.0 / 3.0);
}

TEST(Softmax, StaysFiniteAndCorrectAtTheExtremes) {
  // tau = 1e-6 with values +-1e6: a naive exp(1e6 / 1e-6) overflows.
  const std::array<double, 2> far = {1e6, -1e6};
  auto p = softmax_probabilities(far, 1e-6);
  EXPECT_EQ(p[0], 1.0);
  EXPECT_EQ(p[1], 0.0);
  // tau = 2^-20 with a gap of exactly 2^-20 at 1e6: P = 1 / (1 + e^-1).
  const double tiny = std::ldexp(1.0, -20);
  const std::array<double, 3> close = {1e6, -1e6, 1e6 - tiny};
  p = softmax_probabilities(close, tiny);
  EXPECT_DOUBLE_EQ(p[0], 0.7310585786300049);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_DOUBLE_EQ(p[2], 0.2689414213699951);
  // tau = 1e6 with values +-1e6: (v - max)/tau = -2.
  p = softmax_probabilities(far, 1e6);
  EXPECT_DOUBLE_EQ(p[0], 0.8807970779778823);
  EXPECT_DOUBLE_EQ(p[1], 0.11920292202211755);
  // Near-uniform at a huge temperature.
  const std::array<double, 4> q = {-1e6, 1e6, 0.0, 5.0};
  for (double x : softmax_probabilities(q, 1e12)) EXPECT_NEAR(x, 0.25, 1e-6);
}

TEST(Softmax, SamplerStaysInRangeAtTheExtremes) {
  Rng rng(7);
  const std::array<double, 4> q = {-1e6, 1e6, 1e6, -1e6};
  for (double tau : {1e-6, 1e-3, 1.0, 1e3, 1e6}) {
    for (int i = 0; i < 1000; ++i) {
      const std::size_t a = softmax_sample(q, tau, rng);
      ASSERT_LT(a, 4u);
      if (tau <= 1e3) {
        ASSERT_TRUE(a == 1 || a == 2) << "tau " << tau;
      }
    }
  }
}

TEST(Softmax, SamplerFrequenciesMatchProbabilities) {
  Rng rng(42);
  for (const std::vector<double>& q : {std::vector<double>{0.0, 1.0, 0.5, -2.0},
                                       std::vector<double>{0.3, 0.1, 0.0, 0.2, 0.3, -0.1, 0.05, 0.0, 0.9,
                                                           1.0, 0.4, 0.6, 0.7, 0.8, 0.2, 0.1, 0.0, 0.5}}) {
    const double tau = 0.5;
    const auto p = softmax_probabilities(q, tau);
    std::vector<int> count(q.size(), 0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) ++count[softmax_sample(q, tau, rng)];
    for (std::size_t a = 0; a < q.size(); ++a) {
      const double sd = std::sqrt(n * p[a] * (1 - p[a]));
      EXPECT_NEAR(count[a], n * p[a], 5 * sd + 1) << "action " << a << " of " << q.size();
    }
  }
}

TEST(Softmax, NeverPicksAZeroProbabilityAction) {
  Rng rng(3);
  const std::array<double, 4> q = {0.0, 0.0, -1e6, -1e6};
  for (int i = 0; i < 100000; ++i) ASSERT_LT(softmax_sample(q, 1e-3, rng), 2u);
}

TEST(Softmax, RejectsBadTemperaturesAndValues) {
  Rng rng(1);
  const std::array<double, 2> q = {0.0, 1.0};
  EXPECT_THROW(softmax_sample(q, 0.0, rng), std::invalid_argument);
  EXPECT_THROW(softmax_sample(q, -1.0, rng), std::invalid_argument);
  EXPECT_THROW(softmax_sample(q, NAN, rng), std::invalid_argument);
  EXPECT_THROW(softmax_sample(q, INFINITY, rng), std::invalid_argument);
  const std::array<double, 2> bad = {0.0, NAN};
  EXPECT_THROW(softmax_probabilities(bad, 1.0), std::invalid_argument);
  EXPECT_THROW(softmax_probabilities(std::vector<double>{}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace soc

namespace soc {
namespace {

// Every specialised size (1-6, 8) and the general path (7, 11) draw with the right frequencies.
TEST(Softmax, EveryActionCountSamplesCorrectly) {
  Rng rng(17);
  for (std::size_t n : {1u, 2u, 3u, 5u, 6u, 7u, 8u, 11u}) {
    std::vector<double> q(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = 0.3 * static_cast<double>(i % 4) - 0.1 * static_cast<double>(i);
    const auto p = softmax_probabilities(q, 0.4);
    std::vector<int> count(n, 0);
    const int draws = 100000;
    for (int i = 0; i < draws; ++i) ++count[softmax_sample(q, 0.4, rng)];
    for (std::size_t a = 0; a < n; ++a) {
      const double sd = std::sqrt(draws * p[a] * (1 - p[a]));
      EXPECT_NEAR(count[a], draws * p[a], 5 * sd + 1) << "n " << n << " action " << a;
    }
  }
}

TEST(Softmax, SubnormalTemperaturesStillBreakTiesEvenly) {
  // 1/tau overflows to infinity for tau below ~5.6e-309; tied maxima must still share.
  Rng rng(5);
  const std::array<double, 4> q = {1.0, 3.0, 3.0, 2.0};
  std::array<int, 4> count{};
  for (int i = 0; i < 20000; ++i) ++count[softmax_sample(q, 1e-310, rng)];
  EXPECT_EQ(count[0] + count[3], 0);
  EXPECT_NEAR(count[1], 10000, 500);
  const auto p = softmax_probabilities(q, 1e-310);
  EXPECT_EQ(p[1], 0.5);
  EXPECT_EQ(p[0], 0.0);
}

TEST(Softmax, NonFiniteValuesAreRejectedByTheSampler) {
  Rng rng(1);
  const std::array<double, 4> nan_q = {0.0, NAN, 1.0, 2.0};
  const std::array<double, 4> inf_q = {0.0, INFINITY, 1.0, 2.0};
  EXPECT_THROW(softmax_sample(nan_q, 1.0, rng), std::invalid_argument);
  EXPECT_THROW(softmax_sample(inf_q, 1.0, rng), std::invalid_argument);
  const std::vector<double> empty;
  EXPECT_THROW(softmax_sample(empty, 1.0, rng), std::invalid_argument);
  // -inf is a legitimate "never": its weight is 0.
  const std::array<double, 3> never = {-INFINITY, 0.0, -INFINITY};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(softmax_sample(never, 1.0, rng), 1u);
}

}  // namespace
}  // namespace soc
