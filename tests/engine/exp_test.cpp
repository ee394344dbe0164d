// exp_scalar's accuracy: against std::exp (glibc) in ULP distance, and against expl (x87 long
// double, 11 more significand bits) as the reference for the true error. Each range is covered by
// a dense sweep (evenly spaced points) and as many uniformly random points, tens of millions in
// all; the bounds asserted are the ones stated in include/soc/engine/exp.hpp.
#include "soc/engine/exp.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

namespace {

using soc::engine::exp_scalar;

// Distance in representable doubles between two non-negative results (exp is never negative):
// the bit patterns of non-negative doubles are ordered like their values.
std::uint64_t ulp_distance(double a, double b) {
  const auto ua = std::bit_cast<std::uint64_t>(a);
  const auto ub = std::bit_cast<std::uint64_t>(b);
  return ua > ub ? ua - ub : ub - ua;
}

// The error of y in ULP of the exact value e^x (approximated by expl): |y - e^x| / ulp(e^x),
// with ulp the spacing of doubles at e^x (2^-1074 for subnormals).
double ulp_error(double y, long double exact) {
  int e = 0;
  std::frexp(static_cast<double>(exact), &e);  // exact in [2^(e-1), 2^e)
  const long double ulp = std::ldexp(1.0L, std::max(e - 53, -1074));
  return static_cast<double>(std::fabs(static_cast<long double>(y) - exact) / ulp);
}

struct Sweep {
  double lo, hi;
  long dense, random;  // points
};

// Calls f(x) on `dense` evenly spaced points of [lo, hi] (both ends included) and `random`
// uniform ones (fixed seed).
template <class F>
void for_each_point(const Sweep& s, F&& f) {
  for (long i = 0; i < s.dense; ++i) {
    f(s.lo + (s.hi - s.lo) * (static_cast<double>(i) / static_cast<double>(s.dense - 1)));
  }
  std::mt19937_64 gen(0x5eed + static_cast<std::uint64_t>(s.dense));
  std::uniform_real_distribution<double> u(s.lo, s.hi);
  for (long i = 0; i < s.random; ++i) f(u(gen));
}

struct StdStats {
  std::uint64_t max_ulp = 0;
  double worst_x = 0;
  long differing = 0, points = 0;
};

StdStats against_std(const Sweep& s) {
  StdStats st;
  for_each_point(s, [&](double x) {
    const std::uint64_t d = ulp_distance(exp_scalar(x), std::exp(x));
    ++st.points;
    if (d != 0) ++st.differing;
    if (d > st.max_ulp) {
      st.max_ulp = d;
      st.worst_x = x;
    }
  });
  std::printf(
      "  [%.17g, %.17g]: %ld points, max %llu ULP from std::exp (at %.17g), %.3f%% differ\n", s.lo,
      s.hi, st.points, static_cast<unsigned long long>(st.max_ulp), st.worst_x,
      100.0 * static_cast<double>(st.differing) / static_cast<double>(st.points));
  return st;
}

struct TrueStats {
  double max_err = 0, worst_x = 0;
};

TrueStats against_expl(const Sweep& s) {
  TrueStats st;
  for_each_point(s, [&](double x) {
    const double err = ulp_error(exp_scalar(x), std::exp(static_cast<long double>(x)));
    if (err > st.max_err) {
      st.max_err = err;
      st.worst_x = x;
    }
  });
  std::printf("  [%.17g, %.17g]: max error %.4f ULP (at %.17g) against expl\n", s.lo, s.hi,
              st.max_err, st.worst_x);
  return st;
}

constexpr double kLn2 = 0.6931471805599453;
// Below -1075 ln2 the exact result is under half the smallest subnormal: 0.
constexpr double kZeroBelow = -745.1332191019412;
// ln(DBL_MAX): above it, +inf.
constexpr double kInfAbove = 709.782712893384;
// Results below 2^-1022 are subnormal: x < -1022 ln2.
constexpr double kSubnormalBelow = -708.3964185322641;

TEST(EngineExp, SpecialValues) {
  EXPECT_EQ(exp_scalar(0.0), 1.0);
  EXPECT_EQ(exp_scalar(-0.0), 1.0);
  EXPECT_EQ(exp_scalar(1.0), std::exp(1.0));
  EXPECT_EQ(exp_scalar(-std::numeric_limits<double>::infinity()), 0.0);
  EXPECT_EQ(exp_scalar(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(exp_scalar(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(exp_scalar(-std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(std::isnan(exp_scalar(std::numeric_limits<double>::signaling_NaN())));
  EXPECT_EQ(exp_scalar(-1e300), 0.0);
  EXPECT_EQ(exp_scalar(-750.0), 0.0);
  EXPECT_EQ(exp_scalar(-745.14), 0.0);
  EXPECT_EQ(exp_scalar(1e300), std::numeric_limits<double>::infinity());
  EXPECT_EQ(exp_scalar(709.79), std::numeric_limits<double>::infinity());
  EXPECT_EQ(exp_scalar(710.0), std::numeric_limits<double>::infinity());
  // The largest finite results and the smallest subnormal ones.
  EXPECT_LE(ulp_distance(exp_scalar(kInfAbove), std::exp(kInfAbove)), 1u);
  EXPECT_TRUE(std::isfinite(exp_scalar(kInfAbove)));
  EXPECT_EQ(exp_scalar(-745.13), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(exp_scalar(-743.7), 2 * std::numeric_limits<double>::denorm_min());  // 2.01 * 2^-1074
  // Tiny arguments: 1 + x rounded.
  EXPECT_EQ(exp_scalar(0x1p-60), 1.0);
  EXPECT_EQ(exp_scalar(-0x1p-60), 1.0);
  EXPECT_EQ(exp_scalar(0x1p-52), 1.0 + 0x1p-52);
  EXPECT_EQ(exp_scalar(-0x1p-53), 1.0 - 0x1p-53);
  // Multiples of ln2 land on powers of two (within an ULP).
  for (int k = -1020; k <= 1020; k += 17) {
    const double x = k * kLn2;
    EXPECT_LE(ulp_distance(exp_scalar(x), std::exp(x)), 1u) << x;
  }
}

TEST(EngineExp, SubnormalsAndUnderflowAreMonotone) {
  // Across the subnormal range and the underflow to 0 the results never go up as x goes down.
  double previous = exp_scalar(-700.0);
  for (double x = -700.0; x > -746.0; x -= 1e-4) {
    const double y = exp_scalar(x);
    ASSERT_LE(y, previous) << x;
    previous = y;
  }
  EXPECT_EQ(previous, 0.0);
}

// The bounds of exp.hpp against std::exp: at most 1 ULP apart.
TEST(EngineExp, WithinOneUlpOfStdExp) {
  std::printf("exp_scalar against std::exp:\n");
  const StdStats all = against_std({-745.2, 0.0, 1 << 24, 1 << 24});
  EXPECT_LE(all.max_ulp, 1u) << "at x = " << all.worst_x;
  const StdStats softmax = against_std({-40.0, 0.0, 1 << 23, 1 << 23});
  EXPECT_LE(softmax.max_ulp, 1u) << "at x = " << softmax.worst_x;
  const StdStats unit = against_std({-1.0, 1.0, 1 << 22, 1 << 22});
  EXPECT_LE(unit.max_ulp, 1u) << "at x = " << unit.worst_x;
  const StdStats positive = against_std({0.0, kInfAbove, 1 << 22, 1 << 22});
  EXPECT_LE(positive.max_ulp, 1u) << "at x = " << positive.worst_x;
  // Near the underflow edge, including the last subnormals.
  const StdStats edge = against_std({-745.2, -740.0, 1 << 20, 1 << 20});
  EXPECT_LE(edge.max_ulp, 1u) << "at x = " << edge.worst_x;
}

// The true error, with expl as the reference (64-bit significand: its own error, about 2^-64
// relative, is a thousandth of a double's ULP).
TEST(EngineExp, TrueErrorAgainstLongDouble) {
  if (std::numeric_limits<long double>::digits < 64)
    GTEST_SKIP() << "long double is not wider than double";
  std::printf("exp_scalar against expl:\n");
  const TrueStats normal = against_expl({kSubnormalBelow, 0.0, 1 << 22, 1 << 22});
  EXPECT_LE(normal.max_err, 0.66) << "at x = " << normal.worst_x;
  const TrueStats softmax = against_expl({-40.0, 0.0, 1 << 22, 1 << 22});
  EXPECT_LE(softmax.max_err, 0.66) << "at x = " << softmax.worst_x;
  const TrueStats positive = against_expl({0.0, kInfAbove, 1 << 21, 1 << 21});
  EXPECT_LE(positive.max_err, 0.66) << "at x = " << positive.worst_x;
  // Subnormal results: p * 2^k rounded to the subnormal grid is a second rounding.
  const TrueStats subnormal = against_expl({kZeroBelow, kSubnormalBelow, 1 << 21, 1 << 21});
  EXPECT_LE(subnormal.max_err, 0.80) << "at x = " << subnormal.worst_x;
}

}  // namespace

namespace {

// expm1_scalar against glibc's expm1: both signs, the series' range |x| <= 0.5 densely, its
// edges, tiny arguments (where e^x - 1 would cancel), and the range of -L dt in the integrator.
TEST(EngineExpm1, WithinOneUlpOfStdExpm1) {
  std::mt19937_64 g(7);
  std::uint64_t worst = 0;
  double worst_x = 0.0;
  std::size_t identical = 0, n = 0;
  auto check = [&](double x) {
    const double a = soc::engine::expm1_scalar(x), b = std::expm1(x);
    ASSERT_EQ(std::signbit(a), std::signbit(b)) << "at x = " << x;
    const std::uint64_t d = ulp_distance(std::fabs(a), std::fabs(b));
    identical += d == 0;
    ++n;
    if (d > worst) worst = d, worst_x = x;
  };
  std::uniform_real_distribution<double> unit(-1.0, 1.0), wide(-50.0, 5.0);
  for (int i = 0; i < 2'000'000; ++i) {
    check(unit(g));
    check(wide(g));
    check(std::ldexp(unit(g), -static_cast<int>(g() % 60)));
  }
  for (double edge : {0.5, -0.5}) {
    double x = edge;
    for (int i = 0; i < 1000; ++i) x = std::nextafter(x, 0.0), check(x);
    x = edge;
    for (int i = 0; i < 1000; ++i) x = std::nextafter(x, 2.0 * edge), check(x);
  }
  std::printf("  expm1_scalar vs std::expm1: worst %llu ULP (at %a), identical on %.2f%% of %zu\n",
              static_cast<unsigned long long>(worst), worst_x,
              100.0 * static_cast<double>(identical) / static_cast<double>(n), n);
  EXPECT_LE(worst, 1u) << "at x = " << worst_x;
  EXPECT_EQ(soc::engine::expm1_scalar(0.0), 0.0);
  EXPECT_TRUE(std::isnan(soc::engine::expm1_scalar(std::nan(""))));
}

}  // namespace
