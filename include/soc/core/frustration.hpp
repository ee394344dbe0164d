#pragma once
// Frustration: a leaky integrator of action outcomes (paper eq. 3).
//
//     df/dt = -L * f + A_o
//
// `f` is the frustration level, `L >= 0` the leak and `A_o` the outcome of the
// last action. The integrator is advanced once per event with a step `dt`:
//
//   scheme  | update                                              | note
//   --------+-----------------------------------------------------+-----------------------------
//   exact   | f <- f*exp(-L*dt) + (A_o/L)*(1 - exp(-L*dt))         | the ODE solved over dt with
//           | f <- f + A_o*dt                       (when L == 0)  | A_o held constant (default)
//   euler   | f <- f + dt*(-L*f + A_o)                             | forgets everything at L*dt=1
//
// Both schemes are linear, f <- keep*f + gain*A_o, so the constants are computed
// once and an update is a multiply-add.
//
// Parameters (all validated in the constructor; std::invalid_argument names the
// parameter and its valid range):
//   leak     L   >= 0, finite          (paper: 1)
//   dt           > 0, finite           (default 1)
//   initial  f0  finite                (default 0)
//   scheme       exact | euler
//
// E_f (paper eq. 5) is `error_factor(f, k) = 1 - exp(-f/k)` with k = 2 in the
// paper. It is 0 at f = 0, rises steeply and approaches 1 for large f; for
// negative f it is negative, so callers that use it as a learning rate clamp it
// (see LearningRate in temperature.hpp).
//
// Example:
//     soc::Frustration f({.leak = 1.0, .dt = 1.0});
//     f.update(-0.5);            // a bump
//     double tau = std::max(0.001, f.value());
#include <string>
#include <string_view>

namespace soc {

enum class IntegrationScheme { kExact, kEuler };

/// Parses "exact" or "euler"; throws std::invalid_argument otherwise.
IntegrationScheme parse_scheme(std::string_view name);
std::string_view to_string(IntegrationScheme scheme);

struct FrustrationParams {
  double leak = 1.0;     ///< L in df/dt = -L f + A_o, >= 0
  double dt = 1.0;       ///< integration step per event, > 0
  double initial = 0.0;  ///< f at construction and after reset()
  IntegrationScheme scheme = IntegrationScheme::kExact;
};

class Frustration {
 public:
  explicit Frustration(const FrustrationParams& params = {});

  /// Advances the integrator by one event with outcome `outcome` (A_o).
  double update(double outcome) noexcept {
    value_ = keep_ * value_ + gain_ * outcome;
    return value_;
  }
  /// Sets f directly (walking onset resets it, for example).
  void set_value(double f) noexcept { value_ = f; }
  void reset() noexcept { value_ = params_.initial; }

  [[nodiscard]] double value() const noexcept { return value_; }
  [[nodiscard]] const FrustrationParams& params() const noexcept { return params_; }
  /// The fixed point f* = A_o / L for a constant outcome (infinite when L == 0).
  [[nodiscard]] double steady_state(double outcome) const noexcept;

 private:
  FrustrationParams params_;
  double keep_ = 1.0;  // multiplier of f per update
  double gain_ = 1.0;  // multiplier of A_o per update
  double value_ = 0.0;
};

/// E_f = 1 - exp(-f/k) (paper eq. 5, k = 2). Throws std::invalid_argument for k <= 0.
double error_factor(double f, double k = 2.0);

}  // namespace soc
