// The engine's shared vector step (maze_engine.hpp), written once over the lane kernels (the
// contract is in lanes.hpp): per Highway target, included after hwy/highway.h by maze_engine.cpp
// and, through catalogue.hpp's list, by every kernel's -inl file.
//
// One phase of one step of the lanes [i, i + Lanes(d)). Phase 0: the Q row of each lane's state
// and its maximum, the lane's stream, then the kernel's choose (its draws and the action). Phase 1:
// the maze's move, the backup, the kernel's learn (every update of its own state), the step
// count, the next row and the end of the epoch. Each scalar operation of the definitions is one
// vector operation, every conditional a select (a masked blend picks, per lane, the operand the
// scalar code computes). Moves and next rows are read lane by lane (lookup, load_rows), the new
// Q(s, a) scattered;
// lanes never share a table, so no two lanes of a scatter write one address.

// Per-target include guard (Highway's convention for -inl headers).
#if defined(SOC_ENGINE_LANE_STEP_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_ENGINE_LANE_STEP_INL_HPP_
#undef SOC_ENGINE_LANE_STEP_INL_HPP_
#else
#define SOC_ENGINE_LANE_STEP_INL_HPP_
#endif

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "hwy/highway.h"
#include "soc/engine/exp-inl.hpp"
#include "soc/core/softmax.hpp"
#include "soc/engine/lanes.hpp"
#include "soc/engine/random-inl.hpp"
#include "soc/engine/xoshiro-inl.hpp"
#include "soc/envs/maze.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// The per-target half of a lane kernel K (lanes.hpp): specialised in K's -inl file.
template <class K>
struct LaneOps;

/// A vector of Philox streams (random-inl.hpp) in the interface of XoshiroLanes
/// (xoshiro-inl.hpp): the double lanes' streams. DU is a tag for uint64_t lanes.
template <class DU>
struct PhiloxLanes {
  using VU = hn::Vec<DU>;
  VU key, position, spare;
  std::uint64_t substream = 0;

  HWY_INLINE void load(const PhiloxBatch& b, std::size_t i) {
    load_streams(DU(), b, i, key, position, spare);
    substream = b.substream;
  }
  HWY_INLINE void store(PhiloxBatch& b, std::size_t i) const { store_streams(DU(), b, i, position, spare); }
  template <class D>
  HWY_INLINE hn::Vec<D> uniform(D d, hn::Mask<D> active) {
    return uniform_vector(d, key, substream, position, spare, active);
  }
  HWY_INLINE VU below(VU n, hn::Mask<DU> active) {
    return below_vector(DU(), key, substream, position, spare, n, active);
  }
};

/// The streams of the lanes of tag D: Philox for double lanes, xoshiro128++ for float lanes.
template <class D>
using StreamLanes = std::conditional_t<sizeof(hn::TFromD<D>) == 8, PhiloxLanes<hn::RebindToUnsigned<D>>,
                                       XoshiroLanes<hn::RebindToUnsigned<D>>>;

/// e^x per lane, for double (exp_vector) or float lanes (exp_vector_f32).
template <class D>
HWY_INLINE hn::Vec<D> exp_lanes(D d, hn::Vec<D> x) {
  if constexpr (sizeof(hn::TFromD<D>) == 4) {
    return exp_vector_f32(d, x);
  } else {
    return exp_vector(d, x);
  }
}

/// Phase 0, as the kernel's choose sees it: the lanes [i, i + Lanes(d)), their state's Q row q0..q3
/// (in action order) and its maximum m, their streams.
template <class D>
struct DrawState {
  using T = hn::TFromD<D>;
  using V = hn::Vec<D>;
  using DI = hn::RebindToSigned<D>;
  using DU = hn::RebindToUnsigned<D>;
  using VI = hn::Vec<DI>;

