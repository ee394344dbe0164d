// The lane kernel of the paper's agents (q_softmax.hpp) in the engine's lockstep step
// (soc/engine/lanes.hpp has the contract, lane_step-inl.hpp the shared step). Per lane:
//
//   tau      = the lane's temperature (below), and the softmax draw of maze_engine.hpp at tau;
//              after the backup the temperature advances:
//   constant     tau = value
//   annealed     tau = max(floor, T), T = tau0 at the start of a run (of each epoch with
//                clock = "epochs"), T = T * decay after each step while T > floor
//   frustration  f = keep * f + gain * A_o (keep = exp_scalar(-L dt), gain = -expm1_scalar(-L dt) / L,
//                dt when L = 0; Euler: 1 - L dt and dt), the lane's regime classifier fed f
//                (soc::RegimeClassifier::update), and tau = min(max(floor, scale * f), DBL_MAX);
//                with learning_rate = "frustration", alpha = alpha0 * clamp(1 - exp_scalar(-f / k),
//                0, 1). The signal's variants (soc::SignalParams): the integrator is fed
//                x = A_o - w * (target - Q(s, a)) when w = prediction_error != 0 (Q(s, a) before
//                the backup); f = minimum where f < minimum when a minimum is set; with slow_leak
//                a second integrator g = keep' * g + gain' * x (clamped alike, starting at
//                f0 * L / L'), and f - (L'/L) g in place of f for tau, alpha, the classifier and
//                the epoch's mean. (soc_core computes E_f with std::expm1, whose glibc
//                implementation is chosen by CPU; the engine's own exponential keeps the bits the
//                same everywhere. The two differ by about 1e-16 in absolute terms.)
//
// A frustration temperature without a controller is QSoftmaxAgent's f = 0 for good: the constant
// min(max(floor, scale * 0), DBL_MAX). Every step draws one word (the softmax's uniform).

#ifndef SOC_AGENTS_Q_SOFTMAX_INL_ONCE_
#define SOC_AGENTS_Q_SOFTMAX_INL_ONCE_
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "soc/agents/q_softmax.hpp"
#include "soc/core/controller.hpp"
#include "soc/core/regime.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/lanes.hpp"
#include "soc/engine/maze_run.hpp"

namespace soc::engine {

/// The kernel over the lanes' number type T (lanes.hpp): double, or float for the float lanes,
/// whose constants are the double ones rounded to float once.
template <class T>
class QSoftmaxLanesOf : public LaneKernelHooks {
 public:
  using Spec = QSoftmaxSpec;
  using Real = T;
  using Int = LaneInt<T>;
  enum class Kind { kConstant, kAnnealed, kFrustration };

