#pragma once
// The frustration module, ready to steer any learner (DESIGN 1.2, 1.3).
//
// It integrates the outcomes of the agent's actions (Frustration), classifies the
// trace into regimes (RegimeClassifier), and derives from the current level the
// softmax temperature (tau = max(floor, scale*f)) and the learning rate (alpha, or
// alpha0*E_f). It never calls the policy or the learner: whoever owns them reads
// temperature() and learning_rate() and passes them on through their setters,
// so policies know nothing of frustration.
//
// Beyond the paper (docs/model.md 12), the signal can be shaped by SignalParams; the defaults are
// the paper's integrator, bit for bit:
//   fed      x = A_o - w * delta         delta: the learner's TD error of the step (w = prediction_error)
//   fast     f = max(minimum, keep * f + gain * x)      leak L (the paper's integrator)
//   slow     g = max(minimum, keep' * g + gain' * x)    only with slow_leak 0 < L' < L
//   signal   sigma = f, or f - (L'/L) g with two        sets tau, alpha and the regime
// With two integrators f and g are integrals of x with different leaks: L f and L' g are running
// averages of x over ~1/L and ~1/L' steps, so sigma = (L f - L' g) / L is how much worse the
// recent outcomes are than the long-run ones, in the units of f (0 while outcomes are steady).
//
// Example, inside your own agent's step:
//     soc::FrustrationController ctl({.frustration = {.leak = 1.0}});
//     ...
//     ctl.observe(outcome);                     // A_o of the action just taken
//     policy.set_temperature(ctl.temperature());
//     learner.set_learning_rate(ctl.learning_rate());
//     if (ctl.regime() == soc::Regime::kHelpless) { /* choose an easier goal */ }
#include <limits>
#include <optional>

#include "soc/core/frustration.hpp"
#include "soc/core/regime.hpp"
#include "soc/core/temperature.hpp"

namespace soc {

/// How outcomes become the signal that sets the temperature (the defaults: the paper's).
struct SignalParams {
  /// w >= 0, finite: the integrators are fed A_o - w * delta, delta the learner's TD error
  /// (target - Q(s, a) before the backup). 0: the paper's fixed outcomes.
  double prediction_error = 0.0;
  /// Lower bound of each integrator after every update (-inf: none). With a very negative
  /// A_goal and minimum 0, frustration grows while reward does not come and falls to 0 on it.
  double minimum = -std::numeric_limits<double>::infinity();
  /// Two integrators: a slow one of leak L' (0 < L' < L, same dt and scheme) fed the same x,
  /// starting at f0 * L / L' (the same average as f); the signal is f - (L'/L) g.
  std::optional<double> slow_leak{};
};

struct ControllerParams {
  FrustrationParams frustration{};
  SignalParams signal{};
  /// Temperature as a function of f; kind is forced to kFrustration.
  TemperatureParams temperature{.kind = TemperatureKind::kFrustration};
  LearningRateParams learning_rate{};
  RegimeParams regimes{};
};

/// With two integrators: the slow one's weight in the signal, L' / L, and its start, f0 * L / L'
/// (the same average as f). 0 and 0 without slow_leak. The engine's lanes use these too.
double slow_weight(const ControllerParams& p) noexcept;
double slow_start(const ControllerParams& p) noexcept;

class FrustrationController {
 public:
  /// Throws std::invalid_argument for invalid parameters, naming them (prediction_error,
  /// minimum, slow_leak and the integrator's, temperature's and classifier's own).
  explicit FrustrationController(const ControllerParams& params = {});

  /// Feeds one outcome A_o and, when prediction_error is set, the step's TD error delta;
  /// returns the new signal (the frustration level).
  double observe(double outcome, double td_error = 0.0) noexcept {
    const SignalParams& p = params_.signal;
    const double x = p.prediction_error != 0.0 ? outcome - p.prediction_error * td_error : outcome;
    double f = frustration_.update(x);
    if (f < p.minimum) frustration_.set_value(f = p.minimum);
    if (p.slow_leak) {
      double g = slow_.update(x);
      if (g < p.minimum) slow_.set_value(g = p.minimum);
      f = f - slow_weight_ * g;
    }
    signal_ = f;
    regimes_.update(f);
    return f;
  }
  /// Sets the signal directly (e.g. the reset at walking onset) and classifies it; with two
  /// integrators the slow one keeps its value and the fast one is set to f + (L'/L) g.
  void set_frustration(double f) noexcept {
    frustration_.set_value(params_.signal.slow_leak ? f + slow_weight_ * slow_.value() : f);
    signal_ = f;
    regimes_.update(f);
  }
  void reset() noexcept {
    frustration_.reset();
    slow_.reset();
    signal_ = frustration_.value() - slow_weight_ * slow_.value();
    regimes_.reset();
  }

  /// The signal sigma: f, or f - (L'/L) g with two integrators (the paper's f by default).
  [[nodiscard]] double frustration() const noexcept { return signal_; }
  /// The fast (the paper's) integrator f and the slow one g (0 without slow_leak).
  [[nodiscard]] double fast() const noexcept { return frustration_.value(); }
  [[nodiscard]] double slow() const noexcept { return slow_.value(); }
  /// Whether observe() uses its td_error argument (prediction_error != 0).
  [[nodiscard]] bool wants_td_error() const noexcept { return params_.signal.prediction_error != 0.0; }
  [[nodiscard]] double temperature() const noexcept { return temperature_.current(signal_); }
  [[nodiscard]] double learning_rate() const noexcept { return learning_rate_.current(signal_); }
  /// E_f of the signal (paper eq. 5) as the model uses it, a factor in [0, 1]: 0 for a negative
  /// signal (soc::error_factor is the raw 1 - exp(-f/k), negative there).
  [[nodiscard]] double error_factor() const noexcept;
  [[nodiscard]] Regime regime() const noexcept { return regimes_.regime(); }
  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }

  /// What observe() has accumulated: both integrators, the signal and the classifier. A controller
  /// of the same parameters that restore()s it continues exactly as this one would (a checkpoint,
  /// Python's pickle).
  struct State {
    double fast = 0.0;
    double slow = 0.0;
    double signal = 0.0;
    RegimeClassifier::State regimes{};
  };
  [[nodiscard]] State state() const noexcept {
    return {frustration_.value(), slow_.value(), signal_, regimes_.state()};
  }
  /// Throws std::invalid_argument for a non-finite value or an impossible classifier state.
  void restore(const State& s);

 private:
  ControllerParams params_;
  Frustration frustration_;
  Frustration slow_;           // the slow integrator (two integrators only; 0 otherwise)
  double slow_weight_ = 0.0;   // L' / L with two integrators, 0 otherwise
  double signal_ = 0.0;        // f, or f - (L'/L) g
  RegimeClassifier regimes_;
  TemperatureSource temperature_;
  LearningRate learning_rate_;
};

}  // namespace soc
