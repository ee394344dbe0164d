#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/core/random.hpp"
#include "soc/envs/maze.hpp"
#include "soc/envs/reaching_env.hpp"
#include "soc/agents/catalogue.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

/// A discrete space described by plain attributes (as gymnasium.spaces.Discrete).
struct Discrete {
  int n = 0;
};

/// The most steps of an epoch, as maze.cap of a configuration.
constexpr int kMaxCap = 1'000'000'000;

MazeLayout layout_of(const std::string& s) {
  // Maze text has line breaks; anything else is a file path.
  if (s.find('\n') != std::string::npos) return MazeLayout::parse(s, "<maze text>");
  return MazeLayout::load(s);
}

// An environment's outcome events as {name: A_o}, in event order.
py::dict outcome_dict(const OutcomeEvents& events) {
  py::dict out;
  for (std::size_t i = 0; i < events.names.size(); ++i) out[py::str(events.names[i])] = events.defaults[i];
  return out;
}

class PyMazeEnv {
 public:
  PyMazeEnv(const std::vector<std::string>& layouts, const std::vector<Int>& schedule, const Int& cap,
            const py::dict& rewards)
      : env_(make(layouts, schedule, cap, rewards)), rewards_(deep_copy(rewards)) {
    // What a pickle rebuilds it from: each layout's text (so that it does not depend on the folder it
    // is read in), the schedule, the cap and the rewards.
    for (const MazeLayout& l : env_.schedule().layouts) layouts_.push_back(l.to_text());
  }

  [[nodiscard]] py::tuple pickled() const {
    const MazeEnv::State st = env_.state();
    return py::make_tuple(layouts_, env_.schedule().switch_after, env_.cap(), rewards_,
                          py::make_tuple(st.epoch, st.steps, st.position));
  }
  static PyMazeEnv unpickled(const py::tuple& t) {
    if (t.size() != 5) throw std::invalid_argument("MazeEnv: a pickled state is (layouts, schedule, cap, rewards, state)");
    std::vector<Int> schedule;
    for (auto v : t[1].cast<py::list>()) schedule.push_back(Int{py::reinterpret_borrow<py::object>(v)});
    PyMazeEnv e(t[0].cast<std::vector<std::string>>(), schedule, Int{t[2]}, t[3].cast<py::dict>());
    const auto st = t[4].cast<py::tuple>();
    e.env_.restore({.epoch = Int{st[0]}.in_int("MazeEnv pickle: epoch", 0),
                    .steps = Int{st[1]}.in_int("MazeEnv pickle: steps", 0),
                    .position = Int{st[2]}.in_int("MazeEnv pickle: position", 0)});
    return e;
  }

  py::tuple reset(const std::optional<Int>& seed) {
    if (seed) static_cast<void>(seed->seed("MazeEnv.reset: seed"));
    const MazeReset r = env_.reset();
    py::dict info;
    info["epoch"] = r.epoch;
    info["layout"] = r.layout;
    return py::make_tuple(r.observation, info);
  }
  py::tuple step(const Int& action) {
    const MazeStep s = env_.step(action.in_int("MazeEnv.step: action", 0, env_.actions() - 1));
    py::dict info;
    info["event"] = std::string(to_string(s.event));
    info["steps"] = env_.steps();
    return py::make_tuple(s.observation, s.reward, s.terminated, s.truncated, info);
  }
  [[nodiscard]] Discrete observation_space() const { return {env_.states()}; }
  [[nodiscard]] Discrete action_space() const { return {env_.actions()}; }
  [[nodiscard]] const MazeEnv& env() const { return env_; }

 private:
  static MazeEnv make(const std::vector<std::string>& layouts, const std::vector<Int>& schedule, const Int& cap,
                      const py::dict& rewards) {
    MazeSchedule s;
    for (const auto& l : layouts) s.layouts.push_back(layout_of(l));
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      s.switch_after.push_back(schedule[i].in_int(fmt::format("MazeEnv: schedule[{}]", i), 1));
    }
    return MazeEnv(std::move(s), cap.in_int("MazeEnv: cap", 1, kMaxCap), rewards_of(rewards));
  }
  // The rewards through the reader of a configuration's [maze.rewards] table: the same keys, defaults
  // of MazeRewards, and the same limits on a number.
  static MazeRewards rewards_of(const py::dict& rewards) {
    return read_table("rewards", rewards, "MazeEnv(rewards)", [](ConfigSection table) {
      const MazeRewards defaults{};
      MazeRewards r;
      r.move = table.number("move", defaults.move);
      r.bump = table.number("bump", defaults.bump);
      r.goal = table.number("goal", defaults.goal);
      return r;
    });
  }
  MazeEnv env_;
  std::vector<std::string> layouts_;
  py::dict rewards_;
};

