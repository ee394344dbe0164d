// The scalar Philox4x32-10 streams: Random123's known answers, the stream layout, the draws and
// their statistics.
#include "soc/engine/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

using soc::engine::philox4x32_10;
using soc::engine::PhiloxStream;

struct KnownAnswer {
  std::array<std::uint32_t, 4> counter;
  std::array<std::uint32_t, 2> key;
  std::array<std::uint32_t, 4> expected;
};

// Random123's kat_vectors for philox4x32 with 10 rounds (Salmon et al. 2011).
constexpr std::array<KnownAnswer, 3> kKnownAnswers = {{
    {{0x00000000, 0x00000000, 0x00000000, 0x00000000},
     {0x00000000, 0x00000000},
     {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
}};

// The function is constexpr: the first answer is also checked by the compiler.
static_assert(philox4x32_10({0, 0, 0, 0}, {0, 0}) ==
              std::array<std::uint32_t, 4>{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8});

TEST(EnginePhilox, KnownAnswerVectors) {
  for (const KnownAnswer& kat : kKnownAnswers) {
    EXPECT_EQ(philox4x32_10(kat.counter, kat.key), kat.expected);
  }
}

TEST(EnginePhilox, BlockLayoutPacksTheKnownAnswers) {
  // The third answer through the 64-bit layout: block = c1:c0, substream = c3:c2, key = k1:k0.
  const soc::engine::PhiloxBlock b =
      soc::engine::philox_block(0x299f31d0a4093822, 0x0370734413198a2e, 0x85a308d3243f6a88);
  EXPECT_EQ(b.first, 0x94fdccebd16cfe09u);
  EXPECT_EQ(b.second, 0x24126ea15001e420u);
  const soc::engine::PhiloxBlock zero = soc::engine::philox_block(0, 0, 0);
  EXPECT_EQ(zero.first, 0xe169c58d6627e8d5u);
  EXPECT_EQ(zero.second, 0x9b00dbd8bc57ac4cu);
}

TEST(EnginePhilox, StreamIsTheCounterSequence) {
  const std::uint64_t key = 0x0123456789abcdef;
  PhiloxStream s(key, 7);
  for (std::uint64_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(s.position(), i);
    ASSERT_EQ(s.next(), soc::engine::philox_word(key, 7, i)) << i;
  }
  // Keys and substreams name different streams.
  EXPECT_NE(PhiloxStream(key).next(), PhiloxStream(key + 1).next());
  EXPECT_NE(PhiloxStream(key, 0).next(), PhiloxStream(key, 1).next());
  EXPECT_EQ(PhiloxStream(key, 3).next(), PhiloxStream(key, 3).next());
}

TEST(EnginePhilox, UniformIsTheTop53Bits) {
  PhiloxStream s(99), t(99);
  for (int i = 0; i < 1000; ++i) {
    const double u = s.uniform();
    const std::uint64_t w = t.next();
    ASSERT_EQ(u, static_cast<double>(w >> 11) / 9007199254740992.0);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
  EXPECT_EQ(soc::engine::uniform_from_word(~std::uint64_t{0}), 1.0 - 0x1p-53);
  EXPECT_EQ(soc::engine::uniform_from_word(0), 0.0);
}

TEST(EnginePhilox, BelowStaysInRangeAndConsumesOneWordPerAttempt) {
  PhiloxStream s(5);
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(s.below(1), 0u);
  EXPECT_EQ(s.position(), 10000u);  // n = 1 never rejects
  for (std::uint32_t n : {2u, 3u, 6u, 7u, 1000u, 0x80000001u, 0xC0000000u, 0xFFFFFFFFu}) {
    for (int i = 0; i < 10000; ++i) ASSERT_LT(s.below(n), n);
  }
  // The threshold is 2^32 mod n.
  EXPECT_EQ(soc::engine::below_threshold(1), 0u);
  EXPECT_EQ(soc::engine::below_threshold(6), (std::uint64_t{1} << 32) % 6);
  EXPECT_EQ(soc::engine::below_threshold(0xC0000000u), 0x40000000u);
  EXPECT_EQ(soc::engine::below_threshold(0xFFFFFFFFu), 1u);
  // The first draw of below(n) is floor(n * (word >> 32) / 2^32) when it is accepted.
  PhiloxStream a(11), b(11);
  const std::uint64_t w = b.next();
  EXPECT_EQ(a.below(10), static_cast<std::uint32_t>(((w >> 32) * 10) >> 32));
}

TEST(EnginePhilox, BelowRejectsWhereLemireSays) {
  // n = 3 * 2^30: the threshold is 2^32 mod n = 2^30 and the low half of m = x * n is
  // (3x mod 4) * 2^30, below the threshold exactly when it is 0: a quarter of the attempts
  // reject, each costing one more word.
  PhiloxStream s(0xabc);
  const int draws = 100000;
  for (int i = 0; i < draws; ++i) s.below(0xC0000000u);
  const double attempts_per_draw = static_cast<double>(s.position()) / draws;
  EXPECT_NEAR(attempts_per_draw, 4.0 / 3.0, 0.01);  // geometric, success probability 3/4
}

// 10^6 uniforms: mean 1/2 and variance 1/12. The standard error of the mean is
// sqrt(1/12 / 10^6) = 2.9e-4 and that of the variance sqrt((1/80 - 1/144) / 10^6) = 7.5e-5;
// the tolerances are 5 of those.
TEST(EnginePhilox, UniformMeanAndVariance) {
  for (std::uint64_t key : {0ull, 1ull, 0x9e3779b97f4a7c15ull}) {
    PhiloxStream s(key);
    const int n = 1000000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double u = s.uniform();
      sum += u;
      sum2 += u * u;
    }
    const double mean = sum / n;
    const double var = sum2 / n - mean * mean;
    std::printf("  key %#llx: mean %.6f (1/2), variance %.6f (1/12 = %.6f)\n",
                static_cast<unsigned long long>(key), mean, var, 1.0 / 12.0);
    EXPECT_NEAR(mean, 0.5, 5 * 2.9e-4) << "key " << key;
    EXPECT_NEAR(var, 1.0 / 12.0, 5 * 7.5e-5) << "key " << key;
  }
}

// Pearson's chi-square of 10^6 draws of below(n) in k equal bins, against the 0.999 quantile of
// chi-square with k - 1 degrees of freedom: a correct generator fails one key in a thousand, and
// the keys are fixed, so the test is deterministic.
double chi_square(PhiloxStream& s, std::uint32_t n, std::uint32_t bins, int draws) {
  std::vector<double> count(bins, 0.0);
  const std::uint64_t width = n / bins;  // n is a multiple of bins here
  for (int i = 0; i < draws; ++i) count[s.below(n) / width] += 1;
  const double expected = static_cast<double>(draws) / bins;
  double chi2 = 0;
  for (double c : count) chi2 += (c - expected) * (c - expected) / expected;
  std::printf("  below(%u), %u bins, %d draws: chi-square %.2f (%u degrees of freedom)\n", n, bins,
              draws, chi2, bins - 1);
  return chi2;
}

TEST(EnginePhilox, BelowChiSquare) {
  PhiloxStream s(0x5eed);
  // Six actions: 5 degrees of freedom, 0.999 quantile 20.52.
  EXPECT_LT(chi_square(s, 6, 6, 1000000), 20.52);
  // Seven values (no power of two divides it): 6 degrees of freedom, 22.46.
  EXPECT_LT(chi_square(s, 7, 7, 1000000), 22.46);
  // A bound that rejects a quarter of the attempts, in 12 bins of 2^28: 11 degrees of freedom,
  // 31.26. Uniformity here depends on the rejection being right.
  EXPECT_LT(chi_square(s, 0xC0000000u, 12, 1000000), 31.26);
}

}  // namespace