  std::size_t i;
  LaneSharedOf<T>& s;
  VI row;  // where each lane's state's row starts in s.q
  V q0, q1, q2, q3;
  V m;  // max of q0..q3 by q_k > m in action order (not hn::Max: equal zeros, NaNs)
  hn::Mask<D> g1, g2, g3;  // q_k > the maximum of q_0..q_(k-1): k is the first maximum so far
  StreamLanes<D> rng;
  V tau;  // the step's temperature, for a traced batch; the kernel sets it where it has one

  /// The next uniform of each active lane (PhiloxStream::uniform, Xoshiro128pp::uniform); the
  /// others draw nothing.
  HWY_INLINE V uniform(hn::Mask<D> active) { return rng.uniform(D(), active); }
  /// below(n) for each active lane (PhiloxStream::below, Xoshiro128pp::below).
  HWY_INLINE VI below(VI n, hn::Mask<DI> active) {
    const DU du;
    return hn::BitCast(DI(), rng.below(hn::BitCast(du, n), hn::RebindMask(du, active)));
  }
};

/// Phase 1, as the kernel's learn sees it: the move and the backup just made.
template <class D>
struct LearnState {
  using T = hn::TFromD<D>;
  using V = hn::Vec<D>;
  using DI = hn::RebindToSigned<D>;
  using VI = hn::Vec<DI>;

  std::size_t i;
  LaneSharedOf<T>& s;
  VI row, a, next_row;  // the state's row, the action, the next state's row
  hn::Mask<DI> goal, bump;
  V r;        // the reward
  V target;   // r at the goal, r + gamma max Q(s', .) otherwise
  V qa;       // Q(s, a) before the backup
  V updated;  // Q(s, a) after it
  V alpha;    // the learning rate of the backup

  /// v[event] per lane (v by soc::MazeEvent).
  HWY_INLINE V by_event(const std::array<T, 3>& v) const {
    const D d;
    return hn::IfThenElse(hn::RebindMask(d, goal), hn::Set(d, v[2]),
                          hn::IfThenElse(hn::RebindMask(d, bump), hn::Set(d, v[1]), hn::Set(d, v[0])));
  }
};

/// v_at per lane, at in 0..3.
template <class D, class VI = hn::Vec<hn::RebindToSigned<D>>, class V = hn::Vec<D>>
HWY_INLINE V pick(D d, VI at, V v0, V v1, V v2, V v3) {
  const hn::RebindToSigned<D> di;
  return hn::IfThenElse(hn::RebindMask(d, hn::Eq(at, hn::Set(di, 1))), v1,
                        hn::IfThenElse(hn::RebindMask(d, hn::Eq(at, hn::Set(di, 2))), v2,
                                       hn::IfThenElse(hn::RebindMask(d, hn::Eq(at, hn::Set(di, 3))), v3, v0)));
}

