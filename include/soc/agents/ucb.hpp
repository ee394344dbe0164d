#pragma once
// Count-based exploration: Q-learning that acts greedily on the action value plus an upper
// confidence bonus, in the manner of UCB1 (Auer, Cesa-Bianchi & Fischer 2002) applied per state:
//
//   a = argmax_a  Q(s, a) + c * sqrt(ln N(s) / N(s, a))      (an untried action first)
//
// N(s) counts the agent's steps from s over the run, N(s, a) those that took a; ties, among them
// the untried actions, are broken uniformly with one draw (soc::greedy_action). It is the
// catalogue's worked example (docs/extending.md): a whole agent type is this header, its source,
// one line in catalogue.hpp's list and one in CMakeLists.txt. It runs on the one-step stepper.
// Config: type = "ucb", c (the bonus scale, soc compare's main parameter), gamma, alpha, q_init.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "soc/agents/agent.hpp"
#include "soc/agents/agent_type.hpp"
#include "soc/agents/q_table.hpp"

namespace soc {

struct UcbSpec {
  QParams q{};
  double c = 1.0;  ///< bonus scale, >= 0 (0: greedy on Q, trying each action of a state once first)
};

class UcbAgent final : public Agent {
 public:
  UcbAgent(const UcbSpec& spec, int states, int actions);
  void reset() override;
  [[nodiscard]] std::vector<double> state() const override;
  void restore(std::span<const double> state) override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  /// No softmax: NaN.
  [[nodiscard]] double temperature() const override { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }
  /// The score act() maximises: Q(s, a) plus the bonus, +infinity for an untried action.
  [[nodiscard]] double score(int state, int action) const;
  [[nodiscard]] std::int64_t visits(int state) const { return visits_[static_cast<std::size_t>(state)]; }
  [[nodiscard]] std::int64_t tries(int state, int action) const {
    return tries_[static_cast<std::size_t>(state) * static_cast<std::size_t>(q_.actions()) + static_cast<std::size_t>(action)];
  }

 private:
  UcbSpec spec_;
  QTable q_;
  std::vector<std::int64_t> visits_;  // N(s)
  std::vector<std::int64_t> tries_;   // N(s, a), [state * actions + action]
  std::vector<double> scores_;        // act()'s scratch row
};

template <>
struct AgentType<UcbSpec> {
  static constexpr std::string_view name = "ucb";
  static constexpr std::array<AgentAlias, 0> aliases{};
  static UcbSpec parse(ConfigSection table, const OutcomeEvents& events);
  static std::unique_ptr<UcbAgent> make(const UcbSpec& spec, int states, int actions);
  static std::string_view main_key(const UcbSpec& spec);
  static double& main_value(UcbSpec& spec);
  static double work(const UcbSpec& spec);
};

}  // namespace soc
