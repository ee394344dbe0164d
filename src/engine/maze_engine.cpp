// The lockstep maze engine (maze_engine.hpp): the vector step of every agent it runs
// (softmax_step_target, compiled for every Highway target and dispatched once per batch step)
// with the scalar bookkeeping of their epochs and runs and the meta-learners' normal draws
// (LaneBatch).
//
// Only softmax_step_target is compiled per target; everything in the HWY_ONCE part is compiled
// once, for the baseline. Both do only exactly rounded IEEE operations and integer arithmetic
// (and exp_vector, exp_scalar's twin), so no part depends on the target's instructions.
#include "soc/engine/maze_engine.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>

#include "soc/engine/maze_engine_lanes.hpp"
#include "soc/engine/random.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/maze_engine.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/exp-inl.hpp"
#include "soc/engine/random-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One phase of one step of the lanes [i, i + Lanes(d)), for every agent of the engine (the
// definitions in maze_engine.hpp). Phase 0: the draws and the action (stored in s.action), the
// explore decision and the softmax or greedy choice. Phase 1: the maze's move, the backup and
// every update (temperature, integrator and regime classifier, learning rate, VDBE's epsilon(s),
// the meta-learners' averages and b). Each scalar operation of the definitions is one vector
// operation here, every conditional a select (a masked blend picks, per lane, the operand the
// scalar code computes). Moves and next rows are gathered per lane, the new Q(s, a) and
// epsilon(s) scattered; lanes never share a table, so no two lanes of a scatter write one
// address. Phase 0 returns false; phase 1 returns whether some lane ended its epoch (done != 0)
// or needs a new perturbation (due), which the scalar bookkeeping then handles.
template <int kPhase, class D>
HWY_INLINE bool step_at(D d, const detail::SoftmaxConstants& c, detail::SoftmaxLanes& s,
                        std::size_t i) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  using VI = hn::Vec<decltype(di)>;
  const V one = hn::Set(d, 1.0);
  const V zero = hn::Zero(d);
  const VI ione = hn::Set(di, 1);
  const VI izero = hn::Zero(di);
  auto mask_i = [&](auto m) { return hn::RebindMask(di, m); };
  auto mask_d = [&](auto m) { return hn::RebindMask(d, m); };
  auto ge_i = [&](VI a, VI b) { return hn::Not(hn::Lt(a, b)); };

  // The Q row of each lane's state, and the temperature.
  const VI row = hn::LoadU(di, s.row + i);
  // The row is the one the last step gathered as its next state's (kept in s.current, with the
  // backup's new value where the move stayed in the same state), or the scalar part's at the
  // start of an epoch: four loads instead of four gathers.
  const V q0 = hn::LoadU(d, s.current[0] + i);
  const V q1 = hn::LoadU(d, s.current[1] + i);
  const V q2 = hn::LoadU(d, s.current[2] + i);
  const V q3 = hn::LoadU(d, s.current[3] + i);
  V level = hn::LoadU(d, s.level + i);
  const V floor = hn::Set(d, c.floor);
  V b = zero, perturbation = zero, r_mid = zero, r_long = zero;  // the meta-learners
  if (c.kind == detail::kMeta) {
    b = hn::LoadU(d, s.b + i);
    perturbation = hn::LoadU(d, s.perturbation + i);
    r_mid = hn::LoadU(d, s.r_mid + i);
    r_long = hn::LoadU(d, s.r_long + i);
  }
  auto pick = [&](VI at, V v0, V v1, V v2, V v3) {
    return hn::IfThenElse(
        mask_d(hn::Eq(at, ione)), v1,
        hn::IfThenElse(mask_d(hn::Eq(at, hn::Set(di, 2))), v2,
                       hn::IfThenElse(mask_d(hn::Eq(at, hn::Set(di, 3))), v3, v0)));
  };
  VI a = izero;      // the action
  V epsilon = zero;  // VDBE: epsilon(s) of the lane's state
  if constexpr (kPhase == 0) {
  // Phase 0: the draws and the action (stored in s.action for phase 1).
  const hn::RebindToUnsigned<D> du;
  hn::Vec<decltype(du)> key, position, spare;
  load_streams(du, *s.streams, i, key, position, spare);
  const auto all = hn::FirstN(d, hn::Lanes(d));
  V tau = hn::Set(d, c.value);  // constant, VDBE
  if (c.kind == detail::kFrustration) {
    // min(max(floor, scale * sigma), DBL_MAX), sigma = f or f - (L'/L) g
    const V sigma = c.two ? hn::Sub(level, hn::Mul(hn::Set(d, c.slow_weight), hn::LoadU(d, s.slow + i))) : level;
    const V sf = hn::Mul(hn::Set(d, c.scale), sigma);
    const V t = hn::IfThenElse(hn::Lt(floor, sf), sf, floor);
    const V big = hn::Set(d, std::numeric_limits<double>::max());
    tau = hn::IfThenElse(hn::Lt(big, t), big, t);
  } else if (c.kind == detail::kAnnealed) {
    tau = hn::IfThenElse(hn::Lt(floor, level), level, floor);  // max(floor, T)
  } else if (c.kind == detail::kMeta) {
    // tau = 1 / clamp(raw, beta_min, beta_max), raw = exp(b + s) or beta_scale exp(r_mid - r_long)
    const V raw = c.perturb ? exp_vector(d, hn::Add(b, perturbation))
                            : hn::Mul(hn::Set(d, c.beta_scale), exp_vector(d, hn::Sub(r_mid, r_long)));
    const V lo = hn::Set(d, c.beta_min), hi = hn::Set(d, c.beta_max);
    tau = hn::Div(one, hn::IfThenElse(hn::Lt(raw, lo), lo, hn::IfThenElse(hn::Lt(hi, raw), hi, raw)));
  }

  // m = q_i > m ? q_i : m in action order (not hn::Max, which may treat equal zeros and NaNs
  // differently from the scalar comparison): the softmax's maximum and the greedy value.
  V m = q0;
  m = hn::IfThenElse(hn::Gt(q1, m), q1, m);
  m = hn::IfThenElse(hn::Gt(q2, m), q2, m);
  m = hn::IfThenElse(hn::Gt(q3, m), q3, m);

  // VDBE and epsilon-greedy: a uniform against epsilon decides, per lane, whether it explores.
  const bool greedy_kind = c.kind == detail::kVdbe || c.kind == detail::kEpsilonGreedy;
  auto explore = hn::Lt(one, zero);  // no lane (Highway 1.0.3 has no MaskFalse)
  if (greedy_kind) {
    epsilon = c.kind == detail::kVdbe ? hn::GatherIndex(d, s.epsilon, hn::ShiftRight<2>(row))
                                      : hn::Set(d, c.epsilon);
    explore = hn::Lt(uniform_vector(d, key, s.streams->substream, position, spare, all), epsilon);
  }

  // The softmax draw, for every lane of the softmax agents and the exploring lanes of VDBE.
  if (!greedy_kind || (c.kind == detail::kVdbe && !hn::AllFalse(d, explore))) {
    const V inv = hn::Div(one, tau);
    const V negligible = hn::Set(d, kNegligibleExponent);  // docs/model.md 2.1: e^-38
    // The exponential only where some lane needs it: when every lane's weight is 1 (the
    // maximum) or 0 (below e^-38), as in most steps of a nearly greedy agent, its result would
    // be selected away in every lane.
    auto weight = [&](V qk) {
      const V x = hn::Mul(hn::Sub(qk, m), inv);
      const auto at_max = hn::Eq(qk, m);
      const auto negligible_x = hn::Lt(x, negligible);
      const V fixed = hn::IfThenElseZero(at_max, one);
      if (hn::AllTrue(d, hn::Or(at_max, negligible_x))) return fixed;
      return hn::IfThenElse(at_max, one, hn::IfThenElse(negligible_x, zero, exp_vector(d, x)));
    };
    const V w0 = weight(q0), w1 = weight(q1), w2 = weight(q2), w3 = weight(q3);
    const V total = hn::Add(hn::Add(hn::Add(w0, w1), w2), w3);
    const V u = hn::Mul(
        uniform_vector(d, key, s.streams->substream, position, spare, greedy_kind ? explore : all), total);
    V cum = w0;
    a = hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione);
    cum = hn::Add(cum, w1);
    a = hn::Add(a, hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione));
    cum = hn::Add(cum, w2);
    a = hn::Add(a, hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione));
    // A zero weight at the drawn index is rare (rounding at the top of the total): a branch
    // that is nearly always predicted, not three rounds of selects on every step.
    auto step_back = [&](VI at) {
      return hn::And(hn::Gt(at, izero), mask_i(hn::Eq(pick(at, w0, w1, w2, w3), zero)));
    };
    for (auto back = step_back(a); !hn::AllFalse(di, back); back = step_back(a)) {
      a = hn::IfThenElse(back, hn::Sub(a, ione), a);
    }
  }

  // The greedy action (soc::greedy_action): the pick-th of the maximal values, pick = below(ties)
  // when there are ties. Epsilon-greedy's exploring lanes draw below(4) in the same call.
  if (greedy_kind) {
    const auto explore_i = mask_i(explore);
    VI ties = izero;
    for (const V qk : {q0, q1, q2, q3}) ties = hn::Add(ties, hn::IfThenElseZero(mask_i(hn::Eq(qk, m)), ione));
    const auto tied = hn::AndNot(explore_i, hn::Gt(ties, ione));
    const bool eg = c.kind == detail::kEpsilonGreedy;
    const auto draws = eg ? hn::Or(tied, explore_i) : tied;
    VI drawn = izero;
    if (!hn::AllFalse(di, draws)) {
      const VI n = eg ? hn::IfThenElse(explore_i, hn::Set(di, kMazeActions), ties) : ties;
      drawn = hn::BitCast(di, below_vector(du, key, s.streams->substream, position, spare, hn::BitCast(du, n),
                                           hn::RebindMask(du, draws)));
    }
    const VI nth = hn::IfThenElseZero(tied, drawn);
    VI count = izero, greedy = izero;
    std::int64_t k = 0;
    for (const V qk : {q0, q1, q2, q3}) {
      const auto maximal = mask_i(hn::Eq(qk, m));
      greedy = hn::IfThenElse(hn::And(maximal, hn::Eq(count, nth)), hn::Set(di, k), greedy);
      count = hn::Add(count, hn::IfThenElseZero(maximal, ione));
      ++k;
    }
    a = hn::IfThenElse(explore_i, eg ? drawn : a, greedy);
  }
  store_streams(du, *s.streams, i, position, spare);
  hn::StoreU(a, di, s.action + i);
  if (s.tau != nullptr) hn::StoreU(tau, d, s.tau + i);
  if (c.kind == detail::kVdbe) hn::StoreU(epsilon, d, s.epsilon_at + i);
  return false;
  } else {
  // Phase 1: the move, the backup and every update.
  a = hn::LoadU(di, s.action + i);
  if (c.kind == detail::kVdbe) epsilon = hn::LoadU(d, s.epsilon_at + i);

  // The move: next * 4 + event from the lane's layout.
  const VI base = hn::LoadU(di, s.base + i);
  const VI code = hn::GatherIndex(
      di, s.table, hn::Add(hn::LoadU(di, s.tab + i), hn::Add(hn::Sub(row, base), a)));
  const VI event = hn::And(code, hn::Set(di, 3));
  const auto goal = hn::Eq(event, hn::Set(di, 2));
  const auto bump = hn::Eq(event, ione);
  const VI next_row = hn::Add(base, hn::AndNot(hn::Set(di, 3), code));
  auto by_event = [&](const std::array<double, 3>& v) {
    return hn::IfThenElse(mask_d(goal), hn::Set(d, v[2]),
                          hn::IfThenElse(mask_d(bump), hn::Set(d, v[1]), hn::Set(d, v[0])));
  };

  // The backup: target = r at the goal, r + gamma max Q(s', .) otherwise.
  const V r = by_event(c.reward);
  const V n0 = hn::GatherIndex(d, s.q, next_row);
  const V n1 = hn::GatherIndex(d, s.q, hn::Add(next_row, ione));
  const V n2 = hn::GatherIndex(d, s.q, hn::Add(next_row, hn::Set(di, 2)));
  const V n3 = hn::GatherIndex(d, s.q, hn::Add(next_row, hn::Set(di, 3)));
  V m2 = n0;
  m2 = hn::IfThenElse(hn::Gt(n1, m2), n1, m2);
  m2 = hn::IfThenElse(hn::Gt(n2, m2), n2, m2);
  m2 = hn::IfThenElse(hn::Gt(n3, m2), n3, m2);
  const V target = hn::IfThenElse(mask_d(goal), r, hn::Add(r, hn::Mul(hn::Set(d, c.gamma), m2)));
  const V qa = pick(a, q0, q1, q2, q3);
  V alpha = hn::LoadU(d, s.alpha + i);
  const V updated = hn::Add(qa, hn::Mul(alpha, hn::Sub(target, qa)));
  hn::ScatterIndex(updated, d, s.q, hn::Add(row, a));
  bool attention = false;  // some lane needs the scalar part before the next step

  if (c.kind == detail::kVdbe) {
    // Tokic & Palm: x = exp(-|dQ| / sigma), f = (1 - x) / (1 + x), eps = f / 4 + (3/4) eps.
    const V x = exp_vector(d, hn::Div(hn::Neg(hn::Abs(hn::Sub(updated, qa))), hn::Set(d, c.sigma)));
    const V f = hn::Div(hn::Sub(one, x), hn::Add(one, x));
    const V eps = hn::Add(hn::Mul(hn::Set(d, 1.0 / kMazeActions), f),
                          hn::Mul(hn::Set(d, 1.0 - 1.0 / kMazeActions), epsilon));
    hn::ScatterIndex(eps, d, s.epsilon, hn::ShiftRight<2>(row));
  } else if (c.kind == detail::kMeta) {
    r_mid = hn::Add(r_mid, hn::Div(hn::Sub(r, r_mid), hn::Set(d, c.tau_mid)));
    r_long = hn::Add(r_long, hn::Div(hn::Sub(r, r_long), hn::Set(d, c.tau_long)));
    hn::StoreU(r_mid, d, s.r_mid + i);
    hn::StoreU(r_long, d, s.r_long + i);
    if (c.perturb) {
      // b += mu (r_mid - r_long) s, clamped to [log beta_min, log beta_max]; a new s after `hold` steps.
      b = hn::Add(b, hn::Mul(hn::Mul(hn::Set(d, c.mu), hn::Sub(r_mid, r_long)), perturbation));
      const V lo = hn::Set(d, c.log_min), hi = hn::Set(d, c.log_max);
      b = hn::IfThenElse(hn::Lt(b, lo), lo, hn::IfThenElse(hn::Lt(hi, b), hi, b));
      hn::StoreU(b, d, s.b + i);
      const VI held = hn::Add(hn::LoadU(di, s.held + i), ione);
      hn::StoreU(held, di, s.held + i);
      const auto due = ge_i(held, hn::Set(di, c.hold));
      hn::StoreU(hn::IfThenElseZero(due, ione), di, s.due + i);
      attention = !hn::AllFalse(di, due);
    }
  } else if (c.kind == detail::kFrustration) {
    // The integrator(s) (soc::FrustrationController::observe), then soc::RegimeClassifier::update
    // on the signal, statement by statement.
    V x = by_event(c.outcome);
    if (c.surprise != 0.0) x = hn::Sub(x, hn::Mul(hn::Set(d, c.surprise), hn::Sub(target, qa)));
    const V minimum = hn::Set(d, c.minimum);
    V fast = hn::Add(hn::Mul(hn::Set(d, c.keep), level), hn::Mul(hn::Set(d, c.gain), x));
    if (c.clamp) fast = hn::IfThenElse(hn::Lt(fast, minimum), minimum, fast);
    level = fast;
    V f = fast;  // the signal
    if (c.two) {
      V g = hn::Add(hn::Mul(hn::Set(d, c.keep_slow), hn::LoadU(d, s.slow + i)), hn::Mul(hn::Set(d, c.gain_slow), x));
      if (c.clamp) g = hn::IfThenElse(hn::Lt(g, minimum), minimum, g);
      hn::StoreU(g, d, s.slow + i);
      f = hn::Sub(fast, hn::Mul(hn::Set(d, c.slow_weight), g));
    }
    const RegimeParams& p = c.regimes;
    const V previous = hn::LoadU(d, s.previous + i);
    const VI has_previous = hn::LoadU(di, s.has_previous + i);
    VI above_f = hn::LoadU(di, s.above_frustrated + i);
    VI above_h = hn::LoadU(di, s.above_helpless + i);
    VI in_elation = hn::LoadU(di, s.in_elation + i);
    const VI regime = hn::LoadU(di, s.regime + i);
    const auto sudden_fall =
        hn::And(hn::Ne(has_previous, izero),
                mask_i(hn::Ge(hn::Sub(previous, f), hn::Set(d, p.elation_drop))));
    const auto long_spell = ge_i(above_f, hn::Set(di, p.elation_after));
    above_f = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, p.frustrated_above))),
                             hn::Add(above_f, ione), izero);
    above_h = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, p.helpless_above))),
                             hn::Add(above_h, ione), izero);
    const auto low = mask_i(hn::Lt(f, hn::Set(d, p.optimal_low)));
    const VI elation = hn::Set(di, static_cast<std::int64_t>(Regime::kElation));
    const auto enter = hn::And(hn::And(sudden_fall, long_spell), low);
    const auto was_elation = hn::AndNot(enter, hn::Eq(regime, elation));
    const VI counted = hn::Add(in_elation, ione);
    const auto stay =
        hn::And(hn::And(was_elation, low), hn::Lt(counted, hn::Set(di, p.elation_max)));
    const VI ordinary =
        hn::IfThenElse(ge_i(above_h, hn::Set(di, p.helpless_after)),
                       hn::Set(di, static_cast<std::int64_t>(Regime::kHelpless)),
                       hn::IfThenElse(hn::Gt(above_f, izero),
                                      hn::Set(di, static_cast<std::int64_t>(Regime::kFrustrated)),
                                      hn::Set(di, static_cast<std::int64_t>(Regime::kControl))));
    const VI new_regime = hn::IfThenElse(hn::Or(enter, stay), elation, ordinary);
    in_elation = hn::IfThenElse(enter, izero, hn::IfThenElse(was_elation, counted, in_elation));
    hn::StoreU(f, d, s.previous + i);
    hn::StoreU(ione, di, s.has_previous + i);
    hn::StoreU(above_f, di, s.above_frustrated + i);
    hn::StoreU(above_h, di, s.above_helpless + i);
    hn::StoreU(in_elation, di, s.in_elation + i);
    hn::StoreU(new_regime, di, s.regime + i);
    for (std::int64_t k = 0; k < 4; ++k) {
      std::int64_t* counts = s.in_regime[static_cast<std::size_t>(k)] + i;
      hn::StoreU(hn::Add(hn::LoadU(di, counts),
                         hn::IfThenElseZero(hn::Eq(new_regime, hn::Set(di, k)), ione)),
                 di, counts);
    }
    if (c.scale_learning) {
      // alpha0 * clamp(1 - exp(-f / k), 0, 1)
      const V ef = hn::Sub(one, exp_vector(d, hn::Div(hn::Neg(f), hn::Set(d, c.k))));
      const V clamped =
          hn::IfThenElse(hn::Lt(ef, zero), zero, hn::IfThenElse(hn::Lt(one, ef), one, ef));
      alpha = hn::Mul(hn::Set(d, c.alpha0), clamped);
      hn::StoreU(alpha, d, s.alpha + i);
    }
    hn::StoreU(hn::Add(hn::LoadU(d, s.f_sum + i), f), d, s.f_sum + i);
  } else if (c.kind == detail::kAnnealed) {
    level = hn::IfThenElse(hn::Gt(level, floor), hn::Mul(level, hn::Set(d, c.decay)), level);
  }
  hn::StoreU(level, d, s.level + i);

  const VI steps = hn::Add(hn::LoadU(di, s.steps + i), ione);
  hn::StoreU(steps, di, s.steps + i);
  hn::StoreU(next_row, di, s.row + i);
  // The next state's row for the next step: Q(s', .) as gathered, which the scatter above changed
  // only where s' = s (a bump), at the action taken.
  {
    const auto same = hn::Eq(next_row, row);
    const V nk[4] = {n0, n1, n2, n3};
    for (std::int64_t k = 0; k < 4; ++k) {
      const auto changed = mask_d(hn::And(same, hn::Eq(a, hn::Set(di, k))));
      hn::StoreU(hn::IfThenElse(changed, updated, nk[k]), d, s.current[static_cast<std::size_t>(k)] + i);
    }
  }
  const VI done = hn::IfThenElse(goal, hn::Set(di, 2),
                                 hn::IfThenElseZero(ge_i(steps, hn::Set(di, c.cap)), ione));
  hn::StoreU(done, di, s.done + i);
  return attention || !hn::AllTrue(di, hn::Eq(done, izero));
  }
}