/// The softmax draw at temperature tau (maze_engine.hpp's definition) for the lanes in `draw`,
/// which each take one uniform; the action of the others is undefined.
template <class D>
HWY_INLINE hn::Vec<hn::RebindToSigned<D>> softmax_choice(DrawState<D>& st, hn::Vec<D> tau, hn::Mask<D> draw) {
  const D d;
  const hn::RebindToSigned<D> di;
  using T = hn::TFromD<D>;
  using V = hn::Vec<D>;
  using VI = hn::Vec<decltype(di)>;
  const V one = hn::Set(d, T(1));
  const V zero = hn::Zero(d);
  const VI ione = hn::Set(di, 1);
  const VI izero = hn::Zero(di);
  const V inv = hn::Div(one, tau);
  const V negligible = hn::Set(d, T(kNegligibleExponent));  // docs/model.md 2.1: e^-38
  const V m = st.m;
  // w_k = 1 where q_k is the maximum, else 0 where x_k < -38, else e^(x_k). The exponential
  // only for the three values other than each lane's first maximum (the fourth weighs 1 in every
  // lane: e^0 is not computed), gathered in action order into slots o1..o3, and for a slot only
  // where some lane needs it: when every lane's weight in it is 1 (a tied maximum) or 0 (below
  // e^-38), as in most steps of a nearly greedy agent, its exponential would be selected away in
  // every lane. The weights are those of computing each e^(x_k): the same bits.
  const V x[4] = {hn::Mul(hn::Sub(st.q0, m), inv), hn::Mul(hn::Sub(st.q1, m), inv), hn::Mul(hn::Sub(st.q2, m), inv),
                  hn::Mul(hn::Sub(st.q3, m), inv)};
  const hn::Mask<D> at_max[4] = {hn::Eq(st.q0, m), hn::Eq(st.q1, m), hn::Eq(st.q2, m), hn::Eq(st.q3, m)};
  const hn::Mask<D> small[4] = {hn::Lt(x[0], negligible), hn::Lt(x[1], negligible), hn::Lt(x[2], negligible),
                                hn::Lt(x[3], negligible)};
  // The first maximum's index i: i <= 2 unless g3, i <= 1 unless g2 or g3, i = 0 unless g1, g2 or g3.
  const auto le2 = hn::Not(st.g3);
  const auto le1 = hn::AndNot(st.g2, le2);
  const auto eq0 = hn::AndNot(st.g1, le1);
  // Slot j holds the j-th value other than the first maximum: o1 = q1 if i = 0 else q0; o2 = q2 if
  // i <= 1 else q1; o3 = q3 if i <= 2 else q2.
  auto needed = [&](std::size_t k) HWY_ATTR { return hn::Not(hn::Or(at_max[k], small[k])); };
  auto pick_mask = [&](hn::Mask<D> c, hn::Mask<D> a, hn::Mask<D> b) HWY_ATTR {
    return hn::Or(hn::And(c, a), hn::AndNot(c, b));
  };
  // Forced inline: at one lane GCC would call it (6% slower).
  auto slot = [&](hn::Mask<D> need, V xo) HWY_ATTR __attribute__((always_inline)) {
    return hn::AllFalse(d, need) ? zero : exp_lanes(d, xo);
  };
  const V e1 = slot(pick_mask(eq0, needed(1), needed(0)), hn::IfThenElse(eq0, x[1], x[0]));
  const V e2 = slot(pick_mask(le1, needed(2), needed(1)), hn::IfThenElse(le1, x[2], x[1]));
  const V e3 = slot(pick_mask(le2, needed(3), needed(2)), hn::IfThenElse(le2, x[3], x[2]));
  // Back in action order: q0 is in slot 1 unless it is the first maximum; q1 in slot 1 if i = 0,
  // else in slot 2; q2 in slot 2 if i <= 1, else in slot 3; q3 in slot 3 unless it is the maximum.
  const V e[4] = {e1, hn::IfThenElse(eq0, e1, e2), hn::IfThenElse(le1, e2, e3), e3};
  auto weight = [&](std::size_t k) HWY_ATTR { return hn::IfThenElse(at_max[k], one, hn::IfThenElseZero(hn::Not(small[k]), e[k])); };
  const V w0 = weight(0), w1 = weight(1), w2 = weight(2), w3 = weight(3);
  const V total = hn::Add(hn::Add(hn::Add(w0, w1), w2), w3);
  const V u = hn::Mul(st.uniform(draw), total);
  auto counted = [&](V cum) { return hn::IfThenElseZero(hn::RebindMask(di, hn::Le(cum, u)), ione); };
  V cum = w0;
  VI a = counted(cum);
  cum = hn::Add(cum, w1);
  a = hn::Add(a, counted(cum));
  cum = hn::Add(cum, w2);
  a = hn::Add(a, counted(cum));
  // A zero weight at the drawn index is rare (rounding at the top of the total): a branch that is
  // nearly always predicted, not three rounds of selects on every step.
  auto step_back = [&](VI at) {
    return hn::And(hn::Gt(at, izero), hn::RebindMask(di, hn::Eq(pick(d, at, w0, w1, w2, w3), zero)));
  };
  for (auto back = step_back(a); !hn::AllFalse(di, back); back = step_back(a)) {
    a = hn::IfThenElse(back, hn::Sub(a, ione), a);
  }
  return a;
}

