// The oracle of the paper's agents (q_softmax.hpp; the lane kernel's definition is in
// q_softmax-inl.hpp): softmax at an annealed, constant or frustration-set temperature; for the
// frustration agent the integrator(s), the signal's variants, soc::RegimeClassifier and the
// frustration-scaled learning rate.
#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <variant>

#include "soc/core/controller.hpp"
#include "soc/engine/exp.hpp"
#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

class QSoftmaxOracle final : public OracleAgent {
 public:
  explicit QSoftmaxOracle(const QSoftmaxSpec& spec)
      : spec_(spec),
        ctl_(spec.controller.has_value()),
        regimes_(ctl_ ? spec.controller->regimes : RegimeParams{}),
        signal_(ctl_ ? spec.controller->signal : SignalParams{}) {
    annealed_ = spec.temperature.tau0;
    alpha_ = spec.q.alpha;
    if (!ctl_) return;
    const ControllerParams& p = *spec.controller;
    const FrustrationParams& fp = p.frustration;
    auto constants = [&](double l, double& k, double& gn) {
      if (fp.scheme == IntegrationScheme::kExact) {
        k = exp_scalar(-l * fp.dt);
        gn = l == 0.0 ? fp.dt : -expm1_scalar(-l * fp.dt) / l;
      } else {
        k = 1.0 - l * fp.dt;
        gn = fp.dt;
      }
    };
    f_ = fp.initial;
    constants(fp.leak, keep_, gain_);
    two_ = signal_.slow_leak.has_value();
    if (two_) {
      constants(*signal_.slow_leak, keep_slow_, gain_slow_);
      g_ = fp.initial * fp.leak / *signal_.slow_leak;
      weight_ = *signal_.slow_leak / fp.leak;  // L' / L
    }
    sigma_ = two_ ? f_ - weight_ * g_ : f_;
    scaled_ = p.learning_rate.kind == LearningRateKind::kFrustration;
    if (scaled_) alpha_ = rate(sigma_);
  }

  int act(const double* q, int /*state*/, PhiloxStream& rng) override {
    double tau;
    if (ctl_) {
      const TemperatureParams& t = spec_.controller->temperature;
      tau = std::min(std::max(t.floor, t.scale * sigma_), std::numeric_limits<double>::max());
    } else if (spec_.temperature.kind == TemperatureKind::kAnnealed) {
      tau = std::max(spec_.temperature.floor, annealed_);
    } else if (spec_.temperature.kind == TemperatureKind::kConstant) {
      tau = spec_.temperature.value;
    } else {  // a frustration temperature without a controller: f = 0 for good
      tau = std::min(std::max(spec_.temperature.floor, spec_.temperature.scale * 0.0),
                     std::numeric_limits<double>::max());
    }
    return softmax_draw(q, tau, rng);
  }

  void learn(const OracleStep& s) override {
    if (!ctl_) {
      if (spec_.temperature.kind == TemperatureKind::kAnnealed && annealed_ > spec_.temperature.floor) {
        annealed_ *= spec_.temperature.decay;
      }
      return;
    }
    // x = A_o - w * delta, delta = target - Q(s, a) before the backup; each integrator clamped
    // at the minimum; the signal f or f - (L'/L) g.
    const double x =
        spec_.outcomes[static_cast<std::size_t>(s.event)] - signal_.prediction_error * (s.target - s.before);
    auto clamped = [&](double v) { return v < signal_.minimum ? signal_.minimum : v; };
    f_ = clamped(keep_ * f_ + gain_ * x);
    if (two_) g_ = clamped(keep_slow_ * g_ + gain_slow_ * x);
    sigma_ = two_ ? f_ - weight_ * g_ : f_;
    ++in_regime_[static_cast<std::size_t>(regimes_.update(sigma_))];
    if (scaled_) alpha_ = rate(sigma_);
    f_sum_ += sigma_;
  }

  [[nodiscard]] double alpha() const override { return alpha_; }

  void start_epoch() override {
    if (spec_.temperature.kind == TemperatureKind::kAnnealed && spec_.temperature.per_epoch) {
      annealed_ = spec_.temperature.tau0;
    }
    f_sum_ = 0.0;
    in_regime_ = {};
  }

  [[nodiscard]] bool records_frustration() const override { return ctl_; }
  [[nodiscard]] double epoch_mean(int steps) const override { return f_sum_ / steps; }
  [[nodiscard]] Regime epoch_regime() const override {
    return static_cast<Regime>(std::max_element(in_regime_.begin(), in_regime_.end()) - in_regime_.begin());
  }

 private:
  double rate(double level) const {
    const LearningRateParams& lp = spec_.controller->learning_rate;
    return lp.alpha * std::clamp(1.0 - exp_scalar(-level / lp.k), 0.0, 1.0);
  }

  QSoftmaxSpec spec_;
  bool ctl_;
  RegimeClassifier regimes_;
  SignalParams signal_;
  double annealed_ = 0.0;  // T of the annealed temperature
  double alpha_ = 1.0;
  double f_ = 0.0, g_ = 0.0, sigma_ = 0.0;  // the integrators and the signal
  double keep_ = 1.0, gain_ = 1.0, keep_slow_ = 1.0, gain_slow_ = 1.0, weight_ = 0.0;
  bool two_ = false, scaled_ = false;
  double f_sum_ = 0.0;
  std::array<int, 4> in_regime_{};
};

const bool kRegistered = register_oracle(AgentType<QSoftmaxSpec>::name, [](const AgentSpec& s, int) {
  return std::unique_ptr<OracleAgent>(std::make_unique<QSoftmaxOracle>(std::get<QSoftmaxSpec>(s)));
});

}  // namespace
}  // namespace soc::engine::test
