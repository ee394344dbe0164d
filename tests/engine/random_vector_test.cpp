// The vector Philox streams against the scalar ones, on every Highway target compiled in and
// supported by this CPU, at several widths (the target's full vector and capped tags of 4, 2 and
// 1 lanes): the known answers in every lane, and a long random script of masked draws (words,
// uniforms, bounded integers with per-lane bounds, including bounds that reject often), whose
// every active lane must give what a PhiloxStream with that lane's key gives. A batch processed
// at different widths, and through the dispatched fill_uniform, gives every run the same numbers.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/engine/random_vector_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/random-inl.hpp"

// hwy/foreach_target.h includes this whole file once per target: shared definitions once only.
#ifndef SOC_TESTS_ENGINE_RANDOM_VECTOR_TEST_SHARED_
#define SOC_TESTS_ENGINE_RANDOM_VECTOR_TEST_SHARED_
namespace soc::engine::test {
// A script of draws for kLanes streams.
enum class Op : std::uint8_t { kWord, kUniform, kBelow };
inline constexpr std::size_t kLanes = 16;  // a multiple of every width tested
struct Step {
  Op op;
  std::uint64_t active[kLanes];  // 0 or 1
  std::uint64_t bound[kLanes];   // for kBelow
};
}  // namespace soc::engine::test
#endif

HWY_BEFORE_NAMESPACE();
namespace soc::engine::test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace se = soc::engine::HWY_NAMESPACE;

// Blocks of kLanes streams through philox_block_vector, Lanes(du) at a time.
template <class DU>
void kat_lanes(DU du, const std::uint64_t* key, const std::uint64_t* block, std::uint64_t substream,
               std::uint64_t* first, std::uint64_t* second, std::size_t n) {
  for (std::size_t i = 0; i < n; i += hn::Lanes(du)) {
    hn::Vec<DU> f, s;
    se::philox_block_vector(du, hn::LoadU(du, key + i), hn::LoadU(du, block + i), substream, f, s);
    hn::StoreU(f, du, first + i);
    hn::StoreU(s, du, second + i);
  }
}

std::int64_t kat_all_widths(const std::uint64_t* key, const std::uint64_t* block,
                            std::uint64_t substream, std::uint64_t* first, std::uint64_t* second) {
  // "Full" is the target's full vector, capped at kLanes (a no-op on every x86 target).
  kat_lanes(hn::CappedTag<std::uint64_t, kLanes>(), key, block, substream, first, second, kLanes);
  kat_lanes(hn::CappedTag<std::uint64_t, 4>(), key, block, substream, first + kLanes,
            second + kLanes, kLanes);
  kat_lanes(hn::CappedTag<std::uint64_t, 1>(), key, block, substream, first + 2 * kLanes,
            second + 2 * kLanes, kLanes);
  return HWY_TARGET;
}

// Runs the script on groups of Lanes(d) streams; out[step * kLanes + lane] is the draw (a
// uniform as its bits), position[lane] the final position.
template <class D>
void run_script_at(D d, const std::uint64_t* keys, const Step* steps, std::size_t count,
                   std::uint64_t* out, std::uint64_t* position_out) {
  const hn::RebindToUnsigned<D> du;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t g = 0; g < kLanes; g += lanes) {
    const auto key = hn::LoadU(du, keys + g);
    auto position = hn::Zero(du);
    auto spare = hn::Zero(du);
    const std::uint64_t substream = 3;
    for (std::size_t s = 0; s < count; ++s) {
      const Step& st = steps[s];
      const auto active = hn::Ne(hn::LoadU(du, st.active + g), hn::Zero(du));
      std::uint64_t* o = out + s * kLanes + g;
      switch (st.op) {
        case Op::kWord:
          hn::StoreU(se::next_word_vector(du, key, substream, position, spare, active), du, o);
          break;
        case Op::kUniform: {
          const auto u =
              se::uniform_vector(d, key, substream, position, spare, hn::RebindMask(d, active));
          hn::StoreU(hn::BitCast(du, u), du, o);
          break;
        }
        case Op::kBelow:
          hn::StoreU(se::below_vector(du, key, substream, position, spare,
                                      hn::LoadU(du, st.bound + g), active),
                     du, o);
          break;
      }
    }
    hn::StoreU(position, du, position_out + g);
  }
}

// Four widths, each writing count * kLanes draws and kLanes positions.
std::int64_t run_script(const std::uint64_t* keys, const Step* steps, std::size_t count,
                        std::uint64_t* out, std::uint64_t* positions) {
  const std::size_t size = count * kLanes;
  run_script_at(hn::CappedTag<double, kLanes>(), keys, steps, count, out, positions);
  run_script_at(hn::CappedTag<double, 4>(), keys, steps, count, out + size, positions + kLanes);
  run_script_at(hn::CappedTag<double, 2>(), keys, steps, count, out + 2 * size,
                positions + 2 * kLanes);
  run_script_at(hn::CappedTag<double, 1>(), keys, steps, count, out + 3 * size,
                positions + 3 * kLanes);
  return HWY_TARGET;
}

