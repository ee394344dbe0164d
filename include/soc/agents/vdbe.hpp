#pragma once
// VDBE-Softmax (Tokic & Palm 2011, KI 2011, LNCS 7006): a per-state epsilon(s) from the value
// differences of its updates; when exploring, a softmax action at temperature tau, else the greedy
// one. After the backup with TD error delta, x = exp(-|alpha delta| / sigma), f = (1 - x) / (1 + x),
// epsilon(s) <- f / |A| + (1 - 1/|A|) epsilon(s). Config: type = "vdbe", sigma, tau, epsilon0.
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

struct VdbeSpec {
  QParams q{};
  double sigma = 1.0;    ///< inverse sensitivity, > 0
  double tau = 1.0;      ///< softmax temperature of exploratory actions, > 0
  double epsilon0 = 1.0; ///< initial epsilon(s), in [0, 1]
};

class VdbeAgent final : public Agent {
 public:
  VdbeAgent(const VdbeSpec& spec, int states, int actions);
  void reset() override;
  [[nodiscard]] std::vector<double> state() const override;
  void restore(std::span<const double> state) override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  [[nodiscard]] double temperature() const override { return spec_.tau; }
  [[nodiscard]] double epsilon(int state) const { return epsilon_[static_cast<std::size_t>(state)]; }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  VdbeSpec spec_;
  QTable q_;
  std::vector<double> epsilon_;
};

template <>
struct AgentType<VdbeSpec> {
  static constexpr std::string_view name = "vdbe";
  static constexpr std::array<AgentAlias, 0> aliases{};
  static VdbeSpec parse(ConfigSection table, const OutcomeEvents& events);
  static std::unique_ptr<VdbeAgent> make(const VdbeSpec& spec, int states, int actions);
  static std::string_view main_key(const VdbeSpec& spec);
  static double& main_value(VdbeSpec& spec);
  static double work(const VdbeSpec& spec);
};

}  // namespace soc
