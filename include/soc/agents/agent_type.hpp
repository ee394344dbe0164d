#pragma once
// What the catalogue (catalogue.hpp) knows of one agent type: a specialisation of
// soc::AgentType<Spec>, written beside the agent's own definition. There is no primary
// definition, so a spec without its descriptor is a compile error wherever it is used.
//
//   template <> struct AgentType<MySpec> {
//     static constexpr std::string_view name = "my-agent";              // type = "my-agent"
//     static constexpr std::array<AgentAlias, 0> aliases{};             // other names (Python)
//     static MySpec parse(ConfigSection table, const OutcomeEvents& events);
//     static std::unique_ptr<MyAgent> make(const MySpec& spec, int states, int actions);
//     static std::string_view main_key(const MySpec& spec);             // e.g. "c"
//     static double& main_value(MySpec& spec);                          // spec.c
//     static double work(const MySpec& spec);                           // backups per real step
//   };
//
// `parse` reads the agent's [agents.NAME] table (soc::ConfigSection: a wrong key, type or range
// is a ConfigError naming file:line and key) and returns a spec the agent's constructor accepts.
// `make` returns the concrete (final) class, so that a loop over one type's agent (the reference
// stepper, soc::run_maze_once) calls it without virtual dispatch. `main_key` and `main_value` are
// the parameter `soc compare --sweep` varies. `work` is the
// number of Q backups one real step costs (1, or 1 + planning for a model-based agent), for the
// work estimate that guards a run's size.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "soc/agents/agent.hpp"
#include "soc/agents/q_table.hpp"
#include "soc/core/error.hpp"
#include "soc/core/outcomes.hpp"
#include "soc/io/config.hpp"

namespace soc {

template <class Spec>
struct AgentType;

/// Another name for an agent type, with the one key it presets unless given: Python's
/// soc.make_agent("frustration") is the paper's type with temperature = "frustration".
struct AgentAlias {
  std::string_view name;
  std::string_view key;    ///< the key it presets
  std::string_view value;  ///< its value, as TOML
};

/// The keys every agent has, gamma, alpha and q_init, with the given defaults.
QParams read_q_params(ConfigSection& table, const QParams& defaults);

/// Builds the agent once, on a 1 x 1 table, so that every check of its constructor runs while the
/// configuration is read: its std::invalid_argument becomes a ConfigError at the table's `key`.
template <class Spec>
void check_spec(ConfigSection& table, const Spec& spec, std::string_view key = "type") {
  try {
    (void)AgentType<Spec>::make(spec, 1, 1);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(table.where(std::string(key)) + ": [" + table.dotted() + "]: " + e.what());
  }
}

}  // namespace soc