  QSoftmaxLanesOf(const QSoftmaxSpec& spec, std::size_t lanes, int /*states*/)
      : outcome{T(spec.outcomes[0]), T(spec.outcomes[1]), T(spec.outcomes[2])} {
    if (spec.controller) {
      const ControllerParams& p = *spec.controller;
      kind = Kind::kFrustration;
      // keep and gain as soc::Frustration defines them, with the engine's exponentials in place
      // of glibc's (chosen by CPU): the exact scheme keep = e^(-L dt), gain = (1 - e^(-L dt)) / L
      // (dt when L = 0), the Euler scheme 1 - L dt and dt.
      const FrustrationParams& fp = p.frustration;
      const auto keep_gain = [&fp](double leak, T& k, T& g) {
        if (fp.scheme == IntegrationScheme::kExact) {
          k = T(exp_scalar(-leak * fp.dt));
          g = T(leak == 0.0 ? fp.dt : -expm1_scalar(-leak * fp.dt) / leak);
        } else {
          k = T(1.0 - leak * fp.dt);
          g = T(fp.dt);
        }
      };
      keep_gain(fp.leak, keep, gain);
      surprise = T(p.signal.prediction_error);
      clamp = p.signal.minimum > -std::numeric_limits<double>::infinity();
      minimum = T(p.signal.minimum);
      two = p.signal.slow_leak.has_value();
      if (two) {
        keep_gain(*p.signal.slow_leak, keep_slow, gain_slow);
        slow_weight = T(soc::slow_weight(p));
        initial_slow = T(slow_start(p));
      }
      floor = T(p.temperature.floor);
      scale = T(p.temperature.scale);
      scale_learning = p.learning_rate.kind == LearningRateKind::kFrustration;
      alpha0 = T(p.learning_rate.alpha);
      k = T(p.learning_rate.k);
      regimes = p.regimes;
      initial_level = T(p.frustration.initial);
    } else if (spec.temperature.kind == TemperatureKind::kAnnealed) {
      kind = Kind::kAnnealed;
      floor = T(spec.temperature.floor);
      decay = T(spec.temperature.decay);
      initial_level = T(spec.temperature.tau0);
      per_epoch_clock = spec.temperature.per_epoch;
    } else if (spec.temperature.kind == TemperatureKind::kConstant) {
      value = T(spec.temperature.value);
    } else {
      const double sf = spec.temperature.scale * 0.0;
      const double t = spec.temperature.floor < sf ? sf : spec.temperature.floor;
      value = T(std::min(t, std::numeric_limits<double>::max()));
    }
    for (auto* v : {&level, &slow, &f_sum, &f_low, &previous}) v->assign(lanes, T(0));
    for (auto* v : {&regime, &has_previous, &above_f, &above_h, &in_elation, &in_regime[0], &in_regime[1],
                    &in_regime[2], &in_regime[3]}) {
      v->assign(lanes, 0);
    }
  }

  [[nodiscard]] bool one_word_per_step() const noexcept { return true; }

  void start_run(std::size_t l, LaneSharedOf<T>& s, MazeRun& out, std::size_t epochs) {
    regime[l] = has_previous[l] = above_f[l] = above_h[l] = in_elation[l] = 0;
    previous[l] = T(0);
    level[l] = initial_level;
    slow[l] = initial_slow;
    if (kind != Kind::kFrustration) return;
    if (scale_learning) s.alpha[l] = learning_rate(signal(l));
    out.frustration_mean.assign(epochs, 0.0);
    out.regime.assign(epochs, Regime::kControl);
  }

  void start_epoch(std::size_t l) {
    if (per_epoch_clock) level[l] = initial_level;  // the annealing clock restarts (clock = "epochs")
    f_sum[l] = f_low[l] = T(0);
    for (auto& c : in_regime) c[l] = 0;
  }

  void end_epoch(std::size_t l, std::size_t epoch, int steps, MazeRun& out) const {
    if (kind != Kind::kFrustration) return;
    if constexpr (std::is_same_v<T, double>) {
      out.frustration_mean[epoch] = f_sum[l] / steps;
    } else {
      out.frustration_mean[epoch] = static_cast<double>(f_sum[l]) / steps;  // steps past 2^24 are not floats
    }
    std::size_t most = 0;  // the first regime with the most steps, as std::max_element
    for (std::size_t r = 1; r < 4; ++r) most = in_regime[r][l] > in_regime[most][l] ? r : most;
    out.regime[epoch] = static_cast<Regime>(most);
  }

  void trace(std::size_t l, double tau, MazeTraceStep& step) const {
    const bool frustration = kind == Kind::kFrustration;
    step.frustration = frustration ? static_cast<double>(signal(l)) : std::numeric_limits<double>::quiet_NaN();
    step.temperature = tau;
    step.regime = frustration ? static_cast<int>(regime[l]) : -1;
  }

  /// Lane l's frustration signal: f, or f - (L'/L) g with two integrators.
  [[nodiscard]] T signal(std::size_t l) const noexcept { return two ? level[l] - slow_weight * slow[l] : level[l]; }

  /// alpha0 * clamp(E_f, 0, 1), E_f = 1 - exp(-f / k), as the vector step computes it.
  [[nodiscard]] T learning_rate(T f) const noexcept {
    const T ef = T(1) - exp_of(-f / k);
    return alpha0 * (ef < T(0) ? T(0) : T(1) < ef ? T(1) : ef);
  }

