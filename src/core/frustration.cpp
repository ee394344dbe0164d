#include "soc/core/frustration.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "soc/core/validate.hpp"

namespace soc {

IntegrationScheme parse_scheme(std::string_view name) {
  if (name == "exact") return IntegrationScheme::kExact;
  if (name == "euler") return IntegrationScheme::kEuler;
  throw std::invalid_argument("scheme must be \"exact\" or \"euler\", got \"" + std::string(name) +
                              "\"");
}

std::string_view to_string(IntegrationScheme scheme) {
  return scheme == IntegrationScheme::kExact ? "exact" : "euler";
}

Frustration::Frustration(const FrustrationParams& params) : params_(params) {
  require_finite_at_least("leak", params.leak, 0.0);
  require_finite_above("dt", params.dt, 0.0);
  require_finite("initial", params.initial);
  if (params.scheme == IntegrationScheme::kEuler && params.leak * params.dt > 2.0) {
    // f <- (1 - L dt) f + dt A_o: |1 - L dt| > 1 makes every step amplify f.
    throw std::invalid_argument(fmt::format("the euler scheme needs leak * dt <= 2 or it diverges; got leak * dt = {}",
                                            params.leak * params.dt));
  }
  const double l = params.leak;
  const double dt = params.dt;
  if (params.scheme == IntegrationScheme::kExact) {
    keep_ = std::exp(-l * dt);
    // (1 - exp(-L dt)) / L, which tends to dt as L -> 0; expm1 keeps it accurate for small L dt.
    gain_ = l == 0.0 ? dt : -std::expm1(-l * dt) / l;
  } else {
    keep_ = 1.0 - l * dt;
    gain_ = dt;
  }
  value_ = params.initial;
}

double Frustration::steady_state(double outcome) const noexcept {
  if (params_.leak == 0.0) {
    return outcome == 0.0 ? value_ : std::copysign(std::numeric_limits<double>::infinity(), outcome);
  }
  return outcome / params_.leak;
}

double error_factor(double f, double k) {
  require_finite_above("k", k, 0.0);
  return -std::expm1(-f / k);
}

}  // namespace soc
