// The float lanes' streams (xoshiro.hpp): the scalar Xoshiro128pp against known answers, and the
// vector streams (xoshiro-inl.hpp) against the scalar one on every Highway target compiled in and
// supported by this CPU, at the target's full width and capped tags of 8, 4 and 1 lanes: a long
// random script of masked draws (words, uniforms, bounded integers with per-lane bounds, some of
// which reject often), whose every active lane must give what an Xoshiro128pp with that lane's key
// gives, and whose inactive lanes must not move.
#include <bit>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/engine/xoshiro_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/xoshiro-inl.hpp"

#ifndef SOC_TESTS_ENGINE_XOSHIRO_TEST_SHARED_
#define SOC_TESTS_ENGINE_XOSHIRO_TEST_SHARED_
namespace soc::engine::test {
enum class XOp : std::uint8_t { kWord, kUniform, kBelow };
inline constexpr std::size_t kXLanes = 16;  // a multiple of every width tested
struct XStep {
  XOp op;
  std::uint32_t active[kXLanes];  // 0 or 1
  std::uint32_t bound[kXLanes];   // for kBelow, in [1, 256]
};
}  // namespace soc::engine::test
#endif

HWY_BEFORE_NAMESPACE();
namespace soc::engine::test::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
namespace se = soc::engine::HWY_NAMESPACE;

// The script on groups of Lanes(d) streams; out[step * kXLanes + lane] is the draw (a uniform as
// its bits), state[k * kXLanes + lane] the final state.
template <class D>
void run_at(D d, const XoshiroBatch& start, const XStep* steps, std::size_t count, std::uint32_t* out,
            XoshiroBatch& end) {
  const hn::RebindToUnsigned<D> du;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t g = 0; g < kXLanes; g += lanes) {
    se::XoshiroLanes<decltype(du)> x;
    x.load(start, g);
    for (std::size_t s = 0; s < count; ++s) {
      const XStep& st = steps[s];
      const auto active = hn::Ne(hn::LoadU(du, st.active + g), hn::Zero(du));
      std::uint32_t* o = out + s * kXLanes + g;
      switch (st.op) {
        case XOp::kWord:
          hn::StoreU(x.next(active), du, o);
          break;
        case XOp::kUniform:
          hn::StoreU(hn::BitCast(du, x.uniform(d, hn::RebindMask(d, active))), du, o);
          break;
        case XOp::kBelow:
          hn::StoreU(x.below(hn::LoadU(du, st.bound + g), active), du, o);
          break;
      }
    }
    x.store(end, g);
  }
}

std::int64_t run_all_widths(const XoshiroBatch& start, const XStep* steps, std::size_t count,
                            std::uint32_t* out, XoshiroBatch* ends) {
  const std::size_t stride = count * kXLanes;
  run_at(hn::CappedTag<float, kXLanes>(), start, steps, count, out, ends[0]);
  run_at(hn::CappedTag<float, 8>(), start, steps, count, out + stride, ends[1]);
  run_at(hn::CappedTag<float, 4>(), start, steps, count, out + 2 * stride, ends[2]);
  run_at(hn::CappedTag<float, 1>(), start, steps, count, out + 3 * stride, ends[3]);
  return HWY_TARGET;
}

}  // namespace soc::engine::test::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <gtest/gtest.h>

#include "tests/engine/hwy_targets.hpp"