class PyReachingEnv {
 public:
  PyReachingEnv(const std::vector<double>& distances, const Int& repeats, const Flag& shuffled, const py::dict& body)
      : env_(make(distances, repeats.in_int("ReachingEnv: repeats", 1), shuffled.get("ReachingEnv: shuffled"), body)),
        body_(deep_copy(body)) {}
  // The stream lives here and the environment points to it: a copy re-points its own.
  PyReachingEnv(const PyReachingEnv& o) : env_(o.env_), rng_(o.rng_), body_(o.body_) { env_.restore(o.env_.state(), rng_); }
  PyReachingEnv& operator=(const PyReachingEnv&) = delete;

  [[nodiscard]] py::tuple pickled() const {
    const ReachingEnv::State st = env_.state();
    const ReachingEnvParams& p = env_.params();
    return py::make_tuple(p.distances, p.repeats, p.shuffled, body_, rng_.state(),
                          py::make_tuple(st.order, st.next, st.started));
  }
  static PyReachingEnv unpickled(const py::tuple& t) {
    if (t.size() != 6) {
      throw std::invalid_argument("ReachingEnv: a pickled state is (distances, repeats, shuffled, body, stream, state)");
    }
    PyReachingEnv e(t[0].cast<std::vector<double>>(), Int{t[1]}, Flag{t[2]}, t[3].cast<py::dict>());
    e.rng_ = Rng::from_state(t[4].cast<std::string>());
    const auto st = t[5].cast<py::tuple>();
    e.env_.restore({.order = st[0].cast<std::vector<int>>(), .next = Int{st[1]}.in_int("ReachingEnv pickle: next", 0),
                    .started = Flag{st[2]}.get("ReachingEnv pickle: started")},
                   e.rng_);
    return e;
  }

  py::tuple reset(const std::optional<Int>& seed) {
    if (seed) rng_ = make_stream(seed->seed("ReachingEnv.reset: seed"), "reaching-env", "", 0);
    const int obs = env_.reset(rng_);
    py::dict info;
    info["trial"] = 0;
    info["distance"] = env_.params().distances[static_cast<std::size_t>(obs)];
    return py::make_tuple(obs, info);
  }
  py::tuple step(const Int& action) {
    const ReachingStep s = env_.step(action.in_int("ReachingEnv.step: action", 0, env_.actions() - 1));
    py::dict info;
    info["success"] = s.success;
    info["distance"] = s.distance;
    info["trial"] = env_.trial();
    return py::make_tuple(s.observation, s.reward, s.terminated, s.truncated, info);
  }
  [[nodiscard]] Discrete observation_space() const { return {env_.observations()}; }
  [[nodiscard]] Discrete action_space() const { return {env_.actions()}; }
  [[nodiscard]] const ReachingEnv& env() const { return env_; }
  [[nodiscard]] bool reachable(const Int& observation) const {
    return env_.reachable(observation.in_int("ReachingEnv.reachable: observation", 0, env_.observations() - 1));
  }

 private:
  static ReachingEnv make(const std::vector<double>& distances, int repeats, bool shuffled, const py::dict& body) {
    ReachingEnvParams p;
    p.distances = distances;
    p.repeats = repeats;
    p.shuffled = shuffled;
    // The body through the reader of a configuration's [body] table: the keys, the defaults and the
    // limits of the reaching experiment's configuration.
    p.body = read_table("body", body, "ReachingEnv(body)", [](ConfigSection b) { return parse_body(b, BodyParams{}); });
    return ReachingEnv(p);
  }
  ReachingEnv env_;
  Rng rng_{0};
  py::dict body_;
};

}  // namespace

