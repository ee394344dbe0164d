#include "soc/agents/epsilon_greedy.hpp"

#include <cstdint>
#include <stdexcept>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

EpsilonGreedyAgent::EpsilonGreedyAgent(const EpsilonGreedySpec& spec, int states, int actions)
    : q_(states, actions, spec.q), epsilon_(spec.epsilon) {
  require_in_range("epsilon", spec.epsilon, 0.0, 1.0);
}

int EpsilonGreedyAgent::act(int state, Rng& rng) {
  if (rng.uniform() < epsilon_) return static_cast<int>(rng.below(static_cast<std::uint64_t>(q_.actions())));
  return greedy_action(q_.row(state), rng);
}

EpsilonGreedySpec AgentType<EpsilonGreedySpec>::parse(ConfigSection a, const OutcomeEvents& /*events*/) {
  EpsilonGreedySpec s;
  s.q = read_q_params(a, s.q);
  s.epsilon = a.number("epsilon", s.epsilon, Range::closed(0.0, 1.0));
  check_spec(a, s);
  return s;
}

std::unique_ptr<EpsilonGreedyAgent> AgentType<EpsilonGreedySpec>::make(const EpsilonGreedySpec& spec, int states, int actions) {
  return std::make_unique<EpsilonGreedyAgent>(spec, states, actions);
}

std::string_view AgentType<EpsilonGreedySpec>::main_key(const EpsilonGreedySpec& /*spec*/) { return "epsilon"; }
double& AgentType<EpsilonGreedySpec>::main_value(EpsilonGreedySpec& s) { return s.epsilon; }
double AgentType<EpsilonGreedySpec>::work(const EpsilonGreedySpec& /*spec*/) { return 1.0; }

std::vector<double> EpsilonGreedyAgent::state() const {
  std::vector<double> out;
  q_.save(out);
  return out;
}

void EpsilonGreedyAgent::restore(std::span<const double> state) {
  EpsilonGreedyAgent next = *this;
  StateReader in(state, "epsilon-greedy");
  next.q_.load(in);
  in.finish();
  *this = std::move(next);
}

}  // namespace soc
