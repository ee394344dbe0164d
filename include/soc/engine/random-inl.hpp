// The vector random streams: Philox4x32-10 (random.hpp) with one run's stream per lane of a
// Highway vector, giving each lane exactly the numbers of a PhiloxStream with that lane's key.
//
// Highway's per-target header convention (no #pragma once; see exp-inl.hpp). Include
// "hwy/highway.h" first. Everything here is integer arithmetic except the last step of
// uniform_vector (an exact int-to-double conversion and an exact multiply by 2^-53), so the
// numbers cannot depend on the target.
//
// The state of a lane's stream is three 64-bit values (random.hpp): its key, its position (the
// number of words drawn) and a spare word (the second word of the current block). Vectors of
// those are passed by reference and updated in place; masks say which lanes draw. Lanes that do
// not draw keep their state, so lanes that reject in below_vector, or runs that have finished,
// do not shift the others' streams. PhiloxBatch keeps the same state in memory for a whole
// batch; load_streams / store_streams move a vector's worth in and out.
//
// How the 32-bit words sit in 64-bit lanes. The lanes are 64 bits wide so that their number
// matches the number of double lanes (one run per lane for both). Each Philox word lives in the
// low half of a lane; hn::MulEven multiplies the low halves of the lanes as 32 x 32 -> 64 bits,
// which is the Philox multiply. The high halves of the intermediate lanes hold junk (the key's
// high word, a product's high word, carries of the key increments) that no step reads: MulEven
// ignores them, and the low 32 bits of a xor or a sum depend only on the low 32 bits of its
// operands. Only the final words are assembled with a mask, which saves a mask per operation.
#if defined(SOC_ENGINE_RANDOM_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_ENGINE_RANDOM_INL_HPP_
#undef SOC_ENGINE_RANDOM_INL_HPP_
#else
#define SOC_ENGINE_RANDOM_INL_HPP_
#endif

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "soc/engine/random.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {

namespace philox_detail {
// lo32 x lo32 -> 64 per lane, the high halves of a and b ignored.
template <class DU>
HWY_INLINE hwy::HWY_NAMESPACE::Vec<DU> mul_low32(DU du, hwy::HWY_NAMESPACE::Vec<DU> a,
                                                 hwy::HWY_NAMESPACE::Vec<DU> b) {
  namespace hn = hwy::HWY_NAMESPACE;
#if HWY_TARGET == HWY_SCALAR
  // One lane: Highway 1.0.3 cannot view it as two 32-bit lanes (its Repartition of a one-lane
  // tag has two lanes, which BitCast rejects), but it has a 64-bit multiply here.
  const auto low = hn::Set(du, 0xFFFFFFFFu);
  return hn::And(a, low) * hn::And(b, low);
#else
  // MulEven multiplies the even 32-bit lanes, the low halves of the 64-bit lanes, into 64 bits.
  (void)du;
  const hn::Repartition<std::uint32_t, DU> du32;
  return hn::MulEven(hn::BitCast(du32, a), hn::BitCast(du32, b));
#endif
}
}  // namespace philox_detail

