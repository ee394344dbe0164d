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
// Example, inside your own agent's step:
//     soc::FrustrationController ctl({.frustration = {.leak = 1.0}});
//     ...
//     ctl.observe(outcome);                     // A_o of the action just taken
//     policy.set_temperature(ctl.temperature());
//     learner.set_learning_rate(ctl.learning_rate());
//     if (ctl.regime() == soc::Regime::kHelpless) { /* choose an easier goal */ }
#include "soc/core/frustration.hpp"
#include "soc/core/regime.hpp"
#include "soc/core/temperature.hpp"

namespace soc {

struct ControllerParams {
  FrustrationParams frustration{};
  /// Temperature as a function of f; kind is forced to kFrustration.
  TemperatureParams temperature{.kind = TemperatureKind::kFrustration};
  LearningRateParams learning_rate{};
  RegimeParams regimes{};
};

class FrustrationController {
 public:
  explicit FrustrationController(const ControllerParams& params = {});

  /// Feeds one outcome A_o; returns the new frustration level.
  double observe(double outcome) noexcept {
    const double f = frustration_.update(outcome);
    regimes_.update(f);
    return f;
  }
  /// Sets the level directly (e.g. the reset at walking onset) and classifies it.
  void set_frustration(double f) noexcept {
    frustration_.set_value(f);
    regimes_.update(f);
  }
  void reset() noexcept {
    frustration_.reset();
    regimes_.reset();
  }

  [[nodiscard]] double frustration() const noexcept { return frustration_.value(); }
  [[nodiscard]] double temperature() const noexcept { return temperature_.current(frustration_.value()); }
  [[nodiscard]] double learning_rate() const noexcept { return learning_rate_.current(frustration_.value()); }
  [[nodiscard]] double error_factor() const noexcept;
  [[nodiscard]] Regime regime() const noexcept { return regimes_.regime(); }
  [[nodiscard]] const ControllerParams& params() const noexcept { return params_; }

 private:
  ControllerParams params_;
  Frustration frustration_;
  RegimeClassifier regimes_;
  TemperatureSource temperature_;
  LearningRate learning_rate_;
};

}  // namespace soc
