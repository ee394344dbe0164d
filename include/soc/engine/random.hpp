#pragma once
// The engine's random streams: Philox4x32-10, counter-based, one stream per run.
//
// Why counter-based. The lockstep engine steps many runs at once, one run per SIMD lane, and a
// run's numbers must not depend on the batch width, the SIMD target or the lane. With a
// counter-based generator (Salmon, Moraes, Dror & Shaw 2011, "Parallel random numbers: as easy
// as 1, 2, 3") the n-th number of a stream is a pure function of (key, n): a keyed bijection
// applied to the counter n. A run's stream is therefore fully described by its key and how many
// numbers it has drawn; nothing is shared between lanes, nothing depends on which lanes happen
// to be batched together, and a vector of lanes computes exactly what a loop over lanes would.
// (A state-based generator such as xoshiro256++ would work too, one state per lane, but then a
// stream is a sequence that must be stepped; here any position can also be computed directly,
// `philox_word`, which the tests use as the definition.)
//
// Philox4x32-10 maps a 128-bit counter and a 64-bit key through 10 rounds of two 32x32->64
// multiplies and xors. Salmon et al. found it passing TestU01's BigCrush with every key and
// counter pattern they tried (10 rounds are their recommended margin over the 7 that passed);
// it vectorises with the 32-bit even-lane multiply every SIMD target has; and its known-answer
// vectors from Random123 are checked in tests/engine/random_test.cpp and random_vector_test.cpp.
//
// The layout used here (scalar and vector alike):
//   key      = the run's 64-bit stream key, soc::stream_key(seed, experiment, agent, run)
//              (include/soc/core/random.hpp): Philox key words k0 = low 32 bits, k1 = high 32.
//   counter  = (c0, c1) = the block index b (low, high 32 bits), (c2, c3) = a 64-bit substream
//              number (0 unless a caller wants several independent streams per run).
//   words    = block b gives four 32-bit outputs x0..x3; the stream's 64-bit words are
//              word(2b) = x1:x0 and word(2b + 1) = x3:x2 (high:low).
//   uniform  = (word >> 11) * 2^-53: 53 random bits, in [0, 1), exactly representable.
//   below(n) = Lemire's multiply-and-reject (2019) on the word's high 32 bits, for
//              1 <= n < 2^32: exactly uniform on [0, n), one word per attempt; an attempt is
//              rejected with probability (2^32 mod n) / 2^32, below 2^-29 for n < 8.
// Every draw consumes whole 64-bit words, so a stream's position is a single word count.
//
// These numbers are not those of soc::Rng (PCG64); the engine's runs are a new sequence.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace soc::engine {

namespace philox {
/// The round multipliers and the Weyl key increments of Philox4x32 (Salmon et al. 2011).
inline constexpr std::uint32_t kM0 = 0xD2511F53u;
inline constexpr std::uint32_t kM1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kW0 = 0x9E3779B9u;  // golden ratio
inline constexpr std::uint32_t kW1 = 0xBB67AE85u;  // sqrt(3) - 1
inline constexpr int kRounds = 10;
}  // namespace philox

/// Philox4x32-R on Random123's layout: counter words c0..c3, key words k0, k1. Round i (from 0)
/// uses the key bumped i times by (kW0, kW1). The engine's streams use R = philox::kRounds; other
/// round counts are for the tests of the streams' quality (tests/engine/stream_quality_test.cpp).
template <int kR>
constexpr std::array<std::uint32_t, 4> philox4x32(std::array<std::uint32_t, 4> c,
                                                  std::array<std::uint32_t, 2> k) noexcept {
  for (int round = 0; round < kR; ++round) {
    const std::uint64_t p0 = std::uint64_t{philox::kM0} * c[0];
    const std::uint64_t p1 = std::uint64_t{philox::kM1} * c[2];
    const auto hi0 = static_cast<std::uint32_t>(p0 >> 32);
    const auto lo0 = static_cast<std::uint32_t>(p0);
    const auto hi1 = static_cast<std::uint32_t>(p1 >> 32);
    const auto lo1 = static_cast<std::uint32_t>(p1);
    c = {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
    k = {k[0] + philox::kW0, k[1] + philox::kW1};
  }
  return c;
}
/// Philox4x32-10, the engine's.
constexpr std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> c,
                                                     std::array<std::uint32_t, 2> k) noexcept {
  return philox4x32<philox::kRounds>(c, k);
}

