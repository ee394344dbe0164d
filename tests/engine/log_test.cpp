// The engine's logarithm (soc/engine/log.hpp) against std::log (glibc 2.36): at most 1 ULP apart
// over (0, DBL_MAX], measured on every binade and on dense sweeps where the reduction changes.
#include "soc/engine/log.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace soc::engine::test {
namespace {

std::int64_t ulps(double a, double b) {
  if (std::signbit(a) != std::signbit(b)) return std::numeric_limits<std::int64_t>::max();
  const auto d = std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b);
  return d < 0 ? -d : d;
}

TEST(EngineLog, WithinOneUlpOfStdLog) {
  std::mt19937_64 g(12345);
  std::int64_t worst = 0;
  double at = 0.0;
  std::int64_t exact = 0, n = 0;
  auto check = [&](double x) {
    const std::int64_t d = ulps(log_scalar(x), std::log(x));
    exact += d == 0;
    ++n;
    if (d > worst) worst = d, at = x;
  };
  // Every binade, uniformly (biased exponent 1..2046 and a random significand), and subnormals.
  for (int i = 0; i < 2'000'000; ++i) {
    const std::uint64_t exponent = 1 + g() % 2046, significand = g() & 0x000fffffffffffffULL;
    check(std::bit_cast<double>(exponent << 52 | significand));
    if (i % 16 == 0 && significand != 0) check(std::bit_cast<double>(significand));  // subnormal
  }
  // Around 1 (where log is small and the reduction's f is tiny), sqrt(2)/2 and sqrt(2) (where
  // m is halved), and the (0, 1] range of the polar method's r^2.
  for (int i = -200'000; i <= 200'000; ++i) check(1.0 + i * 1e-11);
  for (double c : {std::sqrt(0.5), std::sqrt(2.0)}) {
    double x = c;
    for (int i = 0; i < 10'000; ++i) x = std::nextafter(x, 0.0), check(x);
    x = c;
    for (int i = 0; i < 10'000; ++i) x = std::nextafter(x, 2.0), check(x);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 1'000'000; ++i) check(unit(g));
  for (double x : {std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::max(), 0.5, 1.0, 2.0, 10.0, 1e-3, 1e3}) {
    check(x);
  }
  std::printf("  log_scalar vs std::log: worst %lld ULP (at %a), exact on %.2f%% of %lld arguments\n",
              static_cast<long long>(worst), at, 100.0 * static_cast<double>(exact) / static_cast<double>(n),
              static_cast<long long>(n));
  EXPECT_LE(worst, 1) << "at " << at;
  EXPECT_EQ(log_scalar(1.0), 0.0);
  EXPECT_EQ(log_scalar(2.0), std::log(2.0));
}

TEST(EngineLog, SpecialValues) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(log_scalar(0.0), -inf);
  EXPECT_EQ(log_scalar(-0.0), -inf);
  EXPECT_EQ(log_scalar(inf), inf);
  EXPECT_TRUE(std::isnan(log_scalar(-1.0)));
  EXPECT_TRUE(std::isnan(log_scalar(-inf)));
  EXPECT_TRUE(std::isnan(log_scalar(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace soc::engine::test
