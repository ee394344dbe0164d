#pragma once
// Where the softmax temperature comes from (DESIGN 1.2), and the learning rate.
//
//   kind         | tau at the agent's step t (t counts actions over all epochs)
//   -------------+-----------------------------------------------------------------
//   constant     | tau = value
//   annealed     | tau_t = max(floor, tau0 * decay^t)      paper: tau0 9, decay 0.9,
//                |                                          floor ("infT") 0.001 or 0.05
//   frustration  | tau = max(floor, scale * f)             paper: scale 1 ("used directly")
//
// The floor must be > 0: outcomes can drive f negative (a bump is -0.5 in the
// maze) and a softmax needs a positive temperature. A non-positive floor, a
// non-positive tau0 or constant, a decay outside (0, 1] or a negative scale
// throws std::invalid_argument naming the parameter.
//
// The source is a value type with no virtual calls: the agent asks it for the
// current temperature on every step.
#include <algorithm>
#include <limits>
#include <string>
#include <string_view>

namespace soc {

enum class TemperatureKind { kConstant, kAnnealed, kFrustration };
TemperatureKind parse_temperature_kind(std::string_view name);
std::string_view to_string(TemperatureKind kind);

struct TemperatureParams {
  TemperatureKind kind = TemperatureKind::kConstant;
  double value = 1.0;   ///< constant: tau, > 0
  double tau0 = 9.0;    ///< annealed: tau at t = 0, > 0
  double decay = 0.9;   ///< annealed: factor per step, in (0, 1]
  double floor = 1e-3;  ///< annealed and frustration: lowest tau, > 0
  double scale = 1.0;   ///< frustration: tau = scale * f, >= 0
  /// annealed: the clock t restarts at 0 at every epoch ([agents.X] clock = "epochs"); by default
  /// it counts the run's actions over all epochs (clock = "steps"; docs/model.md 2.1).
  bool per_epoch = false;
};

class TemperatureSource {
 public:
  explicit TemperatureSource(const TemperatureParams& params = {});

  /// The temperature for the next action; `frustration` is used by kFrustration only.
  [[nodiscard]] double current(double frustration = 0.0) const noexcept {
    switch (params_.kind) {
      case TemperatureKind::kConstant: return params_.value;
      case TemperatureKind::kAnnealed: return std::max(params_.floor, annealed_);
      case TemperatureKind::kFrustration:
      default:
        // An overflowing scale * f means "choose uniformly": the largest finite temperature.
        return std::min(std::max(params_.floor, params_.scale * frustration), std::numeric_limits<double>::max());
    }
  }
  /// Advances the annealing clock by one action (a no-op for the other kinds).
  void advance() noexcept {
    if (params_.kind == TemperatureKind::kAnnealed && annealed_ > params_.floor) annealed_ *= params_.decay;
  }
  /// Back to t = 0.
  void reset() noexcept { annealed_ = params_.tau0; }
  /// The start of an epoch: back to t = 0 with the per-epoch clock, nothing otherwise.
  void start_epoch() noexcept {
    if (params_.per_epoch) reset();
  }
  [[nodiscard]] const TemperatureParams& params() const noexcept { return params_; }
  /// The annealing clock's T (tau0 * decay^t), for a checkpoint; set_clock() puts it back.
  [[nodiscard]] double clock() const noexcept { return annealed_; }
  void set_clock(double t) noexcept { annealed_ = t; }

 private:
  TemperatureParams params_;
  double annealed_ = 0.0;  // tau0 * decay^t until it falls below the floor
};

/// Learning rate of a value learner (paper eq. 2 with the proposal of the
/// "Elation and fine-tuning" section): constant alpha, or alpha0 * E_f(f) with
/// E_f = 1 - exp(-f/k), clamped to [0, 1] so a negative f does not unlearn.
enum class LearningRateKind { kConstant, kFrustration };
LearningRateKind parse_learning_rate_kind(std::string_view name);
std::string_view to_string(LearningRateKind kind);

struct LearningRateParams {
  LearningRateKind kind = LearningRateKind::kConstant;
  double alpha = 1.0;  ///< alpha (constant) or alpha0 (frustration), in (0, 1]
  double k = 2.0;      ///< frustration: E_f = 1 - exp(-f/k), > 0
};

class LearningRate {
 public:
  explicit LearningRate(const LearningRateParams& params = {});
  [[nodiscard]] double current(double frustration = 0.0) const noexcept;
  [[nodiscard]] const LearningRateParams& params() const noexcept { return params_; }

 private:
  LearningRateParams params_;
};

}  // namespace soc
