#pragma once
// The engine's own exponential for doubles, the same bits on every machine.
//
// Why not std::exp: a run's output must depend only on (seed, experiment, agent, run), never on
// the batch width, the SIMD target or the lane that computed it. glibc's exp is scalar and its
// bits belong to glibc (another libm may round differently); a SIMD exponential from a library
// is a different algorithm again. So the engine has one algorithm, written twice with the same
// sequence of IEEE-754 operations: `exp_scalar` below and `exp_vector` in exp-inl.hpp (Highway,
// any target, any width). Plain multiplies and adds, each rounded to nearest, are reproducible
// everywhere; tests/engine/exp_test.cpp checks every lane of every compiled Highway target
// against exp_scalar bit for bit.
//
// Fused multiply-adds are not used, deliberately. std::fma is exact only where the hardware has
// it (a software emulation elsewhere: tens of nanoseconds), and Highway 1.0.3's hn::MulAdd is
// fused on AVX2/AVX-512 but a separate multiply and add on SSSE3, SSE4 and the scalar fallback,
// so it gives different bits on different targets. For the same reason everything that includes
// these headers must be compiled with -ffp-contract=off (soc_core's CMake target passes it on):
// GCC contracts `a * b + c` into an FMA wherever the target has one, and Highway's AVX2 and
// AVX-512 targets do, whatever the baseline flags.
//
// The algorithm (each constant is explained where it is defined, below):
//   1. x = k ln2 + r with k = round(x / ln2), |r| <= ln2/2 (k from the 1.5 * 2^52 trick);
//   2. r computed in two parts, Cody-Waite: ln2 = kLn2Hi + kLn2Lo where kLn2Hi has 21 trailing
//      zero bits, so k * kLn2Hi is exact for |k| < 2^21 and x - k * kLn2Hi is exact (Sterbenz);
//      only the tiny k * kLn2Lo is rounded. The rounding error of r = hi - lo is recovered
//      exactly (rc = (hi - r) - lo) and carried into the polynomial;
//   3. e^r = 1 + r + r^2 q(r), q the Taylor series up to r^11 / 13! (Horner for its leading
//      terms, Estrin for the rest, for latency), evaluated so that the large part 1 + r is
//      exact (a two-sum) and only small terms are rounded;
//   4. e^x = e^r * 2^k with 2^k built from integer bits: (k + 1023) << 52. k is split into two
//      halves and the scale applied in two exact-or-once-rounded multiplies, which gives
//      correctly rounded subnormal results and overflow to +inf without a branch.
//
// Accuracy, measured by tests/engine/exp_test.cpp (dense sweeps plus random points: about 70
// million arguments against std::exp, 25 million against expl; the bounds are asserted there):
//   against std::exp (glibc 2.36): at most 1 ULP apart over [-745.2, 0], over [-40, 0] (the
//     softmax's range) and over [0, 709.78]; the two agree exactly on 98.8% of arguments;
//   against expl (x87 long double, 64-bit significand, as the reference): maximum error
//     0.65 ULP over [-708.39, 0] and [0, 709.78] (normal results; asserted <= 0.66), 0.76 ULP on
//     the subnormal results of [-745.13, -708.39] (asserted <= 0.80), where rounding p * 2^k to
//     the subnormal grid is a second rounding. (A correctly rounded exp would be 0.5 ULP.)
//
// Special values: exp(NaN) = NaN (x + x, quiet); exp(x) = +inf for x > 709.782712893384
// (ln DBL_MAX), including +inf; exp(x) is subnormal for x in [-745.13, -708.40] and exactly 0
// below -745.1332191019412 (= -1075 ln2, where even 2^-1074 rounds to 0), including -inf.
// exp(-0.0) = exp(+0.0) = 1.
#include <bit>
#include <cstdint>
#include <span>