/// The greedy action (soc::greedy_action) for the lanes outside `explore`: the pick-th of the
/// maximal values, pick = below(ties) when there are ties. The lanes in `explore` take
/// `otherwise`, or, with kExploreUniformly, below(4), drawn in the same call as the ties.
template <bool kExploreUniformly, class D>
HWY_INLINE hn::Vec<hn::RebindToSigned<D>> greedy_choice(DrawState<D>& st, hn::Mask<D> explore,
                                                        hn::Vec<hn::RebindToSigned<D>> otherwise) {
  const hn::RebindToSigned<D> di;
  using VI = hn::Vec<decltype(di)>;
  const VI ione = hn::Set(di, 1);
  const VI izero = hn::Zero(di);
  const auto explore_i = hn::RebindMask(di, explore);
  VI ties = izero;
  for (const auto qk : {st.q0, st.q1, st.q2, st.q3}) {
    ties = hn::Add(ties, hn::IfThenElseZero(hn::RebindMask(di, hn::Eq(qk, st.m)), ione));
  }
  const auto tied = hn::AndNot(explore_i, hn::Gt(ties, ione));
  const auto draws = kExploreUniformly ? hn::Or(tied, explore_i) : tied;
  VI drawn = izero;
  if (!hn::AllFalse(di, draws)) {
    const VI n = kExploreUniformly ? hn::IfThenElse(explore_i, hn::Set(di, kMazeActions), ties) : ties;
    drawn = st.below(n, draws);
  }
  const VI nth = hn::IfThenElseZero(tied, drawn);
  VI count = izero, greedy = izero;
  hn::TFromD<decltype(di)> k = 0;
  for (const auto qk : {st.q0, st.q1, st.q2, st.q3}) {
    const auto maximal = hn::RebindMask(di, hn::Eq(qk, st.m));
    greedy = hn::IfThenElse(hn::And(maximal, hn::Eq(count, nth)), hn::Set(di, k), greedy);
    count = hn::Add(count, hn::IfThenElseZero(maximal, ione));
    ++k;
  }
  return hn::IfThenElse(explore_i, kExploreUniformly ? drawn : otherwise, greedy);
}

/// table[at] per lane: one scalar load per lane, then one vector load (on AVX-512 CPUs of this
/// kind, Zen 4, faster than GatherIndex: bench/README.md); the same values as a gather.
template <class DI, class VI = hn::Vec<DI>>
HWY_INLINE VI lookup(DI di, const hn::TFromD<DI>* HWY_RESTRICT table, VI at) {
  HWY_ALIGN hn::TFromD<DI> where[hn::MaxLanes(DI())];
  HWY_ALIGN hn::TFromD<DI> value[hn::MaxLanes(DI())];
  hn::Store(at, di, where);
  for (std::size_t j = 0; j < hn::Lanes(di); ++j) value[j] = table[where[j]];
  return hn::Load(di, value);
}

/// The Q row starting at q + row[j] for each lane j, as four vectors (action order): each
/// lane's row is four adjacent values, read together and stored as a column, in place of four
/// gathers (11-12% faster on this machine: bench/README.md); the same values as the gathers.
template <class D, class VI = hn::Vec<hn::RebindToSigned<D>>, class V = hn::Vec<D>>
HWY_INLINE void load_rows(D d, const hn::TFromD<D>* HWY_RESTRICT q, VI row, V& q0, V& q1, V& q2, V& q3) {
  using T = hn::TFromD<D>;
  constexpr std::size_t kMax = hn::MaxLanes(D());
  HWY_ALIGN hn::TFromD<hn::RebindToSigned<D>> where[kMax];
  HWY_ALIGN T column[4][kMax];
  hn::Store(row, hn::RebindToSigned<D>(), where);
  for (std::size_t j = 0; j < hn::Lanes(d); ++j) {
    const T* p = q + where[j];
    column[0][j] = p[0];
    column[1][j] = p[1];
    column[2][j] = p[2];
    column[3][j] = p[3];
  }
  q0 = hn::Load(d, column[0]);
  q1 = hn::Load(d, column[1]);
  q2 = hn::Load(d, column[2]);
  q3 = hn::Load(d, column[3]);
}

