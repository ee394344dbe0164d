#include "soc/core/temperature.hpp"

#include <cmath>
#include <stdexcept>

#include "soc/core/validate.hpp"

namespace soc {

TemperatureKind parse_temperature_kind(std::string_view name) {
  if (name == "constant") return TemperatureKind::kConstant;
  if (name == "annealed") return TemperatureKind::kAnnealed;
  if (name == "frustration") return TemperatureKind::kFrustration;
  throw std::invalid_argument("temperature must be \"constant\", \"annealed\" or \"frustration\", got \"" +
                              std::string(name) + "\"");
}

std::string_view to_string(TemperatureKind kind) {
  switch (kind) {
    case TemperatureKind::kConstant: return "constant";
    case TemperatureKind::kAnnealed: return "annealed";
    case TemperatureKind::kFrustration: return "frustration";
  }
  return "?";
}

TemperatureSource::TemperatureSource(const TemperatureParams& params) : params_(params) {
  switch (params.kind) {
    case TemperatureKind::kConstant: require_finite_above("temperature value", params.value, 0.0); break;
    case TemperatureKind::kAnnealed:
      require_finite_above("tau0", params.tau0, 0.0);
      require_in_half_open("decay", params.decay, 0.0, 1.0);
      require_finite_above("floor", params.floor, 0.0);
      break;
    case TemperatureKind::kFrustration:
      require_finite_above("floor", params.floor, 0.0);
      require_finite_at_least("scale", params.scale, 0.0);
      break;
  }
  annealed_ = params.tau0;
}

LearningRateKind parse_learning_rate_kind(std::string_view name) {
  if (name == "constant") return LearningRateKind::kConstant;
  if (name == "frustration") return LearningRateKind::kFrustration;
  throw std::invalid_argument("learning_rate must be \"constant\" or \"frustration\", got \"" +
                              std::string(name) + "\"");
}

std::string_view to_string(LearningRateKind kind) {
  return kind == LearningRateKind::kConstant ? "constant" : "frustration";
}

LearningRate::LearningRate(const LearningRateParams& params) : params_(params) {
  require_in_half_open("alpha", params.alpha, 0.0, 1.0);
  require_finite_above("k", params.k, 0.0);
}

double LearningRate::current(double frustration) const noexcept {
  if (params_.kind == LearningRateKind::kConstant) return params_.alpha;
  const double ef = -std::expm1(-frustration / params_.k);
  return params_.alpha * std::clamp(ef, 0.0, 1.0);
}

}  // namespace soc
