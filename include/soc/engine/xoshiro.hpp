#pragma once
// The float lanes' random streams: xoshiro128++ (Blackman & Vigna, "Scrambled linear
// pseudorandom number generators", ACM TOMS 2021), one state per run.
//
// Why a state-based generator here, where the double lanes use Philox (random.hpp). A float
// lane is 32 bits wide, 16 to an AVX-512 vector, and a draw needs 24 bits (a float uniform) or a
// few (below(n) for n <= 256). Philox4x32 would give four such words per block but needs a
// 32 x 32 -> 64 multiply, which 32-bit lanes do in two halves, and three spare words per lane.
// xoshiro128++ is four 32-bit words of state per lane and eleven adds, xors, shifts and rotates
// per word, with no multiply. The run owns its state (seeded from its stream key), so its
// numbers do not depend on the lane, the width or the target, as Philox's do not; what is given
// up is random access to a stream's n-th word, which no result needs (the tests step the scalar
// Xoshiro128pp, the definition, and compare).
//
// Quality. The authors report xoshiro128++ passing BigCrush and PractRand to 32 TB with no
// systematic failure (its period is 2^128 - 1; the ++ scrambler has no weak low bits, unlike
// xoshiro128+). tests/engine/stream_quality_test.cpp runs soc's own check on it (uniformity of
// the top and low bits, pairs, lag-1 and neighbouring runs' streams at 10^8 words, the rule
// stated first), as it does on Philox.
//
// The layout (scalar and vector alike):
//   seed     = the run's 64-bit stream key (soc::stream_key): two SplitMix64 words of it,
//              z1 = splitmix64(key), z2 = splitmix64(key + golden), give s0 = low(z1),
//              s1 = high(z1), s2 = low(z2), s3 = high(z2). SplitMix64 is a bijection of its
//              input, so z1 and z2 are not both zero and the state is never all zero.
//   word     = xoshiro128++'s output, rotl(s0 + s3, 7) + s0, then the state advances.
//   uniform  = (word >> 8) * 2^-24: 24 random bits, in [0, 1), exactly representable in float.
//   below(n) = Lemire's multiply-and-reject on the word's top 24 bits, for 1 <= n <= 256:
//              m = (word >> 8) * n (below 2^32), accepted when m mod 2^24 >= 2^24 mod n, the
//              result m >> 24; exactly uniform on [0, n), one word per attempt (rejected with
//              probability (2^24 mod n) / 2^24: 2^-24 for n = 3, 0 for n = 1, 2 and 4).
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace soc::engine {

namespace xoshiro {
inline constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;
/// The largest bound below(n) takes.
inline constexpr std::uint32_t kMaxBound = 256;

/// SplitMix64's output for input z (Steele, Lea & Flood 2014): z + golden, then its mix.
constexpr std::uint64_t splitmix64(std::uint64_t z) noexcept {
  z += kGolden;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
constexpr std::uint32_t rotl(std::uint32_t x, int k) noexcept { return (x << k) | (x >> (32 - k)); }
/// The rejection threshold 2^24 mod n of below(n).
constexpr std::uint32_t below_threshold(std::uint32_t n) noexcept { return (std::uint32_t{1} << 24) % n; }
}  // namespace xoshiro

/// One run's stream, scalar: the definition the vector streams (xoshiro-inl.hpp) follow.
class Xoshiro128pp {
 public:
  explicit constexpr Xoshiro128pp(std::uint64_t key) noexcept {
    const std::uint64_t z1 = xoshiro::splitmix64(key);
    const std::uint64_t z2 = xoshiro::splitmix64(key + xoshiro::kGolden);
    s_[0] = static_cast<std::uint32_t>(z1);
    s_[1] = static_cast<std::uint32_t>(z1 >> 32);
    s_[2] = static_cast<std::uint32_t>(z2);
    s_[3] = static_cast<std::uint32_t>(z2 >> 32);
  }

  /// A stream in a given state (not all zero), for the tests.
  static constexpr Xoshiro128pp from_state(std::uint32_t s0, std::uint32_t s1, std::uint32_t s2,
                                           std::uint32_t s3) noexcept {
    Xoshiro128pp x(0);
    x.s_[0] = s0, x.s_[1] = s1, x.s_[2] = s2, x.s_[3] = s3;
    return x;
  }

  /// The next 32-bit word.
  constexpr std::uint32_t next() noexcept {
    const std::uint32_t result = xoshiro::rotl(s_[0] + s_[3], 7) + s_[0];
    const std::uint32_t t = s_[1] << 9;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = xoshiro::rotl(s_[3], 11);
    return result;
  }
  /// Uniform float in [0, 1) with 24 random bits; one word.
  constexpr float uniform() noexcept { return uniform_from_word(next()); }
  /// A word's uniform: its top 24 bits times 2^-24 (both steps exact).
  static constexpr float uniform_from_word(std::uint32_t word) noexcept {
    return static_cast<float>(word >> 8) * 0x1.0p-24f;
  }
  /// Uniform integer in [0, n), 1 <= n <= 256 (xoshiro::kMaxBound), exactly; one word per attempt.
  constexpr std::uint32_t below(std::uint32_t n) noexcept {
    std::uint32_t m = (next() >> 8) * n;
    if ((m & 0xFFFFFFu) < n) {
      const std::uint32_t threshold = xoshiro::below_threshold(n);
      while ((m & 0xFFFFFFu) < threshold) m = (next() >> 8) * n;
    }
    return m >> 24;
  }
  [[nodiscard]] constexpr std::uint32_t state(std::size_t i) const noexcept { return s_[i]; }

 private:
  std::uint32_t s_[4]{};
};

/// The streams of a batch of runs, structure of arrays: entry i of s[k] is word k of run i's
/// state. The vector code loads a vector of entries, draws and stores them back.
struct XoshiroBatch {
  std::vector<std::uint32_t> s[4];

  void resize(std::size_t n) {
    for (auto& v : s) v.assign(n, 0);
  }
  /// Entry i starts the stream of `key`.
  void seed(std::size_t i, std::uint64_t key) {
    const Xoshiro128pp x(key);
    for (std::size_t k = 0; k < 4; ++k) s[k][i] = x.state(k);
  }
  [[nodiscard]] std::size_t size() const noexcept { return s[0].size(); }
};

}  // namespace soc::engine
