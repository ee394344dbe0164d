#pragma once
// Meta-learned inverse temperature (Schweighofer & Doya 2003, "Meta-learning in reinforcement
// learning", Neural Networks 16): softmax at beta = exp(b + s), s a perturbation held for `hold`
// steps, b moved by mu (r_mid - r_long) s, so that a perturbation that lifted the mid-term reward
// average above the long-term one is kept. The deterministic reading (perturb = false, Python's
// "meta-simple"): beta = beta_scale * exp(r_mid - r_long). Running averages r_mid <- r_mid +
// (r - r_mid) / tau_mid, and likewise r_long. Config: type = "meta", perturb, beta0, tau_mid,
// tau_long, mu, noise, hold, beta_scale, beta_min, beta_max.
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

struct MetaSpec {
  QParams q{};
  bool perturb = true;      ///< false: the deterministic beta = beta_scale * exp(r_mid - r_long)
  double beta0 = 10.0;      ///< initial inverse temperature, b starts at log(beta0); > 0
  double tau_mid = 100.0;   ///< steps, >= 1
  double tau_long = 1000.0; ///< steps, > tau_mid
  double mu = 0.1;          ///< meta learning rate, >= 0
  double noise = 0.5;       ///< standard deviation of the perturbation s, >= 0
  int hold = 100;           ///< steps a perturbation is held, >= 1
  double beta_scale = 1.0;  ///< deterministic variant: beta = beta_scale * exp(r_mid - r_long); > 0
  double beta_min = 1e-3;   ///< inverse temperature clamped to [beta_min, beta_max]
  double beta_max = 1e3;
};

class MetaAgent final : public Agent {
 public:
  MetaAgent(const MetaSpec& spec, int states, int actions);
  void reset() override;
  [[nodiscard]] std::vector<double> state() const override;
  void restore(std::span<const double> state) override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  [[nodiscard]] double temperature() const override { return 1.0 / beta(); }
  [[nodiscard]] double beta() const noexcept;
  [[nodiscard]] double r_mid() const noexcept { return r_mid_; }
  [[nodiscard]] double r_long() const noexcept { return r_long_; }
  [[nodiscard]] double b() const noexcept { return b_; }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  MetaSpec spec_;
  QTable q_;
  double r_mid_ = 0.0;
  double r_long_ = 0.0;
  double b_ = 0.0;
  double s_ = 0.0;       // the current perturbation
  int held_ = 0;         // steps the perturbation has been held
  bool draw_ = true;     // a new perturbation is due at the next act()
};

template <>
struct AgentType<MetaSpec> {
  static constexpr std::string_view name = "meta";
  static constexpr std::array<AgentAlias, 1> aliases{{"meta-simple", "perturb", "false"}};
  static MetaSpec parse(ConfigSection table, const OutcomeEvents& events);
  static std::unique_ptr<MetaAgent> make(const MetaSpec& spec, int states, int actions);
  static std::string_view main_key(const MetaSpec& spec);
  static double& main_value(MetaSpec& spec);
  static double work(const MetaSpec& spec);
};

}  // namespace soc
