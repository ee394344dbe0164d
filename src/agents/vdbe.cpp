#include "soc/agents/vdbe.hpp"

#include <cmath>
#include <stdexcept>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

VdbeAgent::VdbeAgent(const VdbeSpec& spec, int states, int actions) : spec_(spec), q_(states, actions, spec.q) {
  require_finite_above("sigma", spec.sigma, 0.0);
  require_finite_above("tau", spec.tau, 0.0);
  require_in_range("epsilon0", spec.epsilon0, 0.0, 1.0);
  reset();
}

void VdbeAgent::reset() {
  q_.reset();
  epsilon_.assign(static_cast<std::size_t>(q_.states()), spec_.epsilon0);
}

int VdbeAgent::act(int state, Rng& rng) {
  if (rng.uniform() < epsilon_[static_cast<std::size_t>(state)]) {
    return static_cast<int>(softmax_sample(q_.row(state), spec_.tau, rng));
  }
  return greedy_action(q_.row(state), rng);
}

void VdbeAgent::observe(const Transition& t) {
  const double before = q_.value(t.state, t.action);
  const double after = q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
  // |alpha * delta| is the size of the value change the update made.
  const double x = std::exp(-std::fabs(after - before) / spec_.sigma);
  const double f = (1.0 - x) / (1.0 + x);
  const double delta = 1.0 / static_cast<double>(q_.actions());
  double& eps = epsilon_[static_cast<std::size_t>(t.state)];
  eps = delta * f + (1.0 - delta) * eps;
}

VdbeSpec AgentType<VdbeSpec>::parse(ConfigSection a, const OutcomeEvents& /*events*/) {
  VdbeSpec s;
  s.q = read_q_params(a, s.q);
  s.sigma = a.number("sigma", s.sigma, Range::above(0.0));
  s.tau = a.number("tau", s.tau, Range::above(0.0));
  s.epsilon0 = a.number("epsilon0", s.epsilon0, Range::closed(0.0, 1.0));
  check_spec(a, s);
  return s;
}

std::unique_ptr<VdbeAgent> AgentType<VdbeSpec>::make(const VdbeSpec& spec, int states, int actions) {
  return std::make_unique<VdbeAgent>(spec, states, actions);
}

std::string_view AgentType<VdbeSpec>::main_key(const VdbeSpec& /*spec*/) { return "sigma"; }
double& AgentType<VdbeSpec>::main_value(VdbeSpec& s) { return s.sigma; }
double AgentType<VdbeSpec>::work(const VdbeSpec& /*spec*/) { return 1.0; }

std::vector<double> VdbeAgent::state() const {
  std::vector<double> out;
  q_.save(out);
  out.insert(out.end(), epsilon_.begin(), epsilon_.end());
  return out;
}

void VdbeAgent::restore(std::span<const double> state) {
  VdbeAgent next = *this;
  StateReader in(state, "vdbe");
  next.q_.load(in);
  in.reals("epsilon(s)", next.epsilon_);
  for (double e : next.epsilon_) {
    if (!(e >= 0.0 && e <= 1.0)) throw std::invalid_argument("vdbe: a checkpoint's epsilon(s) must be in [0, 1]");
  }
  in.finish();
  *this = std::move(next);
}

}  // namespace soc
