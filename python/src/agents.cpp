#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "bindings.hpp"
#include "soc/agents/agent.hpp"
#include "soc/core/error.hpp"
#include "soc/envs/maze.hpp"
#include "soc/experiments/agent_config.hpp"
#include "soc/io/config.hpp"
#include "soc/io/names.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

// A keyword name as a TOML key: a bare key only, so that a name can never add TOML of its own.
std::string toml_key(const std::string& key) {
  const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!bare) throw ConfigError(fmt::format("make_agent: \"{}\" is not a parameter name", printable(key)));
  return key;
}

// A Python value as TOML (numbers, booleans, strings, and dicts of them as inline tables).
std::string toml_value(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return std::to_string(v.cast<long long>());
  if (py::isinstance<py::float_>(v)) return fmt::format("{}", v.cast<double>());
  if (py::isinstance<py::str>(v)) {
    std::string out = "\"";
    for (char c : v.cast<std::string>()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{ ";
    bool first = true;
    for (auto item : v.cast<py::dict>()) {
      if (!first) out += ", ";
      out += toml_key(item.first.cast<std::string>());
      out += " = ";
      out += toml_value(item.second, key);
      first = false;
    }
    return out + " }";
  }
  throw ConfigError(fmt::format("make_agent: parameter {}: expected a number, a bool, a string or a dict", key));
}

// The agent names make_agent knows, as (type, temperature) in the configuration.
std::pair<std::string, std::string> base_of(const std::string& name) {
  if (name == "frustration") return {"q-softmax", "frustration"};
  if (name == "annealed") return {"q-softmax", "annealed"};
  if (name == "constant") return {"q-softmax", "constant"};
  if (name == "meta-simple") return {"meta", ""};
  for (const std::string& t : agent_types()) {
    if (t == name && t != "q-softmax") return {t, ""};
  }
  throw ConfigError(fmt::format("make_agent: unknown agent \"{}\"; known: frustration, annealed, constant, "
                                "epsilon-greedy, meta, meta-simple, vdbe, dyna-q+",
                                name));
}

// The paper's outcome defaults for the maze (move, bump, goal), as in configs/maze.toml.
const std::vector<std::string>& maze_events() {
  static const std::vector<std::string> e = {"move", "bump", "goal"};
  return e;
}
const std::vector<double>& maze_outcomes() {
  static const std::vector<double> v = {0.1, -0.5, 10.0};
  return v;
}

int event_index(const py::handle& e) {
  if (py::isinstance<py::int_>(e)) {
    const int i = e.cast<int>();
    if (i < 0 || i >= static_cast<int>(maze_events().size())) {
      throw ConfigError(fmt::format("observe: event must be in [0, {}), got {}", maze_events().size(), i));
    }
    return i;
  }
  const auto name = e.cast<std::string>();
  for (std::size_t i = 0; i < maze_events().size(); ++i) {
    if (maze_events()[i] == name) return static_cast<int>(i);
  }
  throw ConfigError("observe: event must be 'move', 'bump', 'goal' or an index, got '" + name + "'");
}

}  // namespace

std::unique_ptr<Agent> build_agent(const std::string& name, int states, int actions, const py::kwargs& params) {
  const auto [type, temperature] = base_of(name);
  std::ostringstream toml;
  toml << "[agent]\ntype = \"" << type << "\"\n";
  if (!temperature.empty() && !params.contains("temperature")) toml << "temperature = \"" << temperature << "\"\n";
  if (name == "meta-simple" && !params.contains("perturb")) toml << "perturb = false\n";
  for (auto item : params) {
    const auto key = item.first.cast<std::string>();
    toml << toml_key(key) << " = " << toml_value(item.second, key) << "\n";
  }
  Config config = Config::from_string(toml.str(), fmt::format("make_agent(\"{}\")", name));
  const AgentSpec spec = parse_agent(config.root().section("agent"), maze_events(), maze_outcomes());
  config.check_unknown();
  return make_agent(spec, states, actions);
}

namespace {
// An agent whose states and actions are checked on every call from Python (the C++ step is
// unchecked) against the sizes of its Q table.
struct Checked {
  std::unique_ptr<Agent> agent;
  // The stream of the latest act(): Dyna-Q+ keeps a pointer to it for its planning in observe(),
  // so it must outlive that call. One reference, replaced on every act (py::keep_alive would add
  // one per call and never let go).
  py::object rng{};
  static void in_range(int value, int size, const char* what) {
    if (value < 0 || value >= size) throw ConfigError(fmt::format("{} must be in [0, {}), got {}", what, size, value));
  }
  void state(int s, const char* what) const { in_range(s, agent->q().states(), what); }
  void action(int a) const { in_range(a, agent->q().actions(), "action"); }
};
}  // namespace

void init_agents(py::module_& m) {
  py::class_<Checked>(m, "Agent",
                    "A tabular agent: act(state, rng) -> action; observe(state, action, reward, next_state, "
                    "terminated, event) after each step; reset() for a new run.")
      .def(
          "act",
          [](Checked& a, int state, Rng& rng) {
            a.state(state, "state");
            // The Python object that owns `rng` (pybind11 finds the registered instance).
            a.rng = py::cast(&rng, py::return_value_policy::reference);
            return a.agent->act(state, rng);
          },
          py::arg("state"), py::arg("rng"),
          "The action for `state`, drawn with `rng` (which the agent keeps alive: Dyna-Q+ plans with it).")
      .def(
          "observe",
          [](Checked& a, int state, int action, double reward, int next_state, bool terminated, const py::object& event) {
            a.state(state, "state");
            a.state(next_state, "next_state");
            a.action(action);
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
      [](const std::string& name, int states, int actions, const py::kwargs& params) {
        if (states < 1) throw ConfigError(fmt::format("make_agent: states must be >= 1, got {}", states));
        if (actions < 1) throw ConfigError(fmt::format("make_agent: actions must be >= 1, got {}", actions));
        return Checked{build_agent(name, states, actions, params), py::none()};
      },
      py::arg("name"), py::arg("states"), py::arg("actions") = kMazeActions,
      "An agent by name ('frustration', 'annealed', 'constant', 'epsilon-greedy', 'meta', 'meta-simple', 'vdbe', "
      "'dyna-q+') with the parameters of its configuration table as keywords, validated as in a config file: an "
      "unknown or out-of-range parameter raises soc.ConfigError naming it.");
}

}  // namespace soc::python
