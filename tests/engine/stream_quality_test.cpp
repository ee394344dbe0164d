// The quality of the engine's random streams, by tests of our own that would catch a broken
// stream (docs/model.md 14.2): 10^8 words, drawn as the engine draws them (1000 streams keyed as
// runs are, 10^5 words each), and five statistics, each a z-score against what independent
// uniform words give:
//
//   high16    chi-square of the words' top 16 bits (the bits uniform() and below() use first) in
//             2^16 bins: z = (X2 - df) / sqrt(2 df), df = 2^16 - 1;
//   low16     the same for the low 16 bits;
//   pairs     chi-square of the top 8 bits of non-overlapping pairs of consecutive words of a
//             stream, in 2^16 cells;
//   serial    the lag-1 correlation of consecutive uniforms of a stream, z = r sqrt(N);
//   neighbour the correlation of word k of the streams of runs r and r + 1 (keys that differ in
//             one input of the key hash), z = r sqrt(N).
//
// The rule, stated before the first run: every |z| below 5 (for independent words each |z| > 5
// has probability about 6e-7; the draws are fixed, so the test is deterministic). The engine's
// Philox4x32-10 and the 7 rounds Salmon et al. (2011) found the fewest to pass TestU01's
// BigCrush must pass, and so must xoshiro128++ (the float lanes' streams, 32-bit words: the top
// and low 16 bits of each); with one or two rounds Philox is not random, and the same statistics
// must say so (at least one |z| far above 5), or the test could not catch a broken stream.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "soc/core/random.hpp"
#include "soc/engine/random.hpp"
#include "soc/engine/xoshiro.hpp"

namespace soc::engine {
namespace {

constexpr std::size_t kStreams = 1000;
constexpr std::size_t kWords = 100'000;  // per stream, even

struct Quality {
  double high16 = 0, low16 = 0, pairs = 0, serial = 0, neighbour = 0;
  [[nodiscard]] double worst() const {
    double w = 0;
    for (double z : {high16, low16, pairs, serial, neighbour}) w = std::max(w, std::abs(z));
    return w;
  }
};

double chi_square_z(const std::vector<std::uint64_t>& counts, double n) {
  const double expected = n / static_cast<double>(counts.size());
  double x2 = 0;
  for (const std::uint64_t c : counts) {
    const double d = static_cast<double>(c) - expected;
    x2 += d * d / expected;
  }
  const double df = static_cast<double>(counts.size() - 1);
  return (x2 - df) / std::sqrt(2.0 * df);
}

// The words of one stream as the engine draws them: Philox4x32-R's 64-bit words (two a block),
// and xoshiro128++'s 32-bit words (the float lanes' streams, xoshiro.hpp).
template <int kR>
struct PhiloxWords {
  using Word = std::uint64_t;
  static constexpr int kBits = 64;
  explicit PhiloxWords(std::uint64_t k) : key(k) {}
  Word next() {
    if ((position & 1) == 0) {
      const PhiloxBlock b = philox_block<kR>(key, 0, position >> 1);
      spare = b.second;
      ++position;
      return b.first;
    }
    ++position;
    return spare;
  }
  static double uniform(Word w) { return uniform_from_word(w); }
  std::uint64_t key, position = 0, spare = 0;
};
struct XoshiroWords {
  using Word = std::uint32_t;
  static constexpr int kBits = 32;
  explicit XoshiroWords(std::uint64_t key) : x(key) {}
  Word next() { return x.next(); }
  // Xoshiro128pp::uniform's map of a word (the float, exactly, as a double).
  static double uniform(Word w) { return Xoshiro128pp::uniform_from_word(w); }
  Xoshiro128pp x;
};

template <class Words>
Quality measure(const std::string& name) {
  constexpr int kShift16 = Words::kBits - 16, kShift8 = Words::kBits - 8;
  std::vector<std::uint64_t> high(1u << 16), low(1u << 16), pairs(1u << 16);
  std::vector<double> previous(kWords), current(kWords);
  double sxy = 0, sxx = 0, nx = 0;  // lag 1, centred at the uniform's mean 1/2
  double cxy = 0, cxx = 0, cyy = 0, nc = 0;  // neighbouring streams
  for (std::size_t r = 0; r < kStreams; ++r) {
    Words stream(stream_key(0, "quality", "streams", r));
    for (std::size_t k = 0; k < kWords; k += 2) {
      const auto first = stream.next();
      const auto second = stream.next();
      for (const auto w : {first, second}) {
        ++high[w >> kShift16];
        ++low[w & 0xFFFF];
      }
      ++pairs[((first >> kShift8) << 8) | (second >> kShift8)];
      current[k] = Words::uniform(first) - 0.5;
      current[k + 1] = Words::uniform(second) - 0.5;
    }
    for (std::size_t k = 0; k + 1 < kWords; ++k) sxy += current[k] * current[k + 1];
    for (std::size_t k = 0; k < kWords; ++k) sxx += current[k] * current[k];
    nx += static_cast<double>(kWords - 1);
    if (r > 0) {
      for (std::size_t k = 0; k < kWords; ++k) {
        cxy += previous[k] * current[k];
        cxx += previous[k] * previous[k];
        cyy += current[k] * current[k];
      }
      nc += static_cast<double>(kWords);
    }
    std::swap(previous, current);
  }
  const double n = static_cast<double>(kStreams * kWords);
  Quality q;
  q.high16 = chi_square_z(high, n);
  q.low16 = chi_square_z(low, n);
  q.pairs = chi_square_z(pairs, n / 2);
  // Correlations about the known mean 1/2; their standard errors are 1/sqrt(N) under independence.
  q.serial = sxy / (sxx * nx / n) * std::sqrt(nx);
  q.neighbour = cxy / std::sqrt(cxx * cyy) * std::sqrt(nc);
  std::printf("%s, %g words: z high16 %.2f, low16 %.2f, pairs %.2f, serial %.2f, neighbour %.2f\n", name.c_str(), n,
              q.high16, q.low16, q.pairs, q.serial, q.neighbour);
  return q;
}
template <int kR>
Quality measure() {
  return measure<PhiloxWords<kR>>("Philox4x32-" + std::to_string(kR));
}

TEST(StreamQuality, TheEnginesStreamsLookIndependentAndUniform) {
  // The round count the test reads is the engine's, word for word.
  EXPECT_EQ(philox_block<philox::kRounds>(7, 0, 3).first, philox_word(7, 0, 6));
  EXPECT_EQ(philox_block<philox::kRounds>(7, 0, 3).second, philox_word(7, 0, 7));
  const Quality q = measure<philox::kRounds>();
  EXPECT_LT(q.worst(), 5.0);
}

TEST(StreamQuality, SevenRoundsLookIndependentAndUniform) { EXPECT_LT(measure<7>().worst(), 5.0); }

// The float lanes' streams.
TEST(StreamQuality, TheFloatLanesStreamsLookIndependentAndUniform) {
  EXPECT_LT(measure<XoshiroWords>("xoshiro128++").worst(), 5.0);
}

TEST(StreamQuality, TheTestsCatchABrokenStream) {
  EXPECT_GT(measure<1>().worst(), 50.0);
  EXPECT_GT(measure<2>().worst(), 50.0);
}

}  // namespace
}  // namespace soc::engine
