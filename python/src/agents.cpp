#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "bindings.hpp"
#include "soc/agents/agent.hpp"
#include "soc/core/error.hpp"
#include "soc/envs/maze.hpp"
#include "soc/agents/catalogue.hpp"
#include "soc/io/config.hpp"
#include "soc/io/names.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

const std::vector<std::string>& maze_events() { return maze_outcome_events().names; }

int event_index(const py::handle& e) {
  if (!py::isinstance<py::str>(e)) {
    return Int{py::reinterpret_borrow<py::object>(e)}.in_int("observe: event", 0,
                                                             static_cast<int>(maze_events().size()) - 1);
  }
  const auto name = e.cast<std::string>();
  for (std::size_t i = 0; i < maze_events().size(); ++i) {
    if (maze_events()[i] == name) return static_cast<int>(i);
  }
  throw ConfigError("observe: event must be 'move', 'bump', 'goal' or an index, got '" + name + "'");
}

}  // namespace

std::unique_ptr<Agent> build_agent(const std::string& name, int states, int actions, const py::kwargs& params) {
  const std::optional<AgentName> known = find_agent_name(name);
  if (!known) {
    throw ConfigError(fmt::format("make_agent: unknown agent \"{}\"; known: {}", name, fmt::join(agent_names(), ", ")));
  }
  const std::string source = fmt::format("make_agent(\"{}\")", name);
  std::ostringstream toml;
  toml << "[agent]\ntype = \"" << known->type << "\"\n";
  // The alias's preset (e.g. temperature = "frustration"), unless the call sets that key.
  if (!known->alias.key.empty() && !params.contains(std::string(known->alias.key).c_str())) {
    toml << known->alias.key << " = " << known->alias.value << "\n";
  }
  for (auto item : params) {
    const std::string key = toml_key(item.first, "make_agent");
    toml << key << " = " << toml_value(item.second, "make_agent: parameter " + key) << "\n";
  }
  try {
    Config config = Config::from_string(toml.str(), source);
    const AgentSpec spec = parse_agent(config.root().section("agent"), maze_outcome_events());
    config.check_unknown();
    return make_agent(spec, states, actions);
  } catch (const ConfigError& e) {
    throw ConfigError(without_lines(e.what(), source));  // the lines of the text made here
  }
}

namespace {
// An agent whose states and actions are checked on every call from Python (the C++ step is
// unchecked) against the sizes of its Q table.
struct Checked {
  std::unique_ptr<Agent> agent;
  // make_agent's arguments, which a pickle keeps with the agent's checkpoint (Agent::state).
  std::string name;
  int states = 0;
  int actions = 0;
  py::dict params{};
  // The stream of the latest act(): a model-based agent keeps a pointer to it for its planning in observe(),
  // so it must outlive that call. One reference, replaced on every act (py::keep_alive would add
  // one per call and never let go).
  py::object rng{};
  [[nodiscard]] int state(const Int& s, const char* what) const { return s.in_int(what, 0, agent->q().states() - 1); }
  [[nodiscard]] int action(const Int& a) const { return a.in_int("action", 0, agent->q().actions() - 1); }
};
}  // namespace

namespace {
// make_agent's docstring, with the names the catalogue knows.
const std::string& make_agent_doc() {
  static const std::string doc = [] {
    std::string names;
    for (const std::string& n : agent_names()) names += (names.empty() ? "'" : ", '") + n + "'";
    return "An agent by name (" + names +
           ") with the parameters of its configuration table as keywords, validated as in a config file: an "
           "unknown or out-of-range parameter raises soc.ConfigError naming it.";
  }();
  return doc;
}
}  // namespace

