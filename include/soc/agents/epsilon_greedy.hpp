#pragma once
// Epsilon-greedy Q-learning (Sutton & Barto 2018, 2.2): a uniformly random action with
// probability epsilon, else the greedy one (ties broken uniformly, soc::greedy_action); the
// one-step Q backup of q_table.hpp. Config: [agents.NAME] type = "epsilon-greedy", epsilon.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "soc/agents/agent.hpp"
#include "soc/agents/agent_type.hpp"
#include "soc/agents/q_table.hpp"

namespace soc {

struct EpsilonGreedySpec {
  QParams q{};
  double epsilon = 0.1;  ///< in [0, 1]
};

class EpsilonGreedyAgent final : public Agent {
 public:
  EpsilonGreedyAgent(const EpsilonGreedySpec& spec, int states, int actions);
  void reset() override { q_.reset(); }
  [[nodiscard]] std::vector<double> state() const override;
  void restore(std::span<const double> state) override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override { q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated); }
  [[nodiscard]] double temperature() const override { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  QTable q_;
  double epsilon_;
};

template <>
struct AgentType<EpsilonGreedySpec> {
  static constexpr std::string_view name = "epsilon-greedy";
  static constexpr std::array<AgentAlias, 0> aliases{};
  static EpsilonGreedySpec parse(ConfigSection table, const OutcomeEvents& events);
  static std::unique_ptr<EpsilonGreedyAgent> make(const EpsilonGreedySpec& spec, int states, int actions);
  static std::string_view main_key(const EpsilonGreedySpec& spec);
  static double& main_value(EpsilonGreedySpec& spec);
  static double work(const EpsilonGreedySpec& spec);
};

}  // namespace soc
