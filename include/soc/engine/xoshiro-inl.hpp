// The float lanes' vector streams: xoshiro128++ (xoshiro.hpp) with one run's state per 32-bit
// lane, giving each lane exactly the words of an Xoshiro128pp seeded with that lane's key.
//
// Highway's per-target header convention (see exp-inl.hpp); include "hwy/highway.h" first.
// Integer arithmetic only, but for the last step of uniform (an exact int-to-float conversion
// and an exact multiply by 2^-24), so the numbers cannot depend on the target. Lanes outside the
// mask keep their state, as in random-inl.hpp.
#if defined(SOC_ENGINE_XOSHIRO_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_ENGINE_XOSHIRO_INL_HPP_
#undef SOC_ENGINE_XOSHIRO_INL_HPP_
#else
#define SOC_ENGINE_XOSHIRO_INL_HPP_
#endif

#include <cstddef>
#include <cstdint>

#include "hwy/highway.h"
#include "soc/engine/xoshiro.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {

/// The state of a vector of xoshiro128++ streams; DU is a tag for uint32_t lanes.
template <class DU>
struct XoshiroLanes {
  using VU = hwy::HWY_NAMESPACE::Vec<DU>;
  VU s0, s1, s2, s3;

  HWY_INLINE void load(const XoshiroBatch& b, std::size_t i) {
    namespace hn = hwy::HWY_NAMESPACE;
    const DU du;
    s0 = hn::LoadU(du, b.s[0].data() + i);
    s1 = hn::LoadU(du, b.s[1].data() + i);
    s2 = hn::LoadU(du, b.s[2].data() + i);
    s3 = hn::LoadU(du, b.s[3].data() + i);
  }
  HWY_INLINE void store(XoshiroBatch& b, std::size_t i) const {
    namespace hn = hwy::HWY_NAMESPACE;
    const DU du;
    hn::StoreU(s0, du, b.s[0].data() + i);
    hn::StoreU(s1, du, b.s[1].data() + i);
    hn::StoreU(s2, du, b.s[2].data() + i);
    hn::StoreU(s3, du, b.s[3].data() + i);
  }

  /// The next word of each active lane (Xoshiro128pp::next); the others keep their state and
  /// return an unspecified value.
  HWY_INLINE VU next(hwy::HWY_NAMESPACE::Mask<DU> active) {
    namespace hn = hwy::HWY_NAMESPACE;
    const VU result = hn::Add(hn::RotateRight<25>(hn::Add(s0, s3)), s0);  // rotl 7
    const VU t = hn::ShiftLeft<9>(s1);
    const VU n2 = hn::Xor(s2, s0);
    const VU n3 = hn::Xor(s3, s1);
    const VU n1 = hn::Xor(s1, n2);
    const VU n0 = hn::Xor(s0, n3);
    s0 = hn::IfThenElse(active, n0, s0);
    s1 = hn::IfThenElse(active, n1, s1);
    s2 = hn::IfThenElse(active, hn::Xor(n2, t), s2);
    s3 = hn::IfThenElse(active, hn::RotateRight<21>(n3), s3);  // rotl 11
    return result;
  }

  /// Uniform floats in [0, 1) per active lane (Xoshiro128pp::uniform). D: float lanes.
  template <class D>
  HWY_INLINE hwy::HWY_NAMESPACE::Vec<D> uniform(D d, hwy::HWY_NAMESPACE::Mask<D> active) {
    namespace hn = hwy::HWY_NAMESPACE;
    const DU du;
    const hn::RebindToSigned<D> di;
    const VU top24 = hn::ShiftRight<8>(next(hn::RebindMask(du, active)));
    return hn::Mul(hn::ConvertTo(d, hn::BitCast(di, top24)), hn::Set(d, 0x1.0p-24f));
  }

  /// Uniform integers in [0, n) per active lane (Xoshiro128pp::below), n[lane] in [1, 256] for
  /// the active lanes. Lanes that reject draw again, alone, until every active lane accepts.
  HWY_INLINE VU below(VU n, hwy::HWY_NAMESPACE::Mask<DU> active) {
    namespace hn = hwy::HWY_NAMESPACE;
    const DU du;
    const hn::RebindToSigned<DU> di;
    const VU low = hn::Set(du, 0xFFFFFFu);
    // Both sides of each comparison are below 2^24: a signed compare is exact.
    const auto less = [di](VU a, VU b) HWY_ATTR { return hn::Lt(hn::BitCast(di, a), hn::BitCast(di, b)); };
    VU m = hn::Mul(hn::ShiftRight<8>(next(active)), n);
    auto pending = hn::And(active, hn::RebindMask(du, less(hn::And(m, low), n)));
    if (!hn::AllFalse(du, pending)) {
      // The rare path (probability n / 2^24 per lane): 2^24 mod n lane by lane.
      constexpr std::size_t kMax = hn::MaxLanes(DU());
      HWY_ALIGN std::uint32_t lanes[kMax];
      hn::Store(n, du, lanes);
      for (std::size_t j = 0; j < hn::Lanes(du); ++j) lanes[j] = lanes[j] == 0 ? 0 : xoshiro::below_threshold(lanes[j]);
      const VU threshold = hn::Load(du, lanes);
      pending = hn::And(pending, hn::RebindMask(du, less(hn::And(m, low), threshold)));
      while (!hn::AllFalse(du, pending)) {
        m = hn::IfThenElse(pending, hn::Mul(hn::ShiftRight<8>(next(pending)), n), m);
        pending = hn::And(pending, hn::RebindMask(du, less(hn::And(m, low), threshold)));
      }
    }
    return hn::ShiftRight<24>(m);
  }
};

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_ENGINE_XOSHIRO_INL_HPP_