namespace soc::engine::test {
HWY_EXPORT(run_all_widths);

namespace {

// Known answers, from an implementation of the published algorithm written apart from this one
// (Python, arbitrary-precision integers masked to 32 and 64 bits), and one by hand.
TEST(Xoshiro, KnownAnswers) {
  Xoshiro128pp a(0);
  for (const std::uint32_t w : {0x4653daa3u, 0x73922b58u, 0xb82b4addu, 0xd9fabd3bu, 0x3c8698c3u, 0x1c9b58ffu}) {
    EXPECT_EQ(a.next(), w);
  }
  Xoshiro128pp b(0x0123456789ABCDEFull);
  for (const std::uint32_t w : {0xa60e46dau, 0x5259c0d8u, 0x7ddfa05fu, 0x21731e45u, 0x288123b4u, 0x53545127u}) {
    EXPECT_EQ(b.next(), w);
  }
  Xoshiro128pp c(5);
  for (const std::uint32_t k : {2u, 0u, 2u, 2u, 1u, 0u, 0u, 2u}) EXPECT_EQ(c.below(3), k);
  Xoshiro128pp u(5);
  EXPECT_EQ(u.uniform(), 0.7031874060630798f);
  EXPECT_EQ(u.uniform(), 0.2188856601715088f);
  // By hand from the state (1, 2, 3, 4): rotl(1 + 4, 7) + 1 = 641; then the state becomes
  // (7, 0, 1026, rotl(6, 11) = 12288), and rotl(7 + 12288, 7) + 7 = 1573767.
  Xoshiro128pp h = Xoshiro128pp::from_state(1, 2, 3, 4);
  EXPECT_EQ(h.next(), 641u);
  EXPECT_EQ(h.state(0), 7u);
  EXPECT_EQ(h.state(1), 0u);
  EXPECT_EQ(h.state(2), 1026u);
  EXPECT_EQ(h.state(3), 12288u);
  EXPECT_EQ(h.next(), 1573767u);
  // SplitMix64's first output from 0 (Steele et al.'s generator seeded with 0).
  EXPECT_EQ(xoshiro::splitmix64(0), 0xE220A8397B1DCDAFull);
}

TEST(Xoshiro, BelowIsExactlyUniformOnItsWords) {
  // Every 24-bit value through below(n)'s map: each result has floor(2^24 / n) preimages once the
  // 2^24 mod n lowest products are rejected.
  for (const std::uint32_t n : {1u, 2u, 3u, 4u, 7u, 255u, 256u}) {
    std::vector<std::uint32_t> count(n, 0);
    const std::uint32_t threshold = xoshiro::below_threshold(n);
    for (std::uint32_t v = 0; v < (1u << 24); ++v) {
      const std::uint32_t m = v * n;
      if ((m & 0xFFFFFFu) >= threshold) ++count[m >> 24];
    }
    for (const std::uint32_t c : count) EXPECT_EQ(c, (1u << 24) / n) << n;
  }
}

class XoshiroVector : public TargetTest {};

TEST_P(XoshiroVector, EveryLaneDrawsWhatItsScalarStreamDraws) {
  std::mt19937_64 script(11);
  std::vector<std::uint64_t> keys(kXLanes);
  XoshiroBatch start;
  start.resize(kXLanes);
  for (std::size_t l = 0; l < kXLanes; ++l) {
    keys[l] = script();
    start.seed(l, keys[l]);
  }
  // 4000 steps of mixed draws with the engine's bounds (1-4) and others, then 20 000 of below(247),
  // whose rejection (probability 235 / 2^24 a draw, the largest of any bound) the script must
  // reach in some lanes for the vector's rejection loop to be tested: counted below.
  constexpr std::size_t kMixed = 4000, kSteps = 24000;
  std::vector<XStep> steps(kSteps);
  const std::uint32_t bounds[] = {1, 2, 3, 4, 4, 3, 5, 7, 100, 247, 255, 256};
  for (std::size_t i = 0; i < kSteps; ++i) {
    XStep& s = steps[i];
    s.op = i < kMixed ? static_cast<XOp>(script() % 3) : XOp::kBelow;
    for (std::size_t l = 0; l < kXLanes; ++l) {
      s.active[l] = i >= kMixed || script() % 4 != 0 ? 1 : 0;
      s.bound[l] = i < kMixed ? bounds[script() % std::size(bounds)] : 247;
    }
  }
  std::vector<std::uint32_t> out(4 * kSteps * kXLanes, 0);
  std::vector<XoshiroBatch> ends(4);
  for (XoshiroBatch& e : ends) e.resize(kXLanes);
  HWY_DYNAMIC_DISPATCH(run_all_widths)(start, steps.data(), kSteps, out.data(), ends.data());
  // The scalar streams.
  std::size_t rejected = 0;
  for (std::size_t l = 0; l < kXLanes; ++l) {
    Xoshiro128pp x(keys[l]);
    for (std::size_t s = 0; s < kSteps; ++s) {
      if (steps[s].active[l] == 0) continue;
      std::uint32_t expected = 0;
      switch (steps[s].op) {
        case XOp::kWord: expected = x.next(); break;
        case XOp::kUniform: expected = std::bit_cast<std::uint32_t>(x.uniform()); break;
        case XOp::kBelow: {
          Xoshiro128pp one_word = x;
          one_word.next();
          expected = x.below(steps[s].bound[l]);
          rejected += one_word.state(0) != x.state(0) ? 1 : 0;
          break;
        }
      }
      for (std::size_t w = 0; w < 4; ++w) {
        ASSERT_EQ(out[w * kSteps * kXLanes + s * kXLanes + l], expected)
            << "width " << w << " lane " << l << " step " << s;
      }
    }
    for (std::size_t w = 0; w < 4; ++w) {
      for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(ends[w].s[k][l], x.state(k)) << "width " << w << " lane " << l;
    }
  }
  EXPECT_GE(rejected, 1u) << "the script never reached below()'s rejection";
  std::printf("  %zu draws of below() rejected a word\n", rejected);
}

SOC_INSTANTIATE_FOR_TARGETS(XoshiroVector);

}  // namespace
}  // namespace soc::engine::test
#endif  // HWY_ONCE
