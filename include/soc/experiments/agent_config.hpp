#pragma once
// Reads a Q-softmax agent from its configuration table, e.g.
//
//   [agents."annealed-0.05"]          [agents.frustration]
//   temperature = "annealed"          temperature = "frustration"
//   tau0 = 9.0                        floor = 0.001      # tau = max(floor, scale*f)
//   decay = 0.9                       scale = 1.0
//   floor = 0.05                      leak = 1.0         # L
//   gamma = 0.99                      dt = 1.0
//   alpha = 1.0                       scheme = "exact"
//                                     outcomes = { move = 0.1, bump = -0.5, goal = 10.0 }
//
// Keys common to all: type, gamma, alpha, q_init. constant: value. frustration also:
// initial, learning_rate ("constant" | "frustration"), k, a [regimes] table, and the signal's
// variants (soc::SignalParams, docs/model.md 12): prediction_error, minimum, slow_leak.
// A key that does not belong to the agent's type or temperature kind is an unknown key.
//
//   type = "epsilon-greedy": epsilon
//   type = "meta":           perturb, beta0, tau_mid, tau_long, mu, noise, hold,
//                            beta_scale, beta_min, beta_max (agents/comparison.hpp)
//   type = "vdbe":           sigma, tau, epsilon0
//   type = "dyna-q+":        epsilon, planning, kappa
#include <string>
#include <vector>

#include <memory>
#include <variant>

#include "soc/agents/agent.hpp"
#include "soc/agents/comparison.hpp"
#include "soc/envs/body.hpp"
#include "soc/io/config.hpp"

namespace soc {

/// Any agent soc can build, by type.
using AgentSpec = std::variant<QSoftmaxSpec, EpsilonGreedySpec, MetaSpec, VdbeSpec, DynaSpec>;

struct NamedAgent {
  std::string name;
  AgentSpec spec;
  /// The spec of a Q-softmax agent (the paper's agents); throws std::bad_variant_access otherwise.
  [[nodiscard]] const QSoftmaxSpec& q_softmax() const { return std::get<QSoftmaxSpec>(spec); }
};

/// Builds the agent a spec describes.
std::unique_ptr<Agent> make_agent(const AgentSpec& spec, int states, int actions);

/// The agent types, as written in `type = "..."`.
const std::vector<std::string>& agent_types();

/// `event_names[i]` is the outcome key of event index i (e.g. move, bump, goal);
/// `default_outcomes[i]` its default.
QSoftmaxSpec parse_q_softmax(ConfigSection agent, const std::vector<std::string>& event_names,
                             const std::vector<double>& default_outcomes);

/// Any agent: `type` (default "q-softmax") selects the parameters it reads.
AgentSpec parse_agent(ConfigSection agent, const std::vector<std::string>& event_names,
                      const std::vector<double>& default_outcomes);

/// Every table under [agents], in key order; at least one.
std::vector<NamedAgent> parse_agents(ConfigSection agents, const std::vector<std::string>& event_names,
                                     const std::vector<double>& default_outcomes);

RegimeParams parse_regimes(ConfigSection regimes, const RegimeParams& defaults);

/// A [body] table (cm, degrees; envs/body.hpp) with the given defaults.
BodyParams parse_body(ConfigSection body, const BodyParams& defaults);

}  // namespace soc