/// One phase of one step of the lanes [i, i + Lanes(d)) of kernel K. Phase 0 returns false;
/// phase 1 whether some lane ended its epoch (done != 0) or was flagged by K's learn.
template <int kPhase, class K, class D>
HWY_INLINE bool lane_step_at(D d, K& kernel, LaneSharedOf<hn::TFromD<D>>& s, std::size_t i) {
  using T = hn::TFromD<D>;
  using Int = hn::TFromD<hn::RebindToSigned<D>>;
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  using VI = hn::Vec<decltype(di)>;
  const VI ione = hn::Set(di, 1);
  const VI izero = hn::Zero(di);

  // The Q row of each lane's state: the one the last step gathered as its next state's (kept in
  // s.current, with the backup's new value where the move stayed in the same state), or the
  // scalar part's at the start of an epoch: four loads instead of four gathers.
  const VI row = hn::LoadU(di, s.row + i);
  const V q0 = hn::LoadU(d, s.current[0] + i);
  const V q1 = hn::LoadU(d, s.current[1] + i);
  const V q2 = hn::LoadU(d, s.current[2] + i);
  const V q3 = hn::LoadU(d, s.current[3] + i);
  if constexpr (kPhase == 0) {
    V m = q0;
    const auto g1 = hn::Gt(q1, m);
    m = hn::IfThenElse(g1, q1, m);
    const auto g2 = hn::Gt(q2, m);
    m = hn::IfThenElse(g2, q2, m);
    const auto g3 = hn::Gt(q3, m);
    m = hn::IfThenElse(g3, q3, m);
    DrawState<D> st{.i = i, .s = s, .row = row, .q0 = q0, .q1 = q1, .q2 = q2, .q3 = q3, .m = m,
                    .g1 = g1, .g2 = g2, .g3 = g3,
                    .rng = {}, .tau = hn::Set(d, T(1))};
    st.rng.load(*s.streams, i);
    const VI a = LaneOps<K>::choose(kernel, st);
    st.rng.store(*s.streams, i);
    hn::StoreU(a, di, s.action + i);
    if (s.tau != nullptr) hn::StoreU(st.tau, d, s.tau + i);
    return false;
  } else {
    const VI a = hn::LoadU(di, s.action + i);
    // The move: next * 4 + event from the lane's layout.
    const VI base = hn::LoadU(di, s.base + i);
    const VI code = lookup(di, s.table, hn::Add(hn::LoadU(di, s.tab + i), hn::Add(hn::Sub(row, base), a)));
    const VI event = hn::And(code, hn::Set(di, 3));
    const auto goal = hn::Eq(event, hn::Set(di, 2));
    const auto bump = hn::Eq(event, ione);
    const VI next_row = hn::Add(base, hn::AndNot(hn::Set(di, 3), code));

    // The backup: target = r at the goal, r + gamma max Q(s', .) otherwise.
    LearnState<D> st{.i = i, .s = s, .row = row, .a = a, .next_row = next_row, .goal = goal, .bump = bump,
                     .r = {}, .target = {}, .qa = {}, .updated = {}, .alpha = hn::LoadU(d, s.alpha + i)};
    st.r = st.by_event(s.reward);
    V n0, n1, n2, n3;
    load_rows(d, s.q, next_row, n0, n1, n2, n3);
    V m2 = n0;
    m2 = hn::IfThenElse(hn::Gt(n1, m2), n1, m2);
    m2 = hn::IfThenElse(hn::Gt(n2, m2), n2, m2);
    m2 = hn::IfThenElse(hn::Gt(n3, m2), n3, m2);
    st.target = hn::IfThenElse(hn::RebindMask(d, goal), st.r, hn::Add(st.r, hn::Mul(hn::Set(d, s.gamma), m2)));
    st.qa = pick(d, a, q0, q1, q2, q3);
    st.updated = hn::Add(st.qa, hn::Mul(st.alpha, hn::Sub(st.target, st.qa)));
    // The kernel's updates before the scatter of the new Q(s, a) (they do not read the Q table):
    // their loads then precede the scatter instead of waiting behind it.
    const bool attention = LaneOps<K>::learn(kernel, st);  // some lane needs after_step
    hn::ScatterIndex(st.updated, d, s.q, hn::Add(row, a));

    const VI steps = hn::Add(hn::LoadU(di, s.steps + i), ione);
    hn::StoreU(steps, di, s.steps + i);
    hn::StoreU(next_row, di, s.row + i);
    // The next state's row for the next step: Q(s', .) as gathered, which the scatter above
    // changed only where s' = s (a bump), at the action taken.
    const auto same = hn::Eq(next_row, row);
    const V nk[4] = {n0, n1, n2, n3};
    for (Int k = 0; k < 4; ++k) {
      const auto changed = hn::RebindMask(d, hn::And(same, hn::Eq(a, hn::Set(di, k))));
      hn::StoreU(hn::IfThenElse(changed, st.updated, nk[k]), d, s.current[static_cast<std::size_t>(k)] + i);
    }
    const VI done = hn::IfThenElse(goal, hn::Set(di, 2),
                                   hn::IfThenElseZero(hn::Not(hn::Lt(steps, hn::LoadU(di, s.caps + i))), ione));
    hn::StoreU(done, di, s.done + i);
    return attention || !hn::AllTrue(di, hn::Eq(done, izero));
  }
}