// `rounds` uniforms for each run of a batch of n, processed in vectors of Lanes(d) runs and the
// tail one run at a time: out[round * n + run].
template <class D>
void batch_uniforms_at(D d, PhiloxBatch& batch, std::size_t rounds, double* out) {
  const hn::RebindToUnsigned<D> du;
  const std::size_t n = batch.size();
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t r = 0; r < rounds; ++r) {
    std::size_t i = 0;
    for (; i + lanes <= n; i += lanes) {
      hn::Vec<decltype(du)> key, position, spare;
      se::load_streams(du, batch, i, key, position, spare);
      const auto u =
          se::uniform_vector(d, key, batch.substream, position, spare, hn::FirstN(d, lanes));
      hn::StoreU(u, d, out + r * n + i);
      se::store_streams(du, batch, i, position, spare);
    }
    const hn::CappedTag<double, 1> d1;
    const hn::RebindToUnsigned<decltype(d1)> du1;
    for (; i < n; ++i) {
      hn::Vec<decltype(du1)> key, position, spare;
      se::load_streams(du1, batch, i, key, position, spare);
      const auto u =
          se::uniform_vector(d1, key, batch.substream, position, spare, hn::FirstN(d1, 1));
      hn::StoreU(u, d1, out + r * n + i);
      se::store_streams(du1, batch, i, position, spare);
    }
  }
}

void batch_uniforms(PhiloxBatch& batch, std::size_t rounds, int width, double* out) {
  switch (width) {
    case 1:
      batch_uniforms_at(hn::CappedTag<double, 1>(), batch, rounds, out);
      break;
    case 2:
      batch_uniforms_at(hn::CappedTag<double, 2>(), batch, rounds, out);
      break;
    case 4:
      batch_uniforms_at(hn::CappedTag<double, 4>(), batch, rounds, out);
      break;
    default:
      batch_uniforms_at(hn::ScalableTag<double>(), batch, rounds, out);
      break;
  }
}

}  // namespace soc::engine::test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include "tests/engine/hwy_targets.hpp"

namespace soc::engine::test {

HWY_EXPORT(kat_all_widths);
HWY_EXPORT(run_script);
HWY_EXPORT(batch_uniforms);

namespace {

class PhiloxVector : public TargetTest {};

TEST_P(PhiloxVector, KnownAnswersInEveryLane) {
  // Random123's three philox4x32-10 answers in the 64-bit layout: key = k1:k0, block = c1:c0,
  // substream = c3:c2, first = x1:x0, second = x3:x2.
  struct Answer {
    std::uint64_t key, block, substream, first, second;
  };
  const Answer answers[3] = {
      {0, 0, 0, 0xe169c58d6627e8d5u, 0x9b00dbd8bc57ac4cu},
      {~0ull, ~0ull, ~0ull, 0x41c83b0e408f276du, 0x6d5451fda20bc7c6u},
      {0x299f31d0a4093822u, 0x85a308d3243f6a88u, 0x0370734413198a2eu, 0x94fdccebd16cfe09u,
       0x24126ea15001e420u},
  };
  for (const Answer& a : answers) {
    std::vector<std::uint64_t> key(kLanes, a.key), block(kLanes, a.block);
    // Lanes hold other streams too: odd lanes a neighbouring block, which must not disturb them.
    for (std::size_t i = 1; i < kLanes; i += 2) block[i] = a.block + 1;
    std::vector<std::uint64_t> first(3 * kLanes, 1), second(3 * kLanes, 1);
    ASSERT_EQ(HWY_DYNAMIC_DISPATCH(kat_all_widths)(key.data(), block.data(), a.substream,
                                                   first.data(), second.data()),
              GetParam());
    const PhiloxBlock next = philox_block(a.key, a.substream, a.block + 1);
    for (std::size_t w = 0; w < 3; ++w) {
      for (std::size_t i = 0; i < kLanes; ++i) {
        const bool odd = i % 2 == 1;
        EXPECT_EQ(first[w * kLanes + i], odd ? next.first : a.first)
            << "width " << w << " lane " << i;
        EXPECT_EQ(second[w * kLanes + i], odd ? next.second : a.second)
            << "width " << w << " lane " << i;
      }
    }
  }
}

std::vector<Step> make_script(std::size_t count) {
  std::mt19937_64 gen(2024);
  const std::uint64_t bounds[] = {1, 2, 4, 6, 7, 49, 1000, 0x80000001u, 0xC0000000u, 0xFFFFFFFFu};
  std::vector<Step> steps(count);
  for (std::size_t s = 0; s < count; ++s) {
    Step& st = steps[s];
    st.op = static_cast<Op>(gen() % 3);
    const int pattern = static_cast<int>(gen() % 8);
    for (std::size_t i = 0; i < kLanes; ++i) {
      // All lanes, none, or each lane with probability 7/8 or 1/2.
      st.active[i] = pattern == 0   ? 1
                     : pattern == 1 ? 0
                     : pattern < 5  ? (gen() % 8 != 0)
                                    : gen() % 2;
      // One shared bound (the common case: an action count) or one per lane.
      st.bound[i] = bounds[(pattern % 2 == 0 ? s : gen()) % std::size(bounds)];
    }
  }
  return steps;
}

TEST_P(PhiloxVector, EveryLaneIsItsScalarStream) {
  std::vector<std::uint64_t> keys(kLanes);
  for (std::size_t i = 0; i < kLanes; ++i) keys[i] = 0x1234567ull * (i + 1) ^ (i << 40);
  const std::size_t count = 4000;
  const std::vector<Step> steps = make_script(count);
  std::vector<std::uint64_t> out(4 * count * kLanes, 0), positions(4 * kLanes, 0);
  ASSERT_EQ(HWY_DYNAMIC_DISPATCH(run_script)(keys.data(), steps.data(), count, out.data(),
                                             positions.data()),
            GetParam());

  // The reference, lane by lane.
  std::vector<std::uint64_t> want(count * kLanes, 0);
  std::vector<PhiloxStream> streams;
  for (std::uint64_t k : keys) streams.emplace_back(k, 3);
  std::uint64_t rejections = 0;
  for (std::size_t s = 0; s < count; ++s) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      if (!steps[s].active[i]) continue;
      PhiloxStream& r = streams[i];
      const std::uint64_t before = r.position();
      switch (steps[s].op) {
        case Op::kWord:
          want[s * kLanes + i] = r.next();
          break;
        case Op::kUniform:
          want[s * kLanes + i] = std::bit_cast<std::uint64_t>(r.uniform());
          break;
        case Op::kBelow:
          want[s * kLanes + i] = r.below(static_cast<std::uint32_t>(steps[s].bound[i]));
          rejections += r.position() - before - 1;
          break;
      }
    }
  }
  EXPECT_GT(rejections, 100u) << "the script should exercise below()'s rejection loop";