void init_envs(py::module_& m) {
  py::class_<Discrete>(m, "Discrete", "A discrete space of `n` elements, 0 .. n-1.")
      .def_readonly("n", &Discrete::n, "The number of elements.")
      .def("__repr__", [](const Discrete& d) { return "Discrete(" + std::to_string(d.n) + ")"; });

  py::class_<PyMazeEnv>(m, "MazeEnv",
                        "A grid maze that changes between epochs, in the Gymnasium convention. `layouts`: maze "
                        "files (or maze text: '#' wall, '.' free, 'S' start, 'G' goal); `schedule`: the epochs after "
                        "which the next layout takes over; `cap`: steps after which an epoch is truncated.")
      .def(py::pickle([](const PyMazeEnv& e) { return e.pickled(); }, &PyMazeEnv::unpickled))
      .def(py::init<const std::vector<std::string>&, const std::vector<Int>&, const Int&, const py::dict&>(),
           py::arg("layouts"), py::arg("schedule") = std::vector<Int>{}, py::arg("cap") = Int{py::int_(5000)},
           py::arg("rewards") = py::dict())
      .def("reset", &PyMazeEnv::reset, py::arg("seed") = py::none(),
           "Starts the next epoch: (observation, info). The maze is deterministic; `seed` is accepted and unused.")
      .def("step", &PyMazeEnv::step, py::arg("action"),
           "(observation, reward, terminated, truncated, info): terminated at the goal, truncated at the cap; "
           "info['event'] is 'move', 'bump' or 'goal'.")
      .def_property_readonly("observation_space", &PyMazeEnv::observation_space,
                             "Discrete(cells of the grid): the observation is the cell index, row * width + column.")
      .def_property_readonly("action_space", &PyMazeEnv::action_space,
                             "Discrete(4): 0 up, 1 right, 2 down, 3 left.")
      .def_property_readonly(
          "outcomes", [](const PyMazeEnv& e) { return outcome_dict(e.env().events()); },
          "The maze's outcome events and the paper's A_o of each, {'move': 0.1, 'bump': -0.5, 'goal': 10.0}: "
          "what an agent with frustration is fed for info['event'].")
      .def_property_readonly(
          "shortest_path", [](const PyMazeEnv& e) { return e.env().layout().shortest_path(); },
          "Moves on a shortest path of the current layout.")
      .def_property_readonly(
          "epoch", [](const PyMazeEnv& e) { return e.env().epoch(); }, "The current epoch (1 for the first).")
      .def_property_readonly(
          "position", [](const PyMazeEnv& e) { return e.env().position(); }, "The agent's cell, row * cols + col.")
      .def_property_readonly(
          "steps", [](const PyMazeEnv& e) { return e.env().steps(); }, "Steps taken in the current epoch.")
      .def_property_readonly(
          "cap", [](const PyMazeEnv& e) { return e.env().cap(); }, "Steps after which an epoch is truncated.")
      .def_property_readonly(
          "layout_text", [](const PyMazeEnv& e) { return e.env().layout().to_text(); },
          "The current layout as maze text ('#' wall, '.' free, 'S' start, 'G' goal).")
      .def_property_readonly(
          "layouts", [](const PyMazeEnv& e) { return e.env().schedule().layouts.size(); }, "The number of layouts.")
      .def(
          "layout_at",
          [](const PyMazeEnv& e, const Int& epoch) {
            return e.env().schedule().layout_at(epoch.in_int("MazeEnv.layout_at: epoch", 1));
          },
          py::arg("epoch"), "The index of the layout in force at `epoch` (from 1).");

  py::class_<PyReachingEnv>(m, "ReachingEnv",
                            "The reaching task: an episode is a session of trials with objects at `distances` (cm), "
                            "each `repeats` times; action 0 = do not reach, 1 = reach; reward 1 when the know-how "
                            "module says the reach succeeds. `body`: a dict of body dimensions (cm, degrees).")
      .def(py::pickle([](const PyReachingEnv& e) { return e.pickled(); }, &PyReachingEnv::unpickled))
      .def(py::init<const std::vector<double>&, const Int&, const Flag&, const py::dict&>(),
           py::arg("distances") = std::vector<double>{30, 37, 47, 60, 70}, py::arg("repeats") = Int{py::int_(6)},
           py::arg("shuffled") = Flag{py::bool_(true)}, py::arg("body") = py::dict())
      .def("reset", &PyReachingEnv::reset, py::arg("seed") = py::none(),
           "Starts a session: (observation, info). With a seed the trial order's stream restarts from it.")
      .def("step", &PyReachingEnv::step, py::arg("action"),
           "(observation, reward, terminated, truncated, info): terminated after the session's last trial.")
      .def_property_readonly("observation_space", &PyReachingEnv::observation_space,
                             "Discrete(distances): the observation is the index of the object's distance.")
      .def_property_readonly("action_space", &PyReachingEnv::action_space, "Discrete(2): 0 do not reach, 1 reach.")
      .def_property_readonly(
          "outcomes", [](const PyReachingEnv& e) { return outcome_dict(e.env().events()); },
          "The task's outcome events and the A_o of each in soc reaching, {'failure': 0.3, 'success': 0.0, "
          "'no_reach': 0.0}.")
      .def(
          "reachable", &PyReachingEnv::reachable, py::arg("observation"),
          "Whether the body reaches the distance of an observation.")
      .def_property_readonly(
          "trial", [](const PyReachingEnv& e) { return e.env().trial(); }, "Trials done in the session.")
      .def_property_readonly(
          "trials", [](const PyReachingEnv& e) { return e.env().trials(); }, "Trials in a session.")
      .def_property_readonly(
          "distances", [](const PyReachingEnv& e) { return e.env().params().distances; }, "The distances (cm).");
}

}  // namespace soc::python
