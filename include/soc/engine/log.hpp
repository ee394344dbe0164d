#pragma once
// The engine's own natural logarithm, the same bits on every machine.
//
// Why: lane kernels need logarithms of their parameters and of normal deviates drawn by their
// scalar part (engine::normal_draw, lanes.hpp). glibc's log is chosen at run time by CPU (an FMA
// variant on AVX2 machines), so its bits are the machine's; the engine's results must not be.
// This is one algorithm of separately rounded IEEE-754 operations (no FMA; compile with
// -ffp-contract=off, as everything of the engine), scalar only: the lanes that use it are scalar.
//
// The algorithm (fdlibm's reduction, Taylor coefficients):
//   1. x = 2^k m with m in [sqrt(2)/2, sqrt(2)), from the bits (subnormals scaled by 2^54 first);
//   2. f = m - 1 (exact: Sterbenz), s = f / (2 + f), z = s^2 <= 0.0295;
//   3. log(1 + f) = 2 atanh(s) = f - (f^2/2 - s (f^2/2 + R)), R = 2z/3 + 2z^2/5 + ... + 2z^11/23
//      (the series of 2 atanh(s) / s - 2, by Horner; its truncation error z^12 2/25 < 1e-19);
//   4. log x = k ln2_hi + (log(1 + f) + k ln2_lo), ln2_hi with 21 trailing zero bits, so that
//      k ln2_hi is exact for every k of a double.
// Accuracy, measured by tests/engine/log_test.cpp against std::log (glibc 2.36, correctly
// rounded in practice): at most 1 ULP apart over (0, DBL_MAX] (asserted there).
//
// Special values: log(NaN) = NaN, log(x < 0) = NaN, log(+-0) = -inf, log(+inf) = +inf.
#include <bit>
#include <cstdint>
#include <limits>

namespace soc::engine {

namespace log_constants {
/// ln2 split as in exp.hpp (Cody & Waite): kLn2Hi * k is exact for |k| <= 2^21.
inline constexpr double kLn2Hi = 0x1.62e42feep-1;
inline constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
/// 2^54, to bring a subnormal into the normal range.
inline constexpr double kTwo54 = 0x1p54;
/// The bit pattern of sqrt(2)/2; sqrt(2)'s is this plus 2^52 (one more in the exponent field): a
/// significand in [1, 2) at or above sqrt(2) is halved, so that m is in [sqrt(2)/2, sqrt(2)).
inline constexpr std::uint64_t kSqrtHalfBits = 0x3fe6a09e667f3bcdULL;
}  // namespace log_constants

/// The natural logarithm, at most 1 ULP from std::log for every positive finite double.
inline double log_scalar(double x) noexcept {
  namespace c = log_constants;
  if (x != x) return x + x;
  if (x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return -std::numeric_limits<double>::infinity();
  if (x == std::numeric_limits<double>::infinity()) return x;
  std::int64_t k = 0;
  if (x < std::numeric_limits<double>::min()) {  // subnormal
    x *= c::kTwo54;
    k = -54;
  }
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  k += static_cast<std::int64_t>(bits >> 52) - 1023;
  // m = the significand in [1, 2), then halved into [sqrt(2)/2, sqrt(2)) if it is >= sqrt(2).
  std::uint64_t mbits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  if (mbits >= c::kSqrtHalfBits + 0x0010000000000000ULL) {  // m >= sqrt(2)
    mbits -= 0x0010000000000000ULL;
    ++k;
  }
  const double m = std::bit_cast<double>(mbits);
  const double f = m - 1.0;
  const double s = f / (2.0 + f);
  const double z = s * s;
  const double r =
      z * (2.0 / 3.0 +
           z * (2.0 / 5.0 +
                z * (2.0 / 7.0 +
                     z * (2.0 / 9.0 +
                          z * (2.0 / 11.0 +
                               z * (2.0 / 13.0 +
                                    z * (2.0 / 15.0 +
                                         z * (2.0 / 17.0 + z * (2.0 / 19.0 + z * (2.0 / 21.0 + z * (2.0 / 23.0)))))))))));
  const double hfsq = 0.5 * f * f;
  const double log1pf = f - (hfsq - s * (hfsq + r));
  const auto kd = static_cast<double>(k);
  return kd * c::kLn2Hi + (log1pf + kd * c::kLn2Lo);
}

}  // namespace soc::engine
