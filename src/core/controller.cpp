#include "soc/core/controller.hpp"

namespace soc {

namespace {
TemperatureParams forced_frustration(TemperatureParams p) {
  p.kind = TemperatureKind::kFrustration;
  return p;
}
}  // namespace

FrustrationController::FrustrationController(const ControllerParams& params)
    : params_(params),
      frustration_(params.frustration),
      regimes_(params.regimes),
      temperature_(forced_frustration(params.temperature)),
      learning_rate_(params.learning_rate) {
  params_.temperature.kind = TemperatureKind::kFrustration;
}

double FrustrationController::error_factor() const noexcept {
  return soc::error_factor(frustration_.value(), params_.learning_rate.k);
}

}  // namespace soc