/// Phase 0 of every vector of lanes, then phase 1 of every vector: each phase's vectors are
/// independent, so their latency chains (the exponentials and the draw; the gathers of the move
/// and the next row) overlap in the core instead of one vector's whole step waiting on the last's.
template <int kPhase, class K>
HWY_INLINE bool lane_phase(K& kernel, LaneSharedOf<typename K::Real>& s) {
  using T = typename K::Real;
  const hn::ScalableTag<T> d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t lanes = s.lanes;
  bool any = false;
  std::size_t i = 0;
  for (; i + n <= lanes; i += n) any |= lane_step_at<kPhase>(d, kernel, s, i);
  // The rest in vectors of at most 8 (float lanes), 4, 2 and 1 lanes (a width of 4 on AVX-512
  // is one half vector, not four single lanes).
  if constexpr (sizeof(T) == 4) {
    const hn::CappedTag<T, 8> d8;
    for (; i + hn::Lanes(d8) <= lanes; i += hn::Lanes(d8)) any |= lane_step_at<kPhase>(d8, kernel, s, i);
  }
  const hn::CappedTag<T, 4> d4;
  const hn::CappedTag<T, 2> d2;
  for (; i + hn::Lanes(d4) <= lanes; i += hn::Lanes(d4)) any |= lane_step_at<kPhase>(d4, kernel, s, i);
  for (; i + hn::Lanes(d2) <= lanes; i += hn::Lanes(d2)) any |= lane_step_at<kPhase>(d2, kernel, s, i);
  for (; i < lanes; ++i) any |= lane_step_at<kPhase>(hn::CappedTag<T, 1>(), kernel, s, i);
  return any;
}

/// One batch step of kernel K: a LaneStepFunctionOf<K::Real>.
template <class K>
bool lane_step(void* kernel, LaneSharedOf<typename K::Real>& s) {
  K& k = *static_cast<K*>(kernel);
  lane_phase<0>(k, s);
  return lane_phase<1>(k, s);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_ENGINE_LANE_STEP_INL_HPP_
