// The lane kernel of the meta-learners (meta.hpp) in the engine's lockstep step
// (soc/engine/lanes.hpp has the contract, lane_step-inl.hpp the shared step). Per lane: every
// `hold` steps (and before the first) s = noise * a standard normal (Marsaglia's polar method,
// the first deviate of each accepted pair, with the engine's log_scalar, log.hpp; drawn by the
// scalar part, engine::normal_draw, for the lanes the step flags); beta = clamp(exp_scalar(b + s),
// beta_min, beta_max) (the deterministic variant: beta_scale * exp_scalar(r_mid - r_long)), the
// softmax draw of maze_engine.hpp at tau = 1 / beta; after the shared backup r_mid += (r - r_mid)
// / tau_mid, r_long likewise, and b = clamp(b + mu (r_mid - r_long) s, log_scalar(beta_min),
// log_scalar(beta_max)), as soc::MetaAgent. Every step draws one word (the softmax's uniform).

#ifndef SOC_AGENTS_META_INL_ONCE_
#define SOC_AGENTS_META_INL_ONCE_
#include <cstddef>
#include <cstdint>
#include <vector>

#include "soc/agents/meta.hpp"
#include "soc/engine/lanes.hpp"
#include "soc/engine/log.hpp"
#include "soc/engine/maze_run.hpp"

namespace soc::engine {

class MetaLanes : public LaneKernelHooks {
 public:
  using Spec = MetaSpec;
  using Real = double;  // double lanes only: its normal deviates and logarithm are double's
  MetaLanes(const MetaSpec& m, std::size_t lanes, int /*states*/)
      : perturb(m.perturb),
        tau_mid(m.tau_mid),
        tau_long(m.tau_long),
        mu(m.mu),
        beta_scale(m.beta_scale),
        beta_min(m.beta_min),
        beta_max(m.beta_max),
        log_min(log_scalar(m.beta_min)),
        log_max(log_scalar(m.beta_max)),
        hold(m.hold),
        noise(m.noise),
        log_beta0(log_scalar(m.beta0)) {
    for (auto* v : {&b, &perturbation, &r_mid, &r_long}) v->assign(lanes, 0.0);
    for (auto* v : {&held, &due}) v->assign(lanes, 0);
  }

  [[nodiscard]] bool one_word_per_step() const noexcept { return true; }
  void start_run(std::size_t l, LaneShared& s, MazeRun& /*out*/, std::size_t /*epochs*/) {
    b[l] = log_beta0;
    perturbation[l] = r_mid[l] = r_long[l] = 0.0;
    held[l] = due[l] = 0;
    // soc::MetaAgent draws its first perturbation at its first action, before any other draw.
    if (perturb) new_perturbation(l, *s.streams);
  }
  void after_step(std::size_t l, LaneShared& s) {
    if (due[l] != 0) new_perturbation(l, *s.streams);  // the hold is over
  }

  // The constants: beta = clamp(exp(b + s)) or clamp(beta_scale exp(r_mid - r_long)).
  bool perturb;
  double tau_mid, tau_long, mu, beta_scale;
  double beta_min, beta_max, log_min, log_max;  // log_* = log_scalar(beta_*)
  std::int64_t hold;
  double noise, log_beta0;

  // The lanes' state: b, the perturbation s, the running averages, the steps s has been held, and
  // whether a new s is due (drawn by after_step, from the lane's stream, before the next step).
  std::vector<double> b, perturbation, r_mid, r_long;
  std::vector<std::int64_t> held, due;

 private:
  // A new perturbation s = noise * N(0, 1) for lane l, held for `hold` steps.
  void new_perturbation(std::size_t l, PhiloxBatch& streams) {
    perturbation[l] = noise * normal_draw(streams, l);
    held[l] = 0;
    due[l] = 0;
  }
};

template <>
struct LaneKernel<MetaSpec> {
  using type = MetaLanes;
};

}  // namespace soc::engine
#endif  // SOC_AGENTS_META_INL_ONCE_

// The vector step, per Highway target.
#if defined(SOC_AGENTS_META_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_AGENTS_META_INL_HPP_
#undef SOC_AGENTS_META_INL_HPP_
#else
#define SOC_AGENTS_META_INL_HPP_
#endif

#include "soc/engine/exp-inl.hpp"
#include "soc/engine/lane_step-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <>
struct LaneOps<MetaLanes> {
  template <class D>
  static HWY_INLINE hn::Vec<hn::RebindToSigned<D>> choose(MetaLanes& c, DrawState<D>& st) {
    const D d;
    using V = hn::Vec<D>;
    const std::size_t i = st.i;
    // tau = 1 / clamp(raw, beta_min, beta_max), raw = exp(b + s) or beta_scale exp(r_mid - r_long)
    const V raw = c.perturb ? exp_vector(d, hn::Add(hn::LoadU(d, c.b.data() + i), hn::LoadU(d, c.perturbation.data() + i)))
                            : hn::Mul(hn::Set(d, c.beta_scale),
                                      exp_vector(d, hn::Sub(hn::LoadU(d, c.r_mid.data() + i), hn::LoadU(d, c.r_long.data() + i))));
    const V lo = hn::Set(d, c.beta_min), hi = hn::Set(d, c.beta_max);
    const V tau = hn::Div(hn::Set(d, 1.0), hn::IfThenElse(hn::Lt(raw, lo), lo, hn::IfThenElse(hn::Lt(hi, raw), hi, raw)));
    st.tau = tau;
    return softmax_choice(st, tau, hn::FirstN(d, hn::Lanes(d)));
  }

  template <class D>
  static HWY_INLINE bool learn(MetaLanes& c, LearnState<D>& st) {
    const D d;
    const hn::RebindToSigned<D> di;
    using V = hn::Vec<D>;
    const std::size_t i = st.i;
    V r_mid = hn::LoadU(d, c.r_mid.data() + i);
    V r_long = hn::LoadU(d, c.r_long.data() + i);
    r_mid = hn::Add(r_mid, hn::Div(hn::Sub(st.r, r_mid), hn::Set(d, c.tau_mid)));
    r_long = hn::Add(r_long, hn::Div(hn::Sub(st.r, r_long), hn::Set(d, c.tau_long)));
    hn::StoreU(r_mid, d, c.r_mid.data() + i);
    hn::StoreU(r_long, d, c.r_long.data() + i);
    if (!c.perturb) return false;
    // b += mu (r_mid - r_long) s, clamped to [log beta_min, log beta_max]; a new s after `hold` steps.
    V b = hn::Add(hn::LoadU(d, c.b.data() + i),
                  hn::Mul(hn::Mul(hn::Set(d, c.mu), hn::Sub(r_mid, r_long)), hn::LoadU(d, c.perturbation.data() + i)));
    const V lo = hn::Set(d, c.log_min), hi = hn::Set(d, c.log_max);
    b = hn::IfThenElse(hn::Lt(b, lo), lo, hn::IfThenElse(hn::Lt(hi, b), hi, b));
    hn::StoreU(b, d, c.b.data() + i);
    const auto held = hn::Add(hn::LoadU(di, c.held.data() + i), hn::Set(di, 1));
    hn::StoreU(held, di, c.held.data() + i);
    const auto due = hn::Not(hn::Lt(held, hn::Set(di, c.hold)));
    hn::StoreU(hn::IfThenElseZero(due, hn::Set(di, 1)), di, c.due.data() + i);
    return !hn::AllFalse(di, due);
  }
};

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_AGENTS_META_INL_HPP_
