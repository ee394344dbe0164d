// exp_vector against exp_scalar, bit for bit, on every Highway target compiled in and supported
// by this CPU, at every width a target offers (its full vector, and capped tags of 4, 2 and 1
// lanes), over special values, dense sweeps, random arguments and random bit patterns (NaNs with
// any payload, subnormal and huge arguments). Also exp_array, the dispatched entry point.
//
// The reference is computed here, in the HWY_ONCE part, which is compiled for the baseline
// (x86-64 without FMA): the vector code runs under each target's attributes, the scalar under
// none.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/engine/exp_vector_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/exp-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// out[i] = exp_vector on d's lanes, the tail one lane at a time.
template <class D>
void apply(D d, const double* x, double* out, std::size_t n) {
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) {
    hn::StoreU(soc::engine::HWY_NAMESPACE::exp_vector(d, hn::LoadU(d, x + i)), d, out + i);
  }
  const hn::CappedTag<double, 1> d1;
  for (; i < n; ++i) {
    hn::StoreU(soc::engine::HWY_NAMESPACE::exp_vector(d1, hn::LoadU(d1, x + i)), d1, out + i);
  }
}

// Four result arrays of n: full width, at most 4, 2 and 1 lanes. Returns the target it ran on.
std::int64_t exp_at_widths(const double* x, double* out, std::size_t n) {
  apply(hn::ScalableTag<double>(), x, out, n);
  apply(hn::CappedTag<double, 4>(), x, out + n, n);
  apply(hn::CappedTag<double, 2>(), x, out + 2 * n, n);
  apply(hn::CappedTag<double, 1>(), x, out + 3 * n, n);
  return HWY_TARGET;
}

std::size_t full_lanes() {
  return hn::Lanes(hn::ScalableTag<double>());
}

}  // namespace soc::engine::test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include "soc/engine/exp.hpp"
#include "tests/engine/hwy_targets.hpp"

namespace soc::engine::test {

HWY_EXPORT(exp_at_widths);
HWY_EXPORT(full_lanes);

namespace {

std::vector<double> test_arguments() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           inf,
                           -inf,
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::signaling_NaN(),
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::lowest(),
                           -745.1332191019412,
                           -745.13321910194122,
                           -745.1332191019411,
                           -708.3964185322641,
                           709.782712893384,
                           709.7827128933841,
                           -750.0,
                           -750.0000000000001,
                           710.0,
                           710.0000000000001,
                           0x1p-60,
                           -0x1p-60,
                           0.34657359027997264,  // ln2 / 2: k's rounding tie region
                           -0.34657359027997264,
                           0.3465735902799727,
                           -0.3465735902799727};
  // Half-way points k ln2 / 2 for many k (where round(x / ln2) changes).
  for (int k = -2170; k <= 2050; ++k) x.push_back(k * 0.34657359027997264);
  // Dense sweeps over the whole domain and the softmax's range.
  for (int i = 0; i <= 1 << 19; ++i) x.push_back(-760.0 + 1480.0 * i / (1 << 19));
  for (int i = 0; i <= 1 << 18; ++i) x.push_back(-40.0 * i / (1 << 18));
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<double> u(-746.0, 0.0);
  for (int i = 0; i < 1 << 19; ++i) x.push_back(u(gen));
  // Random bit patterns: every sign, exponent and NaN payload.
  for (int i = 0; i < 1 << 17; ++i) x.push_back(std::bit_cast<double>(gen()));
  // An odd count, so that every width has a tail.
  if (x.size() % 2 == 0) x.push_back(-3.0);
  return x;
}

class ExpVector : public TargetTest {};

TEST_P(ExpVector, EveryLaneMatchesTheScalarBitForBit) {
  const std::vector<double> x = test_arguments();
  const std::size_t n = x.size();
  std::vector<double> out(4 * n);
  const std::int64_t ran_on = HWY_DYNAMIC_DISPATCH(exp_at_widths)(x.data(), out.data(), n);
  ASSERT_EQ(ran_on, GetParam()) << "dispatch did not run the requested target";
  const std::size_t lanes = HWY_DYNAMIC_DISPATCH(full_lanes)();
  const char* widths[4] = {"full", "capped 4", "capped 2", "capped 1"};
  for (int w = 0; w < 4; ++w) {
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto want = std::bit_cast<std::uint64_t>(exp_scalar(x[i]));
      const auto got = std::bit_cast<std::uint64_t>(out[w * n + i]);
      if (want != got && ++mismatches <= 5) {
        ADD_FAILURE() << widths[w] << " (" << lanes << " lanes at full width): exp("
                      << std::hexfloat << x[i] << ") = " << out[w * n + i] << ", scalar "
                      << exp_scalar(x[i]) << std::defaultfloat;
      }
    }
    EXPECT_EQ(mismatches, 0u) << widths[w] << " width, " << n << " arguments";
  }
}

TEST_P(ExpVector, ExpArrayMatchesTheScalar) {
  std::vector<double> x = test_arguments();
  x.resize(100003);
  std::vector<double> out(x.size());
  exp_array(x, out);
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(out[i]), std::bit_cast<std::uint64_t>(exp_scalar(x[i])))
        << "at " << i << ", x = " << x[i];
  }
  exp_array(x, x);  // in place
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(out[i]));
  }
}

SOC_INSTANTIATE_FOR_TARGETS(ExpVector);

}  // namespace
}  // namespace soc::engine::test
#endif  // HWY_ONCE