/// Block `block` of stream (key, substream) per lane, as philox_block: first = x1:x0,
/// second = x3:x2. DU is a tag for uint64_t lanes.
template <class DU>
HWY_INLINE void philox_block_vector(DU du, hwy::HWY_NAMESPACE::Vec<DU> key,
                                    hwy::HWY_NAMESPACE::Vec<DU> block, std::uint64_t substream,
                                    hwy::HWY_NAMESPACE::Vec<DU>& first,
                                    hwy::HWY_NAMESPACE::Vec<DU>& second) {
  namespace hn = hwy::HWY_NAMESPACE;
  using V = hn::Vec<DU>;
  // Counter and key words, each in the low half of its lane (junk above, see the file comment).
  V c0 = block;
  V c1 = hn::ShiftRight<32>(block);
  V c2 = hn::Set(du, substream & 0xFFFFFFFFu);
  V c3 = hn::Set(du, substream >> 32);
  V k0 = key;
  V k1 = hn::ShiftRight<32>(key);
  const V m0 = hn::Set(du, philox::kM0);
  const V m1 = hn::Set(du, philox::kM1);
  const V w0 = hn::Set(du, philox::kW0);
  const V w1 = hn::Set(du, philox::kW1);
  for (int round = 0; round < philox::kRounds; ++round) {
    const V p0 = philox_detail::mul_low32(du, m0, c0);  // hi0 : lo0
    const V p1 = philox_detail::mul_low32(du, m1, c2);  // hi1 : lo1
    // Xor3: one ternary-logic instruction on AVX-512 (vpternlogq), two xors elsewhere.
    c0 = hn::Xor3(hn::ShiftRight<32>(p1), c1, k0);
    c1 = p1;  // lo1 in the low half
    c2 = hn::Xor3(hn::ShiftRight<32>(p0), c3, k1);
    c3 = p0;  // lo0 in the low half
    k0 = hn::Add(k0, w0);
    k1 = hn::Add(k1, w1);
  }
  const V low = hn::Set(du, 0xFFFFFFFFu);
  first = hn::Or(hn::ShiftLeft<32>(c1), hn::And(c0, low));
  second = hn::Or(hn::ShiftLeft<32>(c3), hn::And(c2, low));
}

/// The next word of each active lane's stream (PhiloxStream::next); inactive lanes return an
/// unspecified value and keep their state. A block is computed only when some active lane is at
/// an even position; in lockstep, every second call.
template <class DU>
HWY_INLINE hwy::HWY_NAMESPACE::Vec<DU> next_word_vector(DU du, hwy::HWY_NAMESPACE::Vec<DU> key,
                                                        std::uint64_t substream,
                                                        hwy::HWY_NAMESPACE::Vec<DU>& position,
                                                        hwy::HWY_NAMESPACE::Vec<DU>& spare,
                                                        hwy::HWY_NAMESPACE::Mask<DU> active) {
  namespace hn = hwy::HWY_NAMESPACE;
  using V = hn::Vec<DU>;
  const V one = hn::Set(du, 1);
  const auto even = hn::Eq(hn::And(position, one), hn::Zero(du));
  const auto fresh = hn::And(active, even);
  V word = spare;
  if (!hn::AllFalse(du, fresh)) {
    V first, second;
    philox_block_vector(du, key, hn::ShiftRight<1>(position), substream, first, second);
    word = hn::IfThenElse(even, first, spare);
    spare = hn::IfThenElse(fresh, second, spare);
  }
  position = hn::IfThenElse(active, hn::Add(position, one), position);
  return word;
}

/// Uniform doubles in [0, 1) per active lane (PhiloxStream::uniform). D is a tag for double
/// lanes; the stream state is in the matching uint64_t lanes.
template <class D>
HWY_INLINE hwy::HWY_NAMESPACE::Vec<D> uniform_vector(
    D d, hwy::HWY_NAMESPACE::Vec<hwy::HWY_NAMESPACE::RebindToUnsigned<D>> key,
    std::uint64_t substream,
    hwy::HWY_NAMESPACE::Vec<hwy::HWY_NAMESPACE::RebindToUnsigned<D>>& position,
    hwy::HWY_NAMESPACE::Vec<hwy::HWY_NAMESPACE::RebindToUnsigned<D>>& spare,
    hwy::HWY_NAMESPACE::Mask<D> active) {
  namespace hn = hwy::HWY_NAMESPACE;
  const hn::RebindToUnsigned<D> du;
  const hn::RebindToSigned<D> di;
  const auto word =
      next_word_vector(du, key, substream, position, spare, hn::RebindMask(du, active));
  // word >> 11 < 2^53: the signed conversion is exact on every target (Highway emulates it below
  // AVX-512, exactly for |v| < 2^53), and so is the multiply by a power of two.
  const auto top53 = hn::BitCast(di, hn::ShiftRight<11>(word));
  return hn::Mul(hn::ConvertTo(d, top53), hn::Set(d, 0x1.0p-53));
}