// Phase 0 of every vector of lanes, then phase 1 of every vector: each phase's vectors are
// independent, so their latency chains (the exponentials and the draw; the gathers of the move and
// the next row) overlap in the core instead of one vector's whole step waiting on the last's.
template <int kPhase>
HWY_INLINE bool step_phase(const detail::SoftmaxConstants& c, detail::SoftmaxLanes& s) {
  const hn::ScalableTag<double> d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t lanes = s.lanes;
  bool any = false;
  std::size_t i = 0;
  for (; i + n <= lanes; i += n) any |= step_at<kPhase>(d, c, s, i);
  // The rest in vectors of at most 4, 2 and 1 lanes (a width of 4 on AVX-512 is one half
  // vector, not four single lanes).
  const hn::CappedTag<double, 4> d4;
  const hn::CappedTag<double, 2> d2;
  for (; i + hn::Lanes(d4) <= lanes; i += hn::Lanes(d4)) any |= step_at<kPhase>(d4, c, s, i);
  for (; i + hn::Lanes(d2) <= lanes; i += hn::Lanes(d2)) any |= step_at<kPhase>(d2, c, s, i);
  for (; i < lanes; ++i) any |= step_at<kPhase>(hn::CappedTag<double, 1>(), c, s, i);
  return any;
}