  // The constants, as the vector step reads them.
  Kind kind = Kind::kConstant;
  T value = 1;              // constant: tau
  T floor = 0;              // annealed, frustration
  T decay = 1;              // annealed
  T scale = 1;              // frustration: tau = min(max(floor, scale * f), the largest T)
  T keep = 1, gain = 1;     // frustration: f = keep * f + gain * A_o
  // The signal's variants (soc::SignalParams): x = A_o - surprise * delta; each integrator
  // clamped below at `minimum` when `clamp`; with `two`, a slow integrator g = keep_slow g +
  // gain_slow x and the signal f - slow_weight g (slow_weight = L' / L).
  T surprise = 0;
  bool clamp = false;
  T minimum = 0;
  bool two = false;
  T keep_slow = 1, gain_slow = 1, slow_weight = 0;
  bool scale_learning = false;  // learning_rate = "frustration"
  T alpha0 = 1, k = 2;          // alpha = alpha0 * clamp(1 - exp(-f / k), 0, 1)
  std::array<T, 3> outcome{};   // A_o by soc::MazeEvent
  RegimeParams regimes{};
  T initial_level = 0;  // f (frustration) or T (annealed) at the start of a run
  T initial_slow = 0;   // g (two integrators) at the start of a run
  bool per_epoch_clock = false;  // annealed: T back to tau0 at every epoch

  // The lanes' state.
  std::vector<T> level;  // f (frustration) or T (annealed)
  std::vector<T> slow;   // g (two integrators)
  std::vector<T> f_sum;  // sum of the signal over the epoch's steps
  // The float lanes' sum is compensated (Kahan): f_low holds what the last addition lost, so that
  // the mean of an epoch of 10^8 steps is as good as of 10^3 (a plain float sum stops growing
  // near 2^24 times its terms). Unused in the double lanes.
  std::vector<T> f_low;
  // soc::RegimeClassifier's state, field by field, and the steps of the epoch in each regime.
  std::vector<T> previous;
  std::vector<Int> regime, has_previous, above_f, above_h, in_elation;
  std::array<std::vector<Int>, 4> in_regime;
};
using QSoftmaxLanes = QSoftmaxLanesOf<double>;

template <>
struct LaneKernel<QSoftmaxSpec> {
  using type = QSoftmaxLanes;
};
template <>
struct FloatLaneKernel<QSoftmaxSpec> {
  using type = QSoftmaxLanesOf<float>;
};

}  // namespace soc::engine
#endif  // SOC_AGENTS_Q_SOFTMAX_INL_ONCE_

// The vector step, per Highway target.
#if defined(SOC_AGENTS_Q_SOFTMAX_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_AGENTS_Q_SOFTMAX_INL_HPP_
#undef SOC_AGENTS_Q_SOFTMAX_INL_HPP_
#else
#define SOC_AGENTS_Q_SOFTMAX_INL_HPP_
#endif

#include "soc/engine/lane_step-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
struct LaneOps<QSoftmaxLanesOf<T>> {
  using Kernel = QSoftmaxLanesOf<T>;
  using Kind = typename Kernel::Kind;

  template <class D>
  static HWY_INLINE hn::Vec<hn::RebindToSigned<D>> choose(Kernel& c, DrawState<D>& st) {
    const D d;
    using V = hn::Vec<D>;
    V tau = hn::Set(d, c.value);
    if (c.kind == Kind::kFrustration) {
      // min(max(floor, scale * sigma), the largest T), sigma = f or f - (L'/L) g
      const V level = hn::LoadU(d, c.level.data() + st.i);
      const V sigma =
          c.two ? hn::Sub(level, hn::Mul(hn::Set(d, c.slow_weight), hn::LoadU(d, c.slow.data() + st.i))) : level;
      const V sf = hn::Mul(hn::Set(d, c.scale), sigma);
      const V floor = hn::Set(d, c.floor);
      const V t = hn::IfThenElse(hn::Lt(floor, sf), sf, floor);
      const V big = hn::Set(d, std::numeric_limits<T>::max());
      tau = hn::IfThenElse(hn::Lt(big, t), big, t);
    } else if (c.kind == Kind::kAnnealed) {
      const V level = hn::LoadU(d, c.level.data() + st.i);
      const V floor = hn::Set(d, c.floor);
      tau = hn::IfThenElse(hn::Lt(floor, level), level, floor);  // max(floor, T)
    }
    st.tau = tau;
    return softmax_choice(st, tau, hn::FirstN(d, hn::Lanes(d)));
  }

