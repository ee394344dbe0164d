#include "soc/agents/q_table.hpp"

#include <stdexcept>

#include "soc/agents/agent.hpp"

#include "soc/core/validate.hpp"

namespace soc {

QTable::QTable(int states, int actions, const QParams& params)
    : states_(states), actions_(static_cast<std::size_t>(actions)), params_(params), alpha_(params.alpha) {
  if (states < 1) throw std::invalid_argument("QTable needs at least one state");
  if (actions < 1) throw std::invalid_argument("QTable needs at least one action");
  require_in_range("gamma", params.gamma, 0.0, 1.0);
  require_in_half_open("alpha", params.alpha, 0.0, 1.0);
  require_finite("initial", params.initial);
  reset();
}

void QTable::set_learning_rate(double alpha) {
  require_in_half_open("alpha", alpha, 0.0, 1.0);
  alpha_ = alpha;
}

void QTable::save(std::vector<double>& out) const {
  out.insert(out.end(), values_.begin(), values_.end());
  out.push_back(alpha_);
}

void QTable::load(StateReader& in) {
  std::vector<double> values(values_.size());
  in.reals("Q", values);
  const double alpha = in.real("alpha");
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("a checkpoint's alpha must be in [0, 1]");
  values_ = std::move(values);
  alpha_ = alpha;
}

void QTable::reset() {
  values_.assign(static_cast<std::size_t>(states_) * actions_, params_.initial);
  alpha_ = params_.alpha;
}

}  // namespace soc
