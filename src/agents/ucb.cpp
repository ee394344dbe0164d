#include "soc/agents/ucb.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include <cmath>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

UcbAgent::UcbAgent(const UcbSpec& spec, int states, int actions) : spec_(spec), q_(states, actions, spec.q) {
  require_finite_at_least("c", spec.c, 0.0);
  reset();
}

void UcbAgent::reset() {
  q_.reset();
  visits_.assign(static_cast<std::size_t>(q_.states()), 0);
  tries_.assign(static_cast<std::size_t>(q_.states()) * static_cast<std::size_t>(q_.actions()), 0);
  scores_.assign(static_cast<std::size_t>(q_.actions()), 0.0);
}

double UcbAgent::score(int state, int action) const {
  const std::int64_t n = tries(state, action);
  if (n == 0) return std::numeric_limits<double>::infinity();
  const double visits = static_cast<double>(visits_[static_cast<std::size_t>(state)]);
  return q_.value(state, action) + spec_.c * std::sqrt(std::log(visits) / static_cast<double>(n));
}

int UcbAgent::act(int state, Rng& rng) {
  for (int a = 0; a < q_.actions(); ++a) scores_[static_cast<std::size_t>(a)] = score(state, a);
  return greedy_action(scores_, rng);
}

void UcbAgent::observe(const Transition& t) {
  ++visits_[static_cast<std::size_t>(t.state)];
  ++tries_[static_cast<std::size_t>(t.state) * static_cast<std::size_t>(q_.actions()) + static_cast<std::size_t>(t.action)];
  q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
}

UcbSpec AgentType<UcbSpec>::parse(ConfigSection a, const OutcomeEvents& /*events*/) {
  UcbSpec s;
  s.q = read_q_params(a, s.q);
  s.c = a.number("c", s.c, Range::at_least(0.0));
  check_spec(a, s);
  return s;
}

std::unique_ptr<UcbAgent> AgentType<UcbSpec>::make(const UcbSpec& spec, int states, int actions) {
  return std::make_unique<UcbAgent>(spec, states, actions);
}

std::string_view AgentType<UcbSpec>::main_key(const UcbSpec& /*spec*/) { return "c"; }
double& AgentType<UcbSpec>::main_value(UcbSpec& s) { return s.c; }
double AgentType<UcbSpec>::work(const UcbSpec& /*spec*/) { return 1.0; }

std::vector<double> UcbAgent::state() const {
  std::vector<double> out;
  q_.save(out);
  for (const std::int64_t n : visits_) out.push_back(static_cast<double>(n));
  for (const std::int64_t n : tries_) out.push_back(static_cast<double>(n));
  return out;
}

void UcbAgent::restore(std::span<const double> state) {
  UcbAgent next = *this;
  StateReader in(state, "ucb");
  next.q_.load(in);
  constexpr std::int64_t kMax = std::int64_t{1} << 53;
  for (std::int64_t& n : next.visits_) n = in.integer("N(s)", 0, kMax);
  for (std::int64_t& n : next.tries_) n = in.integer("N(s, a)", 0, kMax);
  in.finish();
  // Every observed step counts once in N(s) and once in N(s, a).
  const auto actions = static_cast<std::size_t>(q_.actions());
  for (std::size_t st = 0; st < next.visits_.size(); ++st) {
    std::int64_t sum = 0;
    for (std::size_t a = 0; a < actions; ++a) sum += next.tries_[st * actions + a];
    if (sum != next.visits_[st]) {
      throw std::invalid_argument(fmt::format("ucb: a checkpoint's N(s) = {} of state {} is not the sum of its N(s, a), {}",
                                              next.visits_[st], st, sum));
    }
  }
  *this = std::move(next);
}

}  // namespace soc