/// Uniform integers in [0, n) per active lane (PhiloxStream::below), n[lane] in [1, 2^32).
/// Lanes that reject draw again, alone, until every active lane has accepted.
template <class DU>
HWY_INLINE hwy::HWY_NAMESPACE::Vec<DU> below_vector(DU du, hwy::HWY_NAMESPACE::Vec<DU> key,
                                                    std::uint64_t substream,
                                                    hwy::HWY_NAMESPACE::Vec<DU>& position,
                                                    hwy::HWY_NAMESPACE::Vec<DU>& spare,
                                                    hwy::HWY_NAMESPACE::Vec<DU> n,
                                                    hwy::HWY_NAMESPACE::Mask<DU> active) {
  namespace hn = hwy::HWY_NAMESPACE;
  using V = hn::Vec<DU>;
  const hn::RebindToSigned<DU> di;
  const V low = hn::Set(du, 0xFFFFFFFFu);
  // Both sides of every comparison are below 2^32, so a signed 64-bit compare is exact (an
  // unsigned 64-bit compare is emulated on most x86 targets).
  const auto less = [di](V a, V b)
                        HWY_ATTR { return hn::Lt(hn::BitCast(di, a), hn::BitCast(di, b)); };

  V m = philox_detail::mul_low32(
      du, hn::ShiftRight<32>(next_word_vector(du, key, substream, position, spare, active)), n);
  auto pending = hn::And(active, hn::RebindMask(du, less(hn::And(m, low), n)));
  if (!hn::AllFalse(du, pending)) {
    // The rare path (some lane's low half is below n: probability n / 2^32 per lane): the
    // threshold 2^32 mod n with the scalar's own integer arithmetic, lane by lane. Integer
    // division has no SIMD form on x86, and this path is too rare to be worth one.
    constexpr std::size_t kMax = hn::MaxLanes(DU());
    HWY_ALIGN std::uint64_t lanes[kMax];
    hn::Store(n, du, lanes);
    const std::size_t count = hn::Lanes(du);
    for (std::size_t i = 0; i < count; ++i) {
      // Inactive lanes may hold any bound, 0 included: no division by it.
      const auto bound = static_cast<std::uint32_t>(lanes[i]);
      lanes[i] = bound == 0 ? 0 : below_threshold(bound);
    }
    const V threshold = hn::Load(du, lanes);
    pending = hn::And(pending, hn::RebindMask(du, less(hn::And(m, low), threshold)));
    while (!hn::AllFalse(du, pending)) {
      const V again = philox_detail::mul_low32(
          du, hn::ShiftRight<32>(next_word_vector(du, key, substream, position, spare, pending)),
          n);
      m = hn::IfThenElse(pending, again, m);
      pending = hn::And(pending, hn::RebindMask(du, less(hn::And(m, low), threshold)));
    }
  }
  return hn::ShiftRight<32>(m);
}

/// Loads the stream state of entries [i, i + Lanes(du)) of a batch (all in range).
template <class DU>
HWY_INLINE void load_streams(DU du, const PhiloxBatch& batch, std::size_t i,
                             hwy::HWY_NAMESPACE::Vec<DU>& key,
                             hwy::HWY_NAMESPACE::Vec<DU>& position,
                             hwy::HWY_NAMESPACE::Vec<DU>& spare) {
  namespace hn = hwy::HWY_NAMESPACE;
  key = hn::LoadU(du, batch.key.data() + i);
  position = hn::LoadU(du, batch.position.data() + i);
  spare = hn::LoadU(du, batch.spare.data() + i);
}

/// Stores back the parts of the state that draws change.
template <class DU>
HWY_INLINE void store_streams(DU du, PhiloxBatch& batch, std::size_t i,
                              hwy::HWY_NAMESPACE::Vec<DU> position,
                              hwy::HWY_NAMESPACE::Vec<DU> spare) {
  namespace hn = hwy::HWY_NAMESPACE;
  hn::StoreU(position, du, batch.position.data() + i);
  hn::StoreU(spare, du, batch.spare.data() + i);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_ENGINE_RANDOM_INL_HPP_