/// The two 64-bit words of block `block` of stream (key, substream).
struct PhiloxBlock {
  std::uint64_t first;   // word 2 * block:     x1:x0
  std::uint64_t second;  // word 2 * block + 1: x3:x2
};
template <int kR = philox::kRounds>
constexpr PhiloxBlock philox_block(std::uint64_t key, std::uint64_t substream,
                                   std::uint64_t block) noexcept {
  const auto x = philox4x32<kR>(
      {static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32),
       static_cast<std::uint32_t>(substream), static_cast<std::uint32_t>(substream >> 32)},
      {static_cast<std::uint32_t>(key), static_cast<std::uint32_t>(key >> 32)});
  return {(std::uint64_t{x[1]} << 32) | x[0], (std::uint64_t{x[3]} << 32) | x[2]};
}

/// Word `index` of stream (key, substream): the definition every generator here follows.
constexpr std::uint64_t philox_word(std::uint64_t key, std::uint64_t substream,
                                    std::uint64_t index) noexcept {
  const PhiloxBlock b = philox_block(key, substream, index >> 1);
  return (index & 1) == 0 ? b.first : b.second;
}

/// A uniform double in [0, 1) from a word: its top 53 bits times 2^-53 (both steps exact).
constexpr double uniform_from_word(std::uint64_t word) noexcept {
  return static_cast<double>(word >> 11) * 0x1.0p-53;
}

/// Lemire's rejection threshold 2^32 mod n for a bound 1 <= n < 2^32 (computed as
/// (2^32 - n) mod n in 32-bit arithmetic).
constexpr std::uint32_t below_threshold(std::uint32_t n) noexcept {
  return (0u - n) % n;
}

/// One run's stream, scalar. Computes a block every second word and keeps its second word.
class PhiloxStream {
 public:
  explicit constexpr PhiloxStream(std::uint64_t key, std::uint64_t substream = 0) noexcept
      : key_(key), substream_(substream) {}

  /// The next 64-bit word: philox_word(key, substream, position()), then position() + 1.
  constexpr std::uint64_t next() noexcept {
    std::uint64_t w;
    if ((position_ & 1) == 0) {
      const PhiloxBlock b = philox_block(key_, substream_, position_ >> 1);
      w = b.first;
      spare_ = b.second;
    } else {
      w = spare_;
    }
    ++position_;
    return w;
  }
  /// Uniform double in [0, 1) with 53 random bits; one word.
  constexpr double uniform() noexcept { return uniform_from_word(next()); }
  /// Uniform integer in [0, n), 1 <= n < 2^32, exactly; one word per attempt.
  constexpr std::uint32_t below(std::uint32_t n) noexcept {
    std::uint64_t m = (next() >> 32) * n;
    if (static_cast<std::uint32_t>(m) < n) {
      const std::uint32_t threshold = below_threshold(n);
      while (static_cast<std::uint32_t>(m) < threshold) m = (next() >> 32) * n;
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  constexpr std::uint64_t key() const noexcept { return key_; }
  constexpr std::uint64_t substream() const noexcept { return substream_; }
  /// Words drawn so far.
  constexpr std::uint64_t position() const noexcept { return position_; }

 private:
  std::uint64_t key_;
  std::uint64_t substream_;
  std::uint64_t position_ = 0;
  std::uint64_t spare_ = 0;  // second word of block position_ / 2, valid when position_ is odd
};

/// The streams of a batch of runs, structure of arrays: entry i is run i's stream, in the same
/// state a PhiloxStream(key[i], substream) would be after position[i] words. The vector code
/// (random-inl.hpp) loads a vector of entries, draws, and stores them back; which entries share
/// a vector changes nothing. One substream for the whole batch: the streams of a batch serve
/// the same purpose.
struct PhiloxBatch {
  std::vector<std::uint64_t> key;
  std::vector<std::uint64_t> position;
  std::vector<std::uint64_t> spare;
  std::uint64_t substream = 0;

  PhiloxBatch() = default;
  explicit PhiloxBatch(std::span<const std::uint64_t> keys, std::uint64_t sub = 0)
      : key(keys.begin(), keys.end()),
        position(keys.size(), 0),
        spare(keys.size(), 0),
        substream(sub) {}
  std::size_t size() const noexcept { return key.size(); }
  /// n entries, each at the start of the stream of key 0.
  void resize(std::size_t n) {
    key.assign(n, 0);
    position.assign(n, 0);
    spare.assign(n, 0);
  }
  /// Entry i starts the stream of `key` (position 0).
  void seed(std::size_t i, std::uint64_t stream_key) {
    key[i] = stream_key;
    position[i] = 0;
    spare[i] = 0;
  }
};

/// One uniform for every run of the batch (out.size() == batch.size()), vectorised with Highway's
/// dynamic dispatch (the best target this CPU supports). Identical to calling
/// PhiloxStream::uniform() run by run.
void fill_uniform(PhiloxBatch& batch, std::span<double> out);

}  // namespace soc::engine
