#include "soc/agents/agent.hpp"

namespace soc {

QSoftmaxAgent::QSoftmaxAgent(const QSoftmaxSpec& spec, int states, int actions)
    : q_(states, actions, spec.q), temperature_(spec.temperature), outcomes_(spec.outcomes) {
  if (spec.controller) {
    controller_.emplace(*spec.controller);
    scale_learning_ = spec.controller->learning_rate.kind == LearningRateKind::kFrustration;
  }
  reset();
}

void QSoftmaxAgent::reset() {
  q_.reset();
  temperature_.reset();
  if (controller_) {
    controller_->reset();
    if (scale_learning_) q_.set_learning_rate_unchecked(controller_->learning_rate());
  }
}

double QSoftmaxAgent::frustration() const {
  return controller_ ? controller_->frustration() : Agent::frustration();
}

std::optional<Regime> QSoftmaxAgent::regime() const {
  if (controller_) return controller_->regime();
  return std::nullopt;
}

}  // namespace soc