void init_agents(py::module_& m) {
  py::class_<Checked>(m, "Agent",
                    "A tabular agent: act(state, rng) -> action; observe(state, action, reward, next_state, "
                    "terminated, event) after each step; reset() for a new run. It pickles and copies with "
                    "what it has learned (a checkpoint: its values, counts, model and controller), and the "
                    "copy continues exactly as the original would.")
      .def(py::pickle(
          [](const Checked& a) {
            const std::vector<double> state = a.agent->state();
            return py::make_tuple(a.name, a.states, a.actions, a.params,
                                  py::array_t<double>(static_cast<py::ssize_t>(state.size()), state.data()));
          },
          [](const py::tuple& t) {
            if (t.size() != 5 || !py::isinstance<py::str>(t[0]) || !py::isinstance<py::dict>(t[3])) {
              throw std::invalid_argument("Agent: a pickled state is (name, states, actions, parameters, checkpoint)");
            }
            const int states = Int{t[1]}.in_int("Agent pickle: states", 1);
            const int actions = Int{t[2]}.in_int("Agent pickle: actions", 1);
            const auto name = t[0].cast<std::string>();
            const auto params = t[3].cast<py::dict>();
            py::kwargs kwargs;
            for (auto item : params) kwargs[item.first] = item.second;
            Checked a{build_agent(name, states, actions, kwargs), name, states, actions, params, py::none()};
            const auto state = t[4].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
            a.agent->restore(std::span<const double>(state.data(), static_cast<std::size_t>(state.size())));
            return a;
          }))
      .def(
          "act",
          [](Checked& a, const Int& state_arg, Rng& rng) {
            const int state = a.state(state_arg, "state");
            // The Python object that owns `rng` (pybind11 finds the registered instance).
            a.rng = py::cast(&rng, py::return_value_policy::reference);
            return a.agent->act(state, rng);
          },
          py::arg("state"), py::arg("rng"),
          "The action for `state`, drawn with `rng` (which the agent keeps alive: a model-based agent plans with it).")
      .def(
          "observe",
          [](Checked& a, const Int& state_arg, const Int& action_arg, const Real& reward_arg, const Int& next_state_arg,
             const Flag& terminated_arg, const py::object& event) {
            const int state = a.state(state_arg, "state");
            const int next_state = a.state(next_state_arg, "next_state");
            const int action = a.action(action_arg);
            const double reward = reward_arg.get("observe: reward");
            if (!std::isfinite(reward)) throw ConfigError("observe: reward must be a finite number");
            const bool terminated = terminated_arg.get("observe: terminated");
            a.agent->observe({state, action, reward, next_state, terminated, event_index(event)});
          },
          py::arg("state"), py::arg("action"), py::arg("reward"), py::arg("next_state"), py::arg("terminated"),
          py::arg("event") = "move",
          "Learns from one transition; `event` ('move', 'bump', 'goal') selects the outcome fed to frustration.")
      .def(
          "reset",
          [](Checked& a) {
            a.agent->reset();
            a.rng = py::none();
          },
          "Forgets everything learned.")
      .def(
          "start_epoch", [](Checked& a) { a.agent->start_epoch(); },
          "The start of an episode: an annealed agent with clock = 'epochs' restarts its temperature at tau0 "
          "(soc maze calls it before every epoch; a no-op for the other agents).")
      .def_property_readonly(
          "temperature", [](const Checked& a) { return a.agent->temperature(); },
          "The temperature of the next action (NaN if none).")
      .def_property_readonly(
          "frustration", [](const Checked& a) { return a.agent->frustration(); },
          "The frustration level (NaN without frustration).")
      .def_property_readonly(
          "q",
          [](const Checked& a) {
            const QTable& q = a.agent->q();
            py::array_t<double> out({q.states(), q.actions()});
            auto view = out.mutable_unchecked<2>();
            for (int s = 0; s < q.states(); ++s) {
              const std::span<const double> row = q.row(s);
              for (int i = 0; i < q.actions(); ++i) view(s, i) = row[static_cast<std::size_t>(i)];
            }
            return out;
          },
          "A copy of the action values learned so far, a NumPy array of shape (states, actions).")
      .def_property_readonly(
          "regime",
          [](const Checked& a) -> py::object {
            const auto r = a.agent->regime();
            return r ? py::cast(std::string(to_string(*r))) : py::none();
          },
          "The regime of the frustration trace, or None.");

  m.def(
      "make_agent",
      [](const std::string& name, const Int& states_arg, const Int& actions_arg, const py::kwargs& params) {
        const int states = states_arg.in_int("make_agent: states", 1);
        const int actions = actions_arg.in_int("make_agent: actions", 1);
        return Checked{build_agent(name, states, actions, params), name, states, actions, deep_copy(params), py::none()};
      },
      py::arg("name"), py::arg("states"), py::arg("actions") = Int{py::int_(kMazeActions)},
      make_agent_doc().c_str());
}

}  // namespace soc::python
