#include "soc/core/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace soc {

namespace {
TemperatureParams forced_frustration(TemperatureParams p) {
  p.kind = TemperatureKind::kFrustration;
  return p;
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

const ControllerParams& checked(const ControllerParams& p) {
  const SignalParams& s = p.signal;
  if (!(s.prediction_error >= 0.0) || !std::isfinite(s.prediction_error)) {
    throw std::invalid_argument("prediction_error must be a finite number >= 0, got " + num(s.prediction_error));
  }
  if (std::isnan(s.minimum) || s.minimum == std::numeric_limits<double>::infinity()) {
    throw std::invalid_argument("minimum must be a number below infinity (or -infinity for none), got " +
                                num(s.minimum));
  }
  if (p.frustration.initial < s.minimum) {
    throw std::invalid_argument("initial (" + num(p.frustration.initial) + ") must be >= minimum (" +
                                num(s.minimum) + ")");
  }
  // The integrator's own parameters (the leak among them) are checked by Frustration, after this:
  // a slow_leak is compared with a valid leak only.
  const double leak = p.frustration.leak;
  if (s.slow_leak && std::isfinite(leak) && leak >= 0.0) {
    if (!(*s.slow_leak > 0.0 && *s.slow_leak < leak)) {
      throw std::invalid_argument("slow_leak must be above 0 and below leak (" + num(leak) + "), got " +
                                  num(*s.slow_leak));
    }
    // g0 = f0 L / L' must be a number the slow integrator can hold, and within the bound.
    const double g0 = slow_start(p);
    if (!std::isfinite(g0)) {
      throw std::invalid_argument("slow_leak: the slow integrator's start, initial * leak / slow_leak = " + num(g0) +
                                  ", is not finite");
    }
    if (g0 < s.minimum) {
      throw std::invalid_argument("slow_leak: the slow integrator's start, initial * leak / slow_leak = " + num(g0) +
                                  ", is below minimum (" + num(s.minimum) + ")");
    }
  }
  return p;
}

// The slow integrator: leak L', starting at slow_start. Without two integrators, a constant 0 that
// nothing feeds.
FrustrationParams slow_params(const ControllerParams& p) {
  FrustrationParams s = p.frustration;
  if (p.signal.slow_leak) s.leak = *p.signal.slow_leak;
  s.initial = slow_start(p);
  return s;
}
}  // namespace

double slow_weight(const ControllerParams& p) noexcept {
  return p.signal.slow_leak ? *p.signal.slow_leak / p.frustration.leak : 0.0;
}

double slow_start(const ControllerParams& p) noexcept {
  return p.signal.slow_leak ? p.frustration.initial * p.frustration.leak / *p.signal.slow_leak : 0.0;
}

FrustrationController::FrustrationController(const ControllerParams& params)
    : params_(checked(params)),
      frustration_(params.frustration),
      slow_(slow_params(params)),
      slow_weight_(slow_weight(params)),
      signal_(params.frustration.initial - slow_weight_ * slow_.value()),
      regimes_(params.regimes),
      temperature_(forced_frustration(params.temperature)),
      learning_rate_(params.learning_rate) {
  params_.temperature.kind = TemperatureKind::kFrustration;
}

double FrustrationController::error_factor() const noexcept {
  return std::clamp(soc::error_factor(signal_, params_.learning_rate.k), 0.0, 1.0);
}

void FrustrationController::restore(const State& s) {
  if (!std::isfinite(s.fast) || !std::isfinite(s.slow) || !std::isfinite(s.signal)) {
    throw std::invalid_argument("frustration state: the values must be finite");
  }
  regimes_.restore(s.regimes);
  frustration_.set_value(s.fast);
  slow_.set_value(s.slow);
  signal_ = s.signal;
}

}  // namespace soc