  template <class D>
  static HWY_INLINE bool learn(Kernel& c, LearnState<D>& st) {
    const D d;
    const hn::RebindToSigned<D> di;
    using V = hn::Vec<D>;
    using VI = hn::Vec<decltype(di)>;
    const std::size_t i = st.i;
    if (c.kind == Kind::kAnnealed) {
      V level = hn::LoadU(d, c.level.data() + i);
      level = hn::IfThenElse(hn::Gt(level, hn::Set(d, c.floor)), hn::Mul(level, hn::Set(d, c.decay)), level);
      hn::StoreU(level, d, c.level.data() + i);
      return false;
    }
    if (c.kind != Kind::kFrustration) return false;
    const V one = hn::Set(d, T(1));
    const V zero = hn::Zero(d);
    const VI ione = hn::Set(di, 1);
    const VI izero = hn::Zero(di);
    auto mask_i = [&](auto m) { return hn::RebindMask(di, m); };
    auto ge_i = [&](VI a, VI b) { return hn::Not(hn::Lt(a, b)); };
    using Int = hn::TFromD<decltype(di)>;
    // A count parameter as an index lane (32-bit in the float lanes, where a larger one is read as
    // 2^31 - 1: the counts saturate there).
    const auto count = [](std::int64_t n) { return static_cast<Int>(std::min<std::int64_t>(n, std::numeric_limits<Int>::max())); };
    // The integrator(s) (soc::FrustrationController::observe), then soc::RegimeClassifier::update
    // on the signal, statement by statement.
    V x = st.by_event(c.outcome);
    if (c.surprise != 0.0) x = hn::Sub(x, hn::Mul(hn::Set(d, c.surprise), hn::Sub(st.target, st.qa)));
    const V minimum = hn::Set(d, c.minimum);
    V fast = hn::Add(hn::Mul(hn::Set(d, c.keep), hn::LoadU(d, c.level.data() + i)), hn::Mul(hn::Set(d, c.gain), x));
    if (c.clamp) fast = hn::IfThenElse(hn::Lt(fast, minimum), minimum, fast);
    hn::StoreU(fast, d, c.level.data() + i);
    V f = fast;  // the signal
    if (c.two) {
      V g = hn::Add(hn::Mul(hn::Set(d, c.keep_slow), hn::LoadU(d, c.slow.data() + i)), hn::Mul(hn::Set(d, c.gain_slow), x));
      if (c.clamp) g = hn::IfThenElse(hn::Lt(g, minimum), minimum, g);
      hn::StoreU(g, d, c.slow.data() + i);
      f = hn::Sub(fast, hn::Mul(hn::Set(d, c.slow_weight), g));
    }
    const RegimeParams& p = c.regimes;
    const V previous = hn::LoadU(d, c.previous.data() + i);
    const VI has_previous = hn::LoadU(di, c.has_previous.data() + i);
    VI above_f = hn::LoadU(di, c.above_f.data() + i);
    VI above_h = hn::LoadU(di, c.above_h.data() + i);
    VI in_elation = hn::LoadU(di, c.in_elation.data() + i);
    const VI regime = hn::LoadU(di, c.regime.data() + i);
    const auto sudden_fall = hn::And(hn::Ne(has_previous, izero),
                                     mask_i(hn::Ge(hn::Sub(previous, f), hn::Set(d, T(p.elation_drop)))));
    const auto long_spell = ge_i(above_f, hn::Set(di, count(p.elation_after)));
    // The counts of consecutive steps above a threshold, saturating at the index lane's largest
    // value (a no-op in 64 bits; in the float lanes' 32 bits, a run of more than 2^31 steps).
    auto counted_up = [&](VI n) HWY_ATTR {
      if constexpr (sizeof(Int) == 4) {
        return hn::Add(n, hn::IfThenElseZero(hn::Lt(n, hn::Set(di, std::numeric_limits<Int>::max())), ione));
      } else {
        return hn::Add(n, ione);
      }
    };
    above_f = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, T(p.frustrated_above)))), counted_up(above_f), izero);
    above_h = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, T(p.helpless_above)))), counted_up(above_h), izero);
    const auto low = mask_i(hn::Lt(f, hn::Set(d, T(p.optimal_low))));
    const VI elation = hn::Set(di, static_cast<Int>(Regime::kElation));
    const auto enter = hn::And(hn::And(sudden_fall, long_spell), low);
    const auto was_elation = hn::AndNot(enter, hn::Eq(regime, elation));
    const VI counted = hn::Add(in_elation, ione);
    const auto stay = hn::And(hn::And(was_elation, low), hn::Lt(counted, hn::Set(di, count(p.elation_max))));
    const VI ordinary = hn::IfThenElse(ge_i(above_h, hn::Set(di, count(p.helpless_after))),
                                       hn::Set(di, static_cast<Int>(Regime::kHelpless)),
                                       hn::IfThenElse(hn::Gt(above_f, izero),
                                                      hn::Set(di, static_cast<Int>(Regime::kFrustrated)),
                                                      hn::Set(di, static_cast<Int>(Regime::kControl))));
    const VI new_regime = hn::IfThenElse(hn::Or(enter, stay), elation, ordinary);
    in_elation = hn::IfThenElse(enter, izero, hn::IfThenElse(was_elation, counted, in_elation));
    hn::StoreU(f, d, c.previous.data() + i);
    hn::StoreU(ione, di, c.has_previous.data() + i);
    hn::StoreU(above_f, di, c.above_f.data() + i);
    hn::StoreU(above_h, di, c.above_h.data() + i);
    hn::StoreU(in_elation, di, c.in_elation.data() + i);
    hn::StoreU(new_regime, di, c.regime.data() + i);
    for (Int r = 0; r < 4; ++r) {
      Int* counts = c.in_regime[static_cast<std::size_t>(r)].data() + i;
      hn::StoreU(hn::Add(hn::LoadU(di, counts), hn::IfThenElseZero(hn::Eq(new_regime, hn::Set(di, r)), ione)), di,
                 counts);
    }
    if (c.scale_learning) {
      // alpha0 * clamp(1 - exp(-f / k), 0, 1)
      const V ef = hn::Sub(one, exp_lanes(d, hn::Div(hn::Neg(f), hn::Set(d, c.k))));
      const V clamped = hn::IfThenElse(hn::Lt(ef, zero), zero, hn::IfThenElse(hn::Lt(one, ef), one, ef));
      hn::StoreU(hn::Mul(hn::Set(d, c.alpha0), clamped), d, st.s.alpha + i);
    }
    if constexpr (sizeof(T) == 4) {
      // Kahan: y = f - low; t = sum + y; low = (t - sum) - y; sum = t.
      const V sum = hn::LoadU(d, c.f_sum.data() + i);
      const V y = hn::Sub(f, hn::LoadU(d, c.f_low.data() + i));
      const V t = hn::Add(sum, y);
      hn::StoreU(hn::Sub(hn::Sub(t, sum), y), d, c.f_low.data() + i);
      hn::StoreU(t, d, c.f_sum.data() + i);
    } else {
      hn::StoreU(hn::Add(hn::LoadU(d, c.f_sum.data() + i), f), d, c.f_sum.data() + i);
    }
    return false;
  }
};

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_AGENTS_Q_SOFTMAX_INL_HPP_
