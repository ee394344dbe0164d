#include "soc/agents/catalogue.hpp"

#include <type_traits>
#include <utility>

#include "soc/core/error.hpp"

namespace soc {

namespace {
template <class S>
using TypeOf = AgentType<std::decay_t<S>>;

// The spec read by the descriptor of type `type`, by its index in the catalogue.
template <std::size_t I = 0>
AgentSpec parse_as(std::size_t index, ConfigSection& table, const OutcomeEvents& events) {
  if constexpr (I < std::variant_size_v<AgentSpec>) {
    using S = std::variant_alternative_t<I, AgentSpec>;
    if (index == I) return AgentSpec{std::in_place_index<I>, AgentType<S>::parse(table, events)};
    return parse_as<I + 1>(index, table, events);
  } else {
    throw std::logic_error("parse_agent: type index out of range");
  }
}
}  // namespace

QParams read_q_params(ConfigSection& a, const QParams& d) {
  QParams q;
  q.gamma = a.number("gamma", d.gamma, Range::closed(0.0, 1.0));
  q.alpha = a.number("alpha", d.alpha, Range::half_open(0.0, 1.0));
  q.initial = a.number("q_init", d.initial);
  return q;
}

std::unique_ptr<Agent> make_agent(const AgentSpec& spec, int states, int actions) {
  return std::visit([&](const auto& s) -> std::unique_ptr<Agent> { return TypeOf<decltype(s)>::make(s, states, actions); },
                    spec);
}

const std::vector<std::string>& agent_types() {
  static const std::vector<std::string> types = [] {
    std::vector<std::string> t;
    for_each_agent_type([&](auto type) { t.emplace_back(decltype(type)::name); });
    return t;
  }();
  return types;
}

std::string_view agent_type(const AgentSpec& spec) {
  return std::visit([](const auto& s) { return TypeOf<decltype(s)>::name; }, spec);
}

AgentSpec parse_agent(ConfigSection a, const OutcomeEvents& events) {
  // The catalogue's first type (the paper's) is the default.
  const auto& types = agent_types();
  const std::string type = a.string("type", types.front(), agent_types());
  const auto index = static_cast<std::size_t>(std::find(types.begin(), types.end(), type) - types.begin());
  return parse_as(index, a, events);
}

std::vector<NamedAgent> parse_agents(ConfigSection agents, const OutcomeEvents& events) {
  std::vector<NamedAgent> out;
  for (const std::string& name : agents.named_tables("agent", {"temperature", "type"})) {
    out.push_back({name, parse_agent(agents.section(name), events)});
  }
  if (out.empty()) throw ConfigError(agents.where("") + ": no agents: add at least one [agents.NAME] table");
  return out;
}

std::string_view main_parameter(const AgentSpec& spec) {
  return std::visit([](const auto& s) { return TypeOf<decltype(s)>::main_key(s); }, spec);
}

double main_value(const AgentSpec& spec) {
  AgentSpec copy = spec;
  return std::visit([](auto& s) { return TypeOf<decltype(s)>::main_value(s); }, copy);
}

AgentSpec with_main_value(const AgentSpec& spec, double value) {
  AgentSpec out = spec;
  std::visit([&](auto& s) { TypeOf<decltype(s)>::main_value(s) = value; }, out);
  (void)make_agent(out, 1, 1);  // the constructor's checks
  return out;
}

double work_per_step(const AgentSpec& spec) {
  return std::visit([](const auto& s) { return TypeOf<decltype(s)>::work(s); }, spec);
}

std::optional<AgentName> find_agent_name(std::string_view name) {
  std::optional<AgentName> found;
  for_each_agent_type([&](auto type) {
    using T = decltype(type);
    for (const AgentAlias& a : T::aliases) {
      if (!found && a.name == name) found = AgentName{T::name, a};
    }
    if (!found && T::name == name) found = AgentName{T::name, AgentAlias{T::name, "", ""}};
  });
  return found;
}

std::vector<std::string> agent_names() {
  std::vector<std::string> out;
  for_each_agent_type([&](auto type) {
    using T = decltype(type);
    for (const AgentAlias& a : T::aliases) out.emplace_back(a.name);
    out.emplace_back(T::name);
  });
  return out;
}

}  // namespace soc