  const char* widths[4] = {"full", "capped 4", "capped 2", "capped 1"};
  for (std::size_t w = 0; w < 4; ++w) {
    std::size_t mismatches = 0;
    for (std::size_t s = 0; s < count; ++s) {
      for (std::size_t i = 0; i < kLanes; ++i) {
        if (!steps[s].active[i]) continue;
        if (out[w * count * kLanes + s * kLanes + i] != want[s * kLanes + i] && ++mismatches <= 5) {
          ADD_FAILURE() << widths[w] << ": step " << s << " lane " << i << " op "
                        << static_cast<int>(steps[s].op);
        }
      }
    }
    EXPECT_EQ(mismatches, 0u) << widths[w];
    for (std::size_t i = 0; i < kLanes; ++i) {
      EXPECT_EQ(positions[w * kLanes + i], streams[i].position()) << widths[w] << " lane " << i;
    }
  }
}

// A batch of runs whose size is no multiple of any width: every width, and fill_uniform (the
// library's dispatched entry point), give every run the numbers of its own scalar stream.
TEST_P(PhiloxVector, BatchWidthDoesNotChangeAnyRun) {
  const std::size_t runs = 37, rounds = 9;
  std::vector<std::uint64_t> keys(runs);
  for (std::size_t i = 0; i < runs; ++i) keys[i] = 0xfeedull + 0x9e3779b97f4a7c15ull * i;
  std::vector<double> want(rounds * runs);
  for (std::size_t i = 0; i < runs; ++i) {
    PhiloxStream s(keys[i], 5);
    for (std::size_t r = 0; r < rounds; ++r) want[r * runs + i] = s.uniform();
  }
  for (int width : {0, 1, 2, 4}) {
    PhiloxBatch batch(keys, 5);
    std::vector<double> got(rounds * runs);
    HWY_DYNAMIC_DISPATCH(batch_uniforms)(batch, rounds, width, got.data());
    for (std::size_t k = 0; k < got.size(); ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(got[k]), std::bit_cast<std::uint64_t>(want[k]))
          << "width " << width << ", round " << k / runs << ", run " << k % runs;
    }
    for (std::size_t i = 0; i < runs; ++i) ASSERT_EQ(batch.position[i], rounds);
  }
  PhiloxBatch batch(keys, 5);
  std::vector<double> row(runs);
  for (std::size_t r = 0; r < rounds; ++r) {
    fill_uniform(batch, row);
    for (std::size_t i = 0; i < runs; ++i) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(row[i]),
                std::bit_cast<std::uint64_t>(want[r * runs + i]))
          << "fill_uniform, round " << r << ", run " << i;
    }
  }
}

SOC_INSTANTIATE_FOR_TARGETS(PhiloxVector);

}  // namespace
}  // namespace soc::engine::test
#endif  // HWY_ONCE