namespace soc::engine {

namespace exp_constants {
/// Arguments are clamped to [kMinArg, kMaxArg] first: every result outside is 0 or +inf
/// already, and the clamp keeps k in [-1082, 1024], where both halves of the scale are normal.
inline constexpr double kMinArg = -750.0;
inline constexpr double kMaxArg = 710.0;
/// 1/ln2 rounded to double. Only used to pick k: an error here moves r by at most a few ULP of
/// x / ln2 and never past ln2/2 by more than that; r itself is computed from kLn2Hi/kLn2Lo.
inline constexpr double kInvLn2 = 0x1.71547652b82fep0;
/// 1.5 * 2^52: adding it to |y| < 2^51 rounds y to the nearest integer (ties to even) and puts
/// that integer in the low bits of the sum's significand. k comes out of the bits, no
/// float-to-int conversion (which differs between targets for out-of-range values).
inline constexpr double kRoundShift = 0x1.8p52;
/// Cody & Waite's split of ln2 (as in fdlibm): kLn2Hi has 32 significant bits, so k * kLn2Hi is
/// exact for |k| <= 2^21; kLn2Hi + kLn2Lo equals ln2 to about 2^-86.
inline constexpr double kLn2Hi = 0x1.62e42feep-1;
inline constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
/// Taylor coefficients 1/n!, n = 2..13 (1 and 1/1! are implicit in 1 + r). Degree 13 because
/// the truncation error |r|^14/14! e^|r| at |r| = ln2/2 is 6e-18 relative (0.05 ULP); degree 12
/// leaves 1.7e-16 (about 1.5 ULP, measured 2.1 ULP). A minimax polynomial could save one degree;
/// the Taylor coefficients need no fitting tool and are exact facts anyone can check.
inline constexpr double kC2 = 1.0 / 2.0;
inline constexpr double kC3 = 1.0 / 6.0;
inline constexpr double kC4 = 1.0 / 24.0;
inline constexpr double kC5 = 1.0 / 120.0;
inline constexpr double kC6 = 1.0 / 720.0;
inline constexpr double kC7 = 1.0 / 5040.0;
inline constexpr double kC8 = 1.0 / 40320.0;
inline constexpr double kC9 = 1.0 / 362880.0;
inline constexpr double kC10 = 1.0 / 3628800.0;
inline constexpr double kC11 = 1.0 / 39916800.0;
inline constexpr double kC12 = 1.0 / 479001600.0;
inline constexpr double kC13 = 1.0 / 6227020800.0;
/// The exponent bias of binary64 and the position of its exponent field.
inline constexpr std::int64_t kExponentBias = 1023;
inline constexpr int kMantissaBits = 52;
}  // namespace exp_constants

/// e^x with at most 1 ULP of difference from std::exp over [-745.2, 709.78]; identical, bit for
/// bit, to `exp_vector` in exp-inl.hpp on every lane of every target.
inline double exp_scalar(double x) noexcept {
  namespace c = exp_constants;
  if (x != x) return x + x;  // NaN; the vector version selects the same x + x
  // Clamp (for non-NaN inputs exactly what hn::Max/hn::Min do).
  double xc = x < c::kMinArg ? c::kMinArg : x;
  xc = xc > c::kMaxArg ? c::kMaxArg : xc;

  // k = round(x / ln2) as a double (kd) and as an integer (k, from the bits of t).
  const double t = xc * c::kInvLn2 + c::kRoundShift;
  const double kd = t - c::kRoundShift;
  const std::int64_t k =
      std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(c::kRoundShift);

  // r = x - k ln2 as r + rc: hi is exact, lo = k * kLn2Lo is below 2.1e-7 and nearly exact, and
  // rc is the rounding error of hi - lo (Fast2Sum: exact when |hi| >= |lo|, and negligible in
  // absolute terms when it is not, as r is then tiny).
  const double hi = xc - kd * c::kLn2Hi;
  const double lo = kd * c::kLn2Lo;
  const double r = hi - lo;
  const double rc = (hi - r) - lo;

  // q(r) = 1/2! + r/3! + ... + r^11/13!. The two leading terms by Horner, the other ten
  // (q4 = 1/4! + ... + r^9/13!) by Estrin's scheme: pairs c + c' r, combined with r^2, r^4, r^8.
  // Horner throughout is 11 dependent multiply-adds, about 80 cycles of latency; Estrin's
  // products are independent. Its extra rounding errors enter q4, which is scaled by r^2 < 0.12
  // in q and by r^4 < 0.015 in the result, so the measured accuracy is Horner's (0.65 ULP both).
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  const double a4 = c::kC4 + c::kC5 * r;
  const double a6 = c::kC6 + c::kC7 * r;
  const double a8 = c::kC8 + c::kC9 * r;
  const double a10 = c::kC10 + c::kC11 * r;
  const double a12 = c::kC12 + c::kC13 * r;
  const double b4 = a4 + a6 * r2;
  const double b8 = a8 + a10 * r2;
  const double q4 = (b4 + b8 * r4) + a12 * r8;
  const double q = c::kC2 + r * (c::kC3 + r * q4);

  // e^(r + rc) = s + sc + rc e^r + r^2 q with s + sc = 1 + r exactly (|r| < 1, so 1 - s is
  // exact) and e^r ~ s in the tiny correction term. Only the last add rounds anything large.
  const double s = 1.0 + r;
  const double sc = (1.0 - s) + r;
  const double p = s + ((sc + rc * s) + r2 * q);

  // 2^k = 2^k1 * 2^k2 with k1 = floor(k/2), both normal for k in [-1082, 1024]. p * 2^k1 is
  // exact; the second multiply rounds only when the result is subnormal (once, correctly) or
  // overflows to +inf.
  const std::int64_t k1 = k >> 1;
  const std::int64_t k2 = k - k1;
  const double s1 =
      std::bit_cast<double>(static_cast<std::uint64_t>(k1 + c::kExponentBias) << c::kMantissaBits);
  const double s2 =
      std::bit_cast<double>(static_cast<std::uint64_t>(k2 + c::kExponentBias) << c::kMantissaBits);
  return (p * s1) * s2;
}

/// e^x - 1, accurate near 0 (the frustration integrator's gain (1 - e^(-L dt)) / L, which
/// tends to dt as L -> 0): for |x| <= 0.5 the Taylor series x + x^2/2! + ... + x^18/18! (Horner;
/// its truncation error below 0.5^19/19! = 1.6e-23), else exp_scalar(x) - 1. At most 1 ULP from
/// glibc's expm1 (tests/engine/exp_test.cpp). Scalar only: the engine needs it once per run.
inline double expm1_scalar(double x) noexcept {
  if (x != x) return x + x;
  if (x < -0.5 || x > 0.5) return exp_scalar(x) - 1.0;
  constexpr double kInverseFactorials[] = {
      1.0 / 355687428096000.0, 1.0 / 20922789888000.0, 1.0 / 1307674368000.0, 1.0 / 87178291200.0,
      1.0 / 6227020800.0,      1.0 / 479001600.0,      1.0 / 39916800.0,      1.0 / 3628800.0,
      1.0 / 362880.0,          1.0 / 40320.0,          1.0 / 5040.0,          1.0 / 720.0,
      1.0 / 120.0,             1.0 / 24.0,             1.0 / 6.0,             1.0 / 2.0};  // 1/17! .. 1/2!
  double p = 1.0 / 6402373705728000.0;  // 1/18!
  for (const double c : kInverseFactorials) p = c + x * p;
  return x + (x * x) * p;
}

// The exponential for float lanes (16 per AVX-512 vector): exp_scalar's algorithm in binary32,
// written twice like it (exp_scalar_f32 here, exp_vector_f32 in exp-inl.hpp, the same IEEE
// operations in the same order). What changes with the format:
//   - the clamp [-110, 89]: e^x rounds to 0 below ln 2^-150 = -103.97 (half the smallest
//     subnormal, 2^-149 = e^-103.28) and to +inf above 88.72; k stays in [-159, 129], where both
//     halves of the scale are normal floats;
//   - k from the 1.5 * 2^23 trick (|x / ln2| < 2^22);
//   - ln2 = kLn2Hi + kLn2Lo with kLn2Hi = 0x1.62e4p-1 (15 significant bits: k * kLn2Hi is exact
//     for |k| < 2^9), their sum ln2 to 5.5e-14;
//   - the Taylor polynomial to degree 7 (truncation |r|^8 / 8! e^|r| at |r| = ln2/2: 8e-9
//     relative, 0.13 ULP of a float; degree 6 leaves 1.6e-7, over 2 ULP), q by Estrin's scheme;
//   - the exponent bias 127 and 23 mantissa bits.
// Accuracy (tests/engine/exp_float_test.cpp: every 29th float of [-40, 0], every 31st of
// [-110, 89], every 3rd whose result is subnormal, 1.1e8 arguments): at most 1 ULP from the
// correctly rounded e^x and from glibc's expf, subnormal results included; 99.9% of results
// correctly rounded (97.9% of the subnormal ones). Measured once at 3.3e8 arguments (every 7th
// float of [-40, 0], every 13th of [-110, 89]): the same bounds.
namespace exp_f32_constants {
inline constexpr float kMinArg = -110.0f;
inline constexpr float kMaxArg = 89.0f;
inline constexpr float kInvLn2 = 0x1.715476p0f;
inline constexpr float kRoundShift = 0x1.8p23f;
inline constexpr float kLn2Hi = 0x1.62e4p-1f;
inline constexpr float kLn2Lo = 0x1.7f7d1cp-20f;
/// 1/n! rounded to float, n = 2..7.
inline constexpr float kC2 = 0x1p-1f;
inline constexpr float kC3 = 0x1.555556p-3f;
inline constexpr float kC4 = 0x1.555556p-5f;
inline constexpr float kC5 = 0x1.111112p-7f;
inline constexpr float kC6 = 0x1.6c16c2p-10f;
inline constexpr float kC7 = 0x1.a01a02p-13f;
inline constexpr std::int32_t kExponentBias = 127;
inline constexpr int kMantissaBits = 23;
}  // namespace exp_f32_constants

/// e^x in float, at most 1 ULP from the correctly rounded result; identical, bit for bit, to
/// `exp_vector_f32` on every lane of every target. Special values as exp_scalar's.
inline float exp_scalar_f32(float x) noexcept {
  namespace c = exp_f32_constants;
  if (x != x) return x + x;
  float xc = x < c::kMinArg ? c::kMinArg : x;
  xc = xc > c::kMaxArg ? c::kMaxArg : xc;
  const float t = xc * c::kInvLn2 + c::kRoundShift;
  const float kd = t - c::kRoundShift;
  const std::int32_t k = std::bit_cast<std::int32_t>(t) - std::bit_cast<std::int32_t>(c::kRoundShift);
  const float hi = xc - kd * c::kLn2Hi;
  const float lo = kd * c::kLn2Lo;
  const float r = hi - lo;
  const float rc = (hi - r) - lo;
  // q(r) = 1/2! + r/3! + ... + r^5/7!: pairs c + c' r combined with r^2 (Estrin).
  const float r2 = r * r;
  const float a2 = c::kC2 + c::kC3 * r;
  const float a4 = c::kC4 + c::kC5 * r;
  const float a6 = c::kC6 + c::kC7 * r;
  const float q = a2 + r2 * (a4 + r2 * a6);
  const float s = 1.0f + r;
  const float sc = (1.0f - s) + r;
  const float p = s + ((sc + rc * s) + r2 * q);
  const std::int32_t k1 = k >> 1;
  const std::int32_t k2 = k - k1;
  const float s1 = std::bit_cast<float>(static_cast<std::uint32_t>(k1 + c::kExponentBias) << c::kMantissaBits);
  const float s2 = std::bit_cast<float>(static_cast<std::uint32_t>(k2 + c::kExponentBias) << c::kMantissaBits);
  return (p * s1) * s2;
}

/// The engine's e^x in the lanes' number type: exp_scalar for double, exp_scalar_f32 for float.
inline double exp_of(double x) noexcept { return exp_scalar(x); }
inline float exp_of(float x) noexcept { return exp_scalar_f32(x); }

/// out[i] = exp_scalar(x[i]) for every i, vectorised with Highway's dynamic dispatch (the best
/// target this CPU supports). out.size() == x.size(); out may be x.
void exp_array(std::span<const double> x, std::span<double> out);

}  // namespace soc::engine