bool softmax_step_target(const detail::SoftmaxConstants& c, detail::SoftmaxLanes& s) {
  step_phase<0>(c, s);
  return step_phase<1>(c, s);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "soc/core/frustration.hpp"
#include "soc/core/overloaded.hpp"
#include "soc/core/random.hpp"
#include "soc/core/regime.hpp"
#include "soc/engine/dispatch.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/log.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/progress.hpp"

namespace soc::engine {

HWY_EXPORT(softmax_step_target);

MazeTables::MazeTables(const MazeSchedule& schedule, int cap, const MazeRewards& rewards,
                       int epochs)
    : cap_(cap), epochs_(epochs), rewards_{rewards.move, rewards.bump, rewards.goal} {
  // soc::MazeEnv's checks (schedule, cap, rewards), so that both engines accept the same input.
  { const MazeEnv check(schedule, cap, rewards); }
  if (epochs < 1) throw std::invalid_argument(fmt::format("epochs must be >= 1, got {}", epochs));
  states_ = schedule.layouts.front().cells();
  // As MazeEnv::build_table: a move that stays is a bump, a move onto the goal ends the epoch.
  for (const MazeLayout& m : schedule.layouts) {
    for (int s = 0; s < states_; ++s) {
      const Cell from = m.cell(s);
      for (int a = 0; a < kMazeActions; ++a) {
        const Cell to = m.target(from, static_cast<MazeAction>(a));
        const MazeEvent e = to == from       ? MazeEvent::kBump
                            : to == m.goal() ? MazeEvent::kGoal
                                             : MazeEvent::kMove;
        codes_.push_back(std::int64_t{m.index(to)} * 4 + static_cast<std::int64_t>(e));
      }
    }
    starts_.push_back(m.index(m.start()));
  }
  for (int e = 1; e <= epochs; ++e) layout_of_epoch_.push_back(schedule.layout_at(e));
}

namespace {
template <class S, class Variant>
struct IsAlternative;
template <class S, class... T>
struct IsAlternative<S, std::variant<T...>> : std::bool_constant<(std::is_same_v<S, T> || ...)> {};
}  // namespace

std::optional<MazeAgent> maze_agent(const AgentSpec& spec) {
  // The agents with a lane kernel are MazeAgent's alternatives; every other one has none.
  return std::visit(
      [](const auto& s) -> std::optional<MazeAgent> {
        if constexpr (IsAlternative<std::decay_t<decltype(s)>, MazeAgent>::value) return MazeAgent{s};
        return std::nullopt;
      },
      spec);
}

namespace {

constexpr std::size_t kIdle = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kWaiting = kIdle - 1;  // takes the next run at the next even step (LaneBatch)

// PhiloxStream's draws on entry l of a batch (the state in its arrays), for the scalar part.
inline std::uint64_t next_word(PhiloxBatch& b, std::size_t l) noexcept {
  std::uint64_t& position = b.position[l];
  std::uint64_t w;
  if ((position & 1) == 0) {
    const PhiloxBlock block = philox_block(b.key[l], b.substream, position >> 1);
    w = block.first;
    b.spare[l] = block.second;
  } else {
    w = b.spare[l];
  }
  ++position;
  return w;
}
inline double next_uniform(PhiloxBatch& b, std::size_t l) noexcept {
  return uniform_from_word(next_word(b, l));
}

// A standard normal deviate from the lane's stream: Marsaglia's polar method (two uniforms per
// try, 1.27 tries on average, the second deviate of the pair discarded), with the engine's own
// logarithm. soc::Rng::normal's Box-Muller needs a cosine, which would be one more function of
// the engine's own.
inline double normal_draw(PhiloxBatch& streams, std::size_t l) noexcept {
  while (true) {
    const double u = 2.0 * next_uniform(streams, l) - 1.0;
    const double v = 2.0 * next_uniform(streams, l) - 1.0;
    const double r2 = u * u + v * v;
    if (r2 < 1.0 && r2 > 0.0) return u * std::sqrt(-2.0 * log_scalar(r2) / r2);
  }
}

// The Q-value every entry of an agent's table starts at.
double q_initial(const MazeAgent& agent) {
  return std::visit([](const auto& spec) { return spec.q.initial; }, agent);
}

// A batch of lanes of one agent: the lanes' state in arrays, stepped by the dispatched
// softmax_step_target; this class does what is left, the ends of epochs and runs and the meta-
// learners' normal draws, for the lanes the step flags.
class LaneBatch {
 public:
  LaneBatch(const MazeTables& maze, std::size_t lanes, std::span<const std::uint64_t> keys,
            std::span<MazeRun> out, const MazeAgent& agent, std::vector<MazeTraceStep>* trace = nullptr)
      : trace_(trace),
        maze_(maze),
        keys_(keys),
        out_(out),
        lanes_(lanes),
        row_stride_(static_cast<std::size_t>(maze.states()) * kMazeActions),
        q_initial_(q_initial(agent)) {
    detail::SoftmaxConstants& c = c_;
    c.reward = {maze.reward(0), maze.reward(1), maze.reward(2)};
    c.cap = maze.cap();
    // One case per agent of MazeAgent: a missing one does not compile.
    std::visit(Overloaded{[&](const QSoftmaxSpec& q) { set_softmax(q); },
                          [&](const EpsilonGreedySpec& g) {
                            c.kind = detail::kEpsilonGreedy;
                            c.gamma = g.q.gamma;
                            fixed_alpha_ = g.q.alpha;
                            c.epsilon = g.epsilon;
                          },
                          [&](const VdbeSpec& v) {
                            c.kind = detail::kVdbe;
                            c.gamma = v.q.gamma;
                            fixed_alpha_ = v.q.alpha;
                            c.value = v.tau;
                            c.sigma = v.sigma;
                            epsilon0_ = v.epsilon0;
                          },
                          [&](const MetaSpec& m) {
                            c.kind = detail::kMeta;
                            c.gamma = m.q.gamma;
                            fixed_alpha_ = m.q.alpha;
                            c.perturb = m.perturb;
                            c.tau_mid = m.tau_mid;
                            c.tau_long = m.tau_long;
                            c.mu = m.mu;
                            c.beta_scale = m.beta_scale;
                            c.beta_min = m.beta_min;
                            c.beta_max = m.beta_max;
                            c.log_min = log_scalar(m.beta_min);
                            c.log_max = log_scalar(m.beta_max);
                            c.hold = m.hold;
                            noise_ = m.noise;
                            log_beta0_ = log_scalar(m.beta0);
                          }},
               agent);
    aligned_ = c.kind == detail::kConstant || c.kind == detail::kAnnealed || c.kind == detail::kFrustration ||
               c.kind == detail::kMeta;
    q_.assign(lanes * row_stride_, 0.0);
    base_.resize(lanes);
    for (std::size_t l = 0; l < lanes; ++l) base_[l] = static_cast<std::int64_t>(l * row_stride_);
    for (auto* v : {&row_, &tab_, &steps_, &done_, &regime_, &has_previous_, &above_f_, &above_h_,
                    &in_elation_, &counts_[0], &counts_[1], &counts_[2], &counts_[3], &held_, &due_, &action_}) {
      v->assign(lanes, 0);
    }
    for (auto* v : {&level_, &slow_, &alpha_, &f_sum_, &previous_, &b_, &perturbation_, &r_mid_, &r_long_, &current_[0],
                    &current_[1], &current_[2], &current_[3], &epsilon_at_}) {
      v->assign(lanes, 0.0);
    }
    if (c.kind == detail::kVdbe) epsilon_.assign(lanes * static_cast<std::size_t>(maze.states()), 0.0);
    run_.assign(lanes, kIdle);
    epoch_.assign(lanes, 0);
    streams_.key.assign(lanes, 0);
    streams_.position.assign(lanes, 0);
    streams_.spare.assign(lanes, 0);
    s_ = {.lanes = lanes,
          .q = q_.data(),
          .table = maze.codes(),
          .base = base_.data(),
          .row = row_.data(),
          .tab = tab_.data(),
          .steps = steps_.data(),
          .done = done_.data(),
          .level = level_.data(),
          .slow = slow_.data(),
          .alpha = alpha_.data(),
          .f_sum = f_sum_.data(),
          .regime = regime_.data(),
          .previous = previous_.data(),
          .has_previous = has_previous_.data(),
          .above_frustrated = above_f_.data(),
          .above_helpless = above_h_.data(),
          .in_elation = in_elation_.data(),
          .in_regime = {counts_[0].data(), counts_[1].data(), counts_[2].data(), counts_[3].data()},
          .current = {current_[0].data(), current_[1].data(), current_[2].data(), current_[3].data()},
          .epsilon = epsilon_.data(),
          .b = b_.data(),
          .perturbation = perturbation_.data(),
          .r_mid = r_mid_.data(),
          .r_long = r_long_.data(),
          .held = held_.data(),
          .due = due_.data(),
          .action = action_.data(),
          .epsilon_at = epsilon_at_.data(),
          .tau = nullptr,
          .streams = &streams_};
    if (trace_ != nullptr) {
      if (lanes != 1) throw std::invalid_argument("a traced batch has one lane");
      tau_.assign(lanes, 0.0);
      s_.tau = tau_.data();
    }
  }

  void set_stop(const std::atomic<bool>* stop) noexcept { stop_ = stop; }

  void run() {
    for (std::size_t l = 0; l < lanes_; ++l) {
      ++active_;
      take(l);
    }
    while (active_ > 0) {
      const std::int64_t state_row = row_[0] - base_[0];  // a traced batch's one lane, before the step
      const bool flagged = HWY_DYNAMIC_DISPATCH(softmax_step_target)(c_, s_);
      ++batch_steps_;
      if (trace_ != nullptr && run_[0] != kIdle && run_[0] != kWaiting) record_step(state_row);
      if (stop_ != nullptr && (batch_steps_ & 4095) == 0 && stop_->load(std::memory_order_relaxed)) throw Cancelled();
      if (!flagged && waiting_ == 0) continue;
      for (std::size_t l = 0; l < lanes_; ++l) {
        if (run_[l] == kIdle) continue;
        if (run_[l] == kWaiting) {
          if (batch_steps_ % 2 == 0) {
            --waiting_;
            take(l);
          }
          continue;
        }
        if (done_[l] != 0) {
          end_epoch(l);
        } else if (due_[l] != 0) {
          perturb(l);
        }
      }
    }
  }

 private:
  void set_softmax(const QSoftmaxSpec& spec) {
    detail::SoftmaxConstants& c = c_;
    c.gamma = spec.q.gamma;
    fixed_alpha_ = spec.q.alpha;
    c.outcome = {spec.outcomes[0], spec.outcomes[1], spec.outcomes[2]};
    if (spec.controller) {
      const ControllerParams& p = *spec.controller;
      c.kind = detail::kFrustration;
      // keep and gain as soc::Frustration defines them, with the engine's exponentials in place
      // of glibc's (chosen by CPU): the exact scheme keep = e^(-L dt), gain = (1 - e^(-L dt)) / L
      // (dt when L = 0), the Euler scheme 1 - L dt and dt.
      const FrustrationParams& fp = p.frustration;
      const auto keep_gain = [&fp](double leak, double& keep, double& gain) {
        if (fp.scheme == IntegrationScheme::kExact) {
          keep = exp_scalar(-leak * fp.dt);
          gain = leak == 0.0 ? fp.dt : -expm1_scalar(-leak * fp.dt) / leak;
        } else {
          keep = 1.0 - leak * fp.dt;
          gain = fp.dt;
        }
      };
      keep_gain(fp.leak, c.keep, c.gain);
      c.surprise = p.signal.prediction_error;
      c.clamp = p.signal.minimum > -std::numeric_limits<double>::infinity();
      c.minimum = p.signal.minimum;
      c.two = p.signal.slow_leak.has_value();
      if (c.two) {
        keep_gain(*p.signal.slow_leak, c.keep_slow, c.gain_slow);
        c.slow_weight = slow_weight(p);
        initial_slow_ = slow_start(p);
      }
      c.floor = p.temperature.floor;
      c.scale = p.temperature.scale;
      c.scale_learning = p.learning_rate.kind == LearningRateKind::kFrustration;
      c.alpha0 = p.learning_rate.alpha;
      c.k = p.learning_rate.k;
      c.regimes = p.regimes;
      initial_level_ = p.frustration.initial;
    } else if (spec.temperature.kind == TemperatureKind::kAnnealed) {
      c.kind = detail::kAnnealed;
      c.floor = spec.temperature.floor;
      c.decay = spec.temperature.decay;
      initial_level_ = spec.temperature.tau0;
      per_epoch_clock_ = spec.temperature.per_epoch;
    } else if (spec.temperature.kind == TemperatureKind::kConstant) {
      c.value = spec.temperature.value;
    } else {
      // A frustration temperature without a controller: QSoftmaxAgent then uses f = 0 for good,
      // a constant min(max(floor, scale * 0), DBL_MAX).
      const double sf = spec.temperature.scale * 0.0;
      const double t = spec.temperature.floor < sf ? sf : spec.temperature.floor;
      c.value = std::min(t, std::numeric_limits<double>::max());
    }
  }

  // Lane l takes the next run of the queue, or goes idle (and keeps stepping its old state,
  // which nothing reads: its run is written, and no run comes after the queue's last).
  void take(std::size_t l) {
    if (next_ == keys_.size()) {
      run_[l] = kIdle;
      --active_;
      return;
    }
    const std::size_t r = next_++;
    run_[l] = r;
    streams_.key[l] = keys_[r];
    streams_.position[l] = 0;
    streams_.spare[l] = 0;
    std::fill_n(q_.begin() + static_cast<std::ptrdiff_t>(l * row_stride_), row_stride_, q_initial_);
    epoch_[l] = 0;
    start_epoch(l, 0);
    regime_[l] = has_previous_[l] = above_f_[l] = above_h_[l] = in_elation_[l] = 0;
    previous_[l] = 0.0;
    level_[l] = initial_level_;
    slow_[l] = initial_slow_;
    const bool scaled = c_.kind == detail::kFrustration && c_.scale_learning;
    alpha_[l] = scaled ? learning_rate(signal(l)) : fixed_alpha_;
    if (c_.kind == detail::kVdbe) {
      const auto states = static_cast<std::size_t>(maze_.states());
      std::fill_n(epsilon_.begin() + static_cast<std::ptrdiff_t>(l * states), states, epsilon0_);
    }
    b_[l] = log_beta0_;
    perturbation_[l] = r_mid_[l] = r_long_[l] = 0.0;
    held_[l] = due_[l] = 0;
    // soc::MetaAgent draws its first perturbation at its first action, before any other draw.
    if (c_.kind == detail::kMeta && c_.perturb) perturb(l);
    const auto epochs = static_cast<std::size_t>(maze_.epochs());
    MazeRun& o = out_[r];
    o.steps.assign(epochs, 0);
    if (c_.kind == detail::kFrustration) {
      o.frustration_mean.assign(epochs, 0.0);
      o.regime.assign(epochs, Regime::kControl);
    } else {
      o.frustration_mean.clear();
      o.regime.clear();
    }
  }

  // The step lane 0 just took from the state whose Q row starts at `state_row`.
  void record_step(std::int64_t state_row) {
    const std::int64_t action = action_[0];
    const auto code = maze_.codes()[static_cast<std::size_t>(tab_[0] + state_row + action)];
    const bool frustration = c_.kind == detail::kFrustration;
    trace_->push_back({.epoch = epoch_[0] + 1,
                       .step = static_cast<int>(steps_[0]),
                       .state = static_cast<int>(state_row / kMazeActions),
                       .action = static_cast<int>(action),
                       .event = static_cast<MazeEvent>(code & 3),
                       .frustration = frustration ? signal(0) : std::numeric_limits<double>::quiet_NaN(),
                       .temperature = c_.kind == detail::kEpsilonGreedy ? std::numeric_limits<double>::quiet_NaN()
                                                                        : tau_[0],
                       .regime = frustration ? static_cast<int>(regime_[0]) : -1});
  }

  // A new perturbation s = noise * N(0, 1) for lane l, held for `hold` steps.
  void perturb(std::size_t l) {
    perturbation_[l] = noise_ * normal_draw(streams_, l);
    held_[l] = 0;
    due_[l] = 0;
  }

  void start_epoch(std::size_t l, int e) {
    steps_[l] = 0;
    if (per_epoch_clock_) level_[l] = initial_level_;  // the annealing clock restarts (clock = "epochs")
    row_[l] = base_[l] + std::int64_t{maze_.start(e)} * kMazeActions;
    for (std::size_t k = 0; k < kMazeActions; ++k) current_[k][l] = q_[static_cast<std::size_t>(row_[l]) + k];
    tab_[l] = maze_.code_offset(e);
    f_sum_[l] = 0.0;
    for (auto& c : counts_) c[l] = 0;
  }

  void end_epoch(std::size_t l) {
    const int e = epoch_[l];
    const auto ei = static_cast<std::size_t>(e);
    const auto steps = static_cast<int>(steps_[l]);
    MazeRun& o = out_[run_[l]];
    o.steps[ei] = done_[l] == 2 ? steps : maze_.cap() + 1;
    if (c_.kind == detail::kFrustration) {
      o.frustration_mean[ei] = f_sum_[l] / steps;
      std::size_t most = 0;  // the first regime with the most steps, as std::max_element
      for (std::size_t k = 1; k < 4; ++k) most = counts_[k][l] > counts_[most][l] ? k : most;
      o.regime[ei] = static_cast<Regime>(most);
    }
    if (e + 1 == maze_.epochs()) {
      // Philox computes a block (two words) for a vector when one of its lanes is at an even
      // position. The agents that draw one word per step (and normals two per try) keep every
      // lane's position as even as the step count if each run starts at an even step, so that
      // a block serves two steps of the whole vector: a new run waits for one. Its results do
      // not depend on when it starts.
      if (aligned_ && batch_steps_ % 2 != 0 && next_ < keys_.size()) {
        run_[l] = kWaiting;
        ++waiting_;
      } else {
        take(l);  // a new run draws its first perturbation there
      }
    } else {
      epoch_[l] = e + 1;
      start_epoch(l, e + 1);
      if (due_[l] != 0) perturb(l);  // the step that ended the epoch also ended the hold
    }
  }

  // Lane l's frustration signal: f, or f - (L'/L) g with two integrators.
  double signal(std::size_t l) const noexcept {
    return c_.two ? level_[l] - c_.slow_weight * slow_[l] : level_[l];
  }

  // alpha0 * clamp(E_f, 0, 1), E_f = 1 - exp(-f / k), as the vector step computes it.
  double learning_rate(double f) const noexcept {
    const double ef = 1.0 - exp_scalar(-f / c_.k);
    return c_.alpha0 * (ef < 0.0 ? 0.0 : 1.0 < ef ? 1.0 : ef);
  }

  std::vector<MazeTraceStep>* trace_;  // every step of the one lane, when traced
  const std::atomic<bool>* stop_ = nullptr;  // set: stop with soc::Cancelled
  const MazeTables& maze_;
  std::span<const std::uint64_t> keys_;
  std::span<MazeRun> out_;
  std::size_t lanes_;
  std::size_t row_stride_;
  double q_initial_;
  double initial_level_ = 0.0;  // f (frustration) or T (annealed) at the start of a run
  double initial_slow_ = 0.0;   // g (two integrators) at the start of a run
  bool per_epoch_clock_ = false;  // annealed: T back to tau0 at every epoch
  double fixed_alpha_ = 1.0;    // alpha, unless the frustration agent scales it
  double epsilon0_ = 1.0;       // VDBE
  double noise_ = 0.0, log_beta0_ = 0.0;  // meta
  detail::SoftmaxConstants c_;
  detail::SoftmaxLanes s_;
  std::vector<double> q_, level_, slow_, alpha_, f_sum_, previous_, epsilon_, b_, perturbation_, r_mid_, r_long_,
      epsilon_at_, tau_;
  std::vector<std::int64_t> base_, row_, tab_, steps_, done_, regime_, has_previous_, above_f_,
      above_h_, in_elation_, held_, due_, action_;
  std::array<std::vector<std::int64_t>, 4> counts_;
  std::array<std::vector<double>, 4> current_;  // Q(s, .) of each lane's state s
  std::vector<std::size_t> run_;
  std::vector<int> epoch_;
  PhiloxBatch streams_;
  std::size_t next_ = 0;
  std::size_t active_ = 0;
  std::uint64_t batch_steps_ = 0;  // calls of the vector step so far
  std::size_t waiting_ = 0;    // lanes in kWaiting
  bool aligned_ = false;       // every step draws one word (kConstant, kAnnealed, kFrustration, kMeta)
};

}  // namespace

void run_maze_lanes(const MazeTables& maze, const MazeAgent& agent,
                    std::span<const std::uint64_t> keys, std::size_t width,
                    std::span<MazeRun> out, const std::atomic<bool>* stop) {
  if (width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  if (out.size() != keys.size()) {
    throw std::invalid_argument("run_maze_lanes: one output slot per stream key is needed");
  }
  if (keys.empty()) return;
  // More lanes than runs would only step idle lanes; a run's result does not depend on it.
  const std::size_t lanes = std::min(width, keys.size());
  // Each spec's validation, as its agent's constructor does it.
  {
    const AgentSpec spec = std::visit([](const auto& a) { return AgentSpec{a}; }, agent);
    const std::unique_ptr<Agent> check = make_agent(spec, maze.states(), kMazeActions);
  }
  LaneBatch batch(maze, lanes, keys, out, agent);
  batch.set_stop(stop);
  batch.run();
}

std::vector<MazeRun> run_maze_engine(const MazeTables& maze, const MazeAgent& agent,
                                     const RunStreams& streams, std::span<const std::uint64_t> runs,
                                     const EngineOptions& options) {
  if (options.width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  std::vector<std::uint64_t> keys(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    keys[i] = stream_key(streams.seed, streams.experiment, streams.agent, runs[i]);
  }
  std::vector<MazeRun> out(runs.size());
  const std::size_t chunk = options.runs_per_task != 0 ? options.runs_per_task : 4 * options.width;
  const std::size_t tasks = (runs.size() + chunk - 1) / chunk;
  // Each task is a batch of consecutive runs written to their own slots: the thread count
  // decides only which thread steps which batch.
  parallel_for(tasks, options.threads, [&](std::size_t t) {
    const std::size_t first = t * chunk;
    const std::size_t n = std::min(chunk, runs.size() - first);
    run_maze_lanes(maze, agent, std::span(keys).subspan(first, n), options.width,
                   std::span(out).subspan(first, n));
  });
  return out;
}

Stepper stepper_of(const AgentSpec& spec, const EngineOptions& options) {
  return options.reference || !maze_agent(spec) ? Stepper::kReference : Stepper::kLanes;
}

const char* stepper_name(Stepper s) noexcept { return s == Stepper::kLanes ? "lanes" : "reference"; }

nlohmann::json engine_record(std::span<const NamedAgent> agents, const EngineOptions& options) {
  nlohmann::json steppers = nlohmann::json::object();
  for (const NamedAgent& a : agents) steppers[a.name] = stepper_name(stepper_of(a.spec, options));
  return {{"stepper", steppers}, {"target", dispatch_target_name()}, {"width", options.width}};
}

void run_maze_jobs(std::span<const MazeJob> jobs, const EngineOptions& options, Progress* progress) {
  if (options.width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  // Everything that can be refused is refused here, before the first run: the maze (as
  // soc::MazeEnv does) and each agent's specification (as its constructor does).
  std::vector<std::optional<MazeTables>> tables(jobs.size());
  std::vector<std::optional<MazeAgent>> agents(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const MazeJob& job = jobs[j];
    if (job.schedule == nullptr || job.rewards == nullptr || job.agent == nullptr) {
      throw std::invalid_argument("run_maze_jobs: a job without its maze, rewards or agent");
    }
    if (job.out.size() != job.keys.size()) {
      throw std::invalid_argument("run_maze_jobs: one output slot per stream key is needed");
    }
    tables[j].emplace(*job.schedule, job.cap, *job.rewards, job.epochs);
    { const std::unique_ptr<Agent> check = make_agent(job.agent->spec, tables[j]->states(), kMazeActions); }
    if (stepper_of(job.agent->spec, options) == Stepper::kLanes) agents[j] = maze_agent(job.agent->spec);
  }
  const std::size_t chunk = options.runs_per_task != 0 ? options.runs_per_task : 4 * options.width;
  struct Task {
    std::size_t job, first, count;
  };
  // The first task of every job goes first, then the rest job after job: the progress line then
  // knows early what a run of each job costs. The order changes no result (each run has its slot).
  std::vector<Task> tasks;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!jobs[j].keys.empty()) tasks.push_back({j, 0, std::min(chunk, jobs[j].keys.size())});
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (std::size_t first = chunk; first < jobs[j].keys.size(); first += chunk) {
      tasks.push_back({j, first, std::min(chunk, jobs[j].keys.size() - first)});
    }
  }
  std::vector<std::size_t> groups(jobs.size(), Progress::kNoGroup);
  if (progress != nullptr) {
    for (std::size_t j = 0; j < jobs.size(); ++j) groups[j] = progress->add_group(jobs[j].keys.size());
  }
  parallel_for(tasks.size(), options.threads, [&](std::size_t t) {
    const auto started = std::chrono::steady_clock::now();
    const Task& task = tasks[t];
    const MazeJob& job = jobs[task.job];
    const auto keys = job.keys.subspan(task.first, task.count);
    const auto out = job.out.subspan(task.first, task.count);
    if (agents[task.job]) {
      run_maze_lanes(*tables[task.job], *agents[task.job], keys, options.width, out,
                     progress != nullptr ? progress->cancel_flag() : nullptr);
    } else {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        out[i] = run_maze_once(*job.schedule, job.cap, *job.rewards, job.epochs, *job.agent, Rng(keys[i]));
      }
    }
    if (progress != nullptr) {
      double steps = 0.0;
      for (const MazeRun& r : out) {
        for (const int n : r.steps) steps += std::min(n, job.cap);
      }
      progress->advance(task.count, steps,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                        groups[task.job]);
    }
  });
}

MazeRun trace_maze_run(const MazeJob& job, std::size_t run, const EngineOptions& options,
                       std::vector<MazeTraceStep>& trace) {
  if (job.schedule == nullptr || job.rewards == nullptr || job.agent == nullptr) {
    throw std::invalid_argument("trace_maze_run: a job without its maze, rewards or agent");
  }
  if (run >= job.keys.size()) throw std::invalid_argument("trace_maze_run: the job has no such run");
  if (stepper_of(job.agent->spec, options) == Stepper::kReference) {
    return run_maze_once(*job.schedule, job.cap, *job.rewards, job.epochs, *job.agent, Rng(job.keys[run]), &trace);
  }
  const MazeTables tables(*job.schedule, job.cap, *job.rewards, job.epochs);
  std::vector<MazeRun> out(1);
  LaneBatch(tables, 1, job.keys.subspan(run, 1), out, *maze_agent(job.agent->spec), &trace).run();
  return std::move(out[0]);
}

}  // namespace soc::engine
#endif  // HWY_ONCE
