#include "soc/agents/dyna.hpp"

#include <cmath>
#include <stdexcept>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

DynaQPlusAgent::DynaQPlusAgent(const DynaSpec& spec, int states, int actions)
    : spec_(spec), q_(states, actions, spec.q), actions_(actions) {
  require_in_range("epsilon", spec.epsilon, 0.0, 1.0);
  if (spec.planning < 0) throw std::invalid_argument("planning must be >= 0");
  require_finite_at_least("kappa", spec.kappa, 0.0);
  reset();
}

void DynaQPlusAgent::reset() {
  q_.reset();
  model_.assign(static_cast<std::size_t>(q_.states() * actions_), Model{});
  visited_.assign(static_cast<std::size_t>(q_.states()), 0);
  visited_list_.clear();
  time_ = 0;
  rng_ = nullptr;
}

int DynaQPlusAgent::act(int state, Rng& rng) {
  rng_ = &rng;
  if (rng.uniform() < spec_.epsilon) return static_cast<int>(rng.below(static_cast<std::uint64_t>(actions_)));
  return greedy_action(q_.row(state), rng);
}

void DynaQPlusAgent::observe(const Transition& t) {
  ++time_;
  q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
  Model& m = model_[static_cast<std::size_t>(t.state * actions_ + t.action)];
  m = {t.reward, t.next_state, t.terminated, time_};
  if (!visited_[static_cast<std::size_t>(t.state)]) {
    visited_[static_cast<std::size_t>(t.state)] = 1;
    visited_list_.push_back(t.state);
  }
  if (rng_ != nullptr) plan(*rng_);
}

void DynaQPlusAgent::plan(Rng& rng) {
  if (visited_list_.empty()) return;
  for (int i = 0; i < spec_.planning; ++i) {
    const int s = visited_list_[rng.below(visited_list_.size())];
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(actions_)));
    const Model& m = model_[static_cast<std::size_t>(s * actions_ + a)];
    const double bonus = spec_.kappa * std::sqrt(static_cast<double>(time_ - m.last));
    if (m.next < 0) {
      q_.backup(s, a, bonus, s, false);  // untried: "stay, reward 0"
    } else {
      q_.backup(s, a, m.reward + bonus, m.next, m.terminal);
    }
  }
}

DynaSpec AgentType<DynaSpec>::parse(ConfigSection a, const OutcomeEvents& /*events*/) {
  DynaSpec s;
  s.q = read_q_params(a, s.q);
  s.epsilon = a.number("epsilon", s.epsilon, Range::closed(0.0, 1.0));
  s.planning = static_cast<int>(a.integer("planning", s.planning, 0, 100000));
  s.kappa = a.number("kappa", s.kappa, Range::at_least(0.0));
  check_spec(a, s);
  return s;
}

std::unique_ptr<DynaQPlusAgent> AgentType<DynaSpec>::make(const DynaSpec& spec, int states, int actions) {
  return std::make_unique<DynaQPlusAgent>(spec, states, actions);
}

std::string_view AgentType<DynaSpec>::main_key(const DynaSpec& /*spec*/) { return "kappa"; }
double& AgentType<DynaSpec>::main_value(DynaSpec& s) { return s.kappa; }
double AgentType<DynaSpec>::work(const DynaSpec& s) { return 1.0 + s.planning; }

}  // namespace soc
