#include <cmath>
#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/core/controller.hpp"
#include "soc/core/random.hpp"
#include "soc/core/softmax.hpp"
#include "soc/core/comparison.hpp"
#include "soc/core/stats.hpp"
#include "soc/core/temperature.hpp"
#include "soc/agents/catalogue.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {
// The regime thresholds through the reader of a configuration's [regimes] table: the same keys,
// types and ranges as in a config file.
// A default value of a Real argument.
Real real(double v) { return Real{py::float_(v)}; }

RegimeParams regimes_from(const py::dict& d) {
  return read_table("regimes", d, "Frustration(regimes)",
                    [](ConfigSection r) { return parse_regimes(r, RegimeParams{}); });
}

FrustrationController make_frustration(const Real& leak, const Real& dt, const std::string& scheme, const Real& initial,
                                       const Real& floor, const Real& scale, const Real& k, const py::dict& regimes,
                                       const Real& prediction_error, const std::optional<Real>& minimum,
                                       const std::optional<Real>& slow_leak) {
  ControllerParams p;
  p.frustration = {.leak = leak.get("Frustration: leak"),
                   .dt = dt.get("Frustration: dt"),
                   .initial = initial.get("Frustration: initial"),
                   .scheme = parse_scheme(scheme)};
  p.temperature = {.kind = TemperatureKind::kFrustration,
                   .floor = floor.get("Frustration: floor"),
                   .scale = scale.get("Frustration: scale")};
  p.learning_rate = {.kind = LearningRateKind::kFrustration, .alpha = 1.0, .k = k.get("Frustration: k")};
  p.regimes = regimes_from(regimes);
  p.signal.prediction_error = prediction_error.get("Frustration: prediction_error");
  if (minimum) p.signal.minimum = minimum->get("Frustration: minimum");
  if (slow_leak) p.signal.slow_leak = slow_leak->get("Frustration: slow_leak");
  return FrustrationController(p);
}

// Frustration's pickle: the constructor's arguments, then what it has integrated.
py::tuple frustration_state(const FrustrationController& c) {
  const ControllerParams& p = c.params();
  py::dict args;
  args["leak"] = p.frustration.leak;
  args["dt"] = p.frustration.dt;
  args["scheme"] = p.frustration.scheme == IntegrationScheme::kExact ? "exact" : "euler";
  args["initial"] = p.frustration.initial;
  args["floor"] = p.temperature.floor;
  args["scale"] = p.temperature.scale;
  args["k"] = p.learning_rate.k;
  py::dict regimes;
  regimes["optimal_low"] = p.regimes.optimal_low;
  regimes["frustrated_above"] = p.regimes.frustrated_above;
  regimes["helpless_above"] = p.regimes.helpless_above;
  regimes["helpless_after"] = p.regimes.helpless_after;
  regimes["elation_drop"] = p.regimes.elation_drop;
  regimes["elation_after"] = p.regimes.elation_after;
  regimes["elation_max"] = p.regimes.elation_max;
  args["regimes"] = regimes;
  args["prediction_error"] = p.signal.prediction_error;
  args["minimum"] = std::isinf(p.signal.minimum) ? py::object(py::none()) : py::object(py::float_(p.signal.minimum));
  args["slow_leak"] = p.signal.slow_leak ? py::object(py::float_(*p.signal.slow_leak)) : py::object(py::none());
  const FrustrationController::State st = c.state();
  const RegimeClassifier::State& r = st.regimes;
  return py::make_tuple(args, py::make_tuple(st.fast, st.slow, st.signal, static_cast<int>(r.regime), r.previous,
                                             r.has_previous, r.above_frustrated, r.above_helpless, r.in_elation));
}

FrustrationController frustration_from(const py::tuple& t) {
  if (t.size() != 2 || !py::isinstance<py::dict>(t[0]) || !py::isinstance<py::tuple>(t[1]) ||
      py::len(t[1]) != 9) {
    throw std::invalid_argument("Frustration: a pickled state is (arguments, nine state values)");
  }
  const auto a = t[0].cast<py::dict>();
  auto opt = [&](const char* key) {
    return a[key].is_none() ? std::optional<Real>{} : std::optional<Real>{Real{a[key]}};
  };
  auto num = [&](const char* key) { return Real{a[key]}; };
  FrustrationController c = make_frustration(num("leak"), num("dt"), a["scheme"].cast<std::string>(), num("initial"),
                                             num("floor"), num("scale"), num("k"), a["regimes"].cast<py::dict>(),
                                             num("prediction_error"), opt("minimum"), opt("slow_leak"));
  const auto v = t[1].cast<py::tuple>();
  FrustrationController::State st;
  st.fast = v[0].cast<double>();
  st.slow = v[1].cast<double>();
  st.signal = v[2].cast<double>();
  st.regimes = {static_cast<Regime>(v[3].cast<int>()), v[4].cast<double>(), v[5].cast<bool>(),
                v[6].cast<std::int64_t>(), v[7].cast<std::int64_t>(), v[8].cast<std::int64_t>()};
  c.restore(st);
  return c;
}

std::vector<double> values_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& q) {
  if (q.ndim() != 1) throw std::invalid_argument("q must be one-dimensional");
  return std::vector<double>(q.data(), q.data() + q.size());
}
}  // namespace

void init_core(py::module_& m) {
  py::class_<Rng>(m, "Rng", "An explicit random stream (PCG64). Every stochastic call takes one. It pickles and "
                            "copies: the copy goes on from the same place.")
      .def(py::init([](const Int& key) { return Rng(key.seed("Rng: key")); }), py::arg("key") = Int{py::int_(0)},
           "A stream from a 64-bit key.")
      .def_static(
          "stream",
          [](const Int& seed, const std::string& experiment, const std::string& agent, const Int& run) {
            return make_stream(seed.seed("Rng.stream: seed"), experiment, agent, run.seed("Rng.stream: run"));
          },
          py::arg("seed"), py::arg("experiment"), py::arg("agent"), py::arg("run"),
          "The PCG64 stream of run `run` of `agent` in `experiment` with root seed `seed`: the numbers the "
          "soc command draws for that run with run.engine = \"reference\" (the lockstep engine draws its "
          "own stream from the same key: xoshiro128++ in its float lanes, Philox in its double lanes).")
      .def("uniform", &Rng::uniform, "A uniform double in [0, 1) (53 random bits).")
      .def(
          "below",
          [](Rng& r, const Int& n_arg) {
            return r.below(n_arg.seed("below: n", 1));
          },
          py::arg("n"), "A uniform integer in [0, n); n >= 1.")
      .def("normal", &Rng::normal, "A standard normal deviate (Box-Muller).")
      // pickle, copy and deepcopy: the key and the words drawn since (Rng::state).
      .def(py::pickle([](const Rng& r) { return py::make_tuple(r.state()); },
                      [](const py::tuple& t) {
                        if (t.size() != 1 || !py::isinstance<py::str>(t[0])) {
                          throw std::invalid_argument("Rng: a pickled state is one string");
                        }
                        return Rng::from_state(t[0].cast<std::string>());
                      }));

  py::class_<FrustrationController>(
      m, "Frustration",
      "Frustration, a leaky integrator of outcomes (df/dt = -leak*f + A_o), with the softmax temperature "
      "max(floor, scale*f), the learning factor E_f = 1 - exp(-f/k) and the regime classifier of the paper's Fig. 3. "
      "Beyond the paper (docs/model.md 12): prediction_error=w feeds A_o - w * td_error, minimum bounds the "
      "integrator below, slow_leak adds a slow integrator g and the signal f - (slow_leak/leak) g. It pickles and "
      "copies with what it has integrated (a checkpoint).")
      .def(py::pickle(&frustration_state, &frustration_from))
      .def(py::init(&make_frustration),
           py::arg("leak") = real(1.0), py::arg("dt") = real(1.0), py::arg("scheme") = "exact",
           py::arg("initial") = real(0.0), py::arg("floor") = real(0.001), py::arg("scale") = real(1.0),
           py::arg("k") = real(2.0), py::arg("regimes") = py::dict(), py::arg("prediction_error") = real(0.0),
           py::arg("minimum") = py::none(), py::arg("slow_leak") = py::none(),
           "leak >= 0, dt > 0, scheme 'exact' or 'euler', floor > 0; regimes: a dict of the classifier's thresholds; "
           "prediction_error >= 0; minimum: None or a number <= initial; slow_leak: None or in (0, leak).")
      .def(
          "update",
          [](FrustrationController& c, const Real& outcome_arg, const Real& td_error_arg) {
            const double outcome = outcome_arg.get("update: outcome");
            const double td_error = td_error_arg.get("update: td_error");
            // The C++ step trusts its caller; from Python a NaN would be kept as "control".
            if (!std::isfinite(outcome)) throw std::invalid_argument("update: the outcome must be a finite number");
            if (!std::isfinite(td_error)) throw std::invalid_argument("update: td_error must be a finite number");
            return c.observe(outcome, td_error);
          },
          py::arg("outcome"), py::arg("td_error") = Real{py::float_(0.0)},
          "Integrates one outcome A_o (finite) and, with prediction_error set, the step's TD error (target - Q(s, a) "
          "before the backup); returns the new frustration signal.")
      .def_property_readonly("value", &FrustrationController::frustration,
                             "The frustration signal: f, or f - (slow_leak/leak) g with two integrators.")
      .def_property_readonly("fast", &FrustrationController::fast, "The (paper's) integrator f.")
      .def_property_readonly("slow", &FrustrationController::slow, "The slow integrator g (0 without slow_leak).")
      .def(
          "set_value", [](FrustrationController& c, const Real& f) { c.set_frustration(f.get("set_value: f")); },
          py::arg("f"),
           "Sets the signal directly (e.g. the reset at walking onset) and classifies it; with slow_leak the slow "
           "integrator keeps its value and the fast one is set to f + (slow_leak/leak) * slow.")
      .def("e_f", &FrustrationController::error_factor, "E_f = 1 - exp(-f/k) (the paper's eq. 5) as the model uses it, in [0, 1]: 0 for negative f.")
      .def_property_readonly("temperature", &FrustrationController::temperature,
                             "max(floor, scale * signal), the signal being value.")
      .def_property_readonly("learning_rate", &FrustrationController::learning_rate, "E_f clamped to [0, 1].")
      .def_property_readonly(
          "regime", [](const FrustrationController& c) { return std::string(to_string(c.regime())); },
          "'control', 'frustrated', 'helpless' or 'elation'.")
      .def("reset", &FrustrationController::reset, "Back to the initial level and regime.");

  py::class_<TemperatureSource>(m, "Temperature",
                                "A softmax temperature source: 'constant' (value), 'annealed' (max(floor, tau0 * "
                                "decay^t)) or 'frustration' (max(floor, scale * f)).")
      .def(py::init([](const std::string& kind, const Real& value, const Real& tau0, const Real& decay,
                       const Real& floor, const Real& scale) {
             return TemperatureSource({.kind = parse_temperature_kind(kind),
                                       .value = value.get("Temperature: value"),
                                       .tau0 = tau0.get("Temperature: tau0"),
                                       .decay = decay.get("Temperature: decay"),
                                       .floor = floor.get("Temperature: floor"),
                                       .scale = scale.get("Temperature: scale")});
           }),
           py::arg("kind") = "annealed", py::arg("value") = real(1.0), py::arg("tau0") = real(9.0),
           py::arg("decay") = real(0.9), py::arg("floor") = real(0.001), py::arg("scale") = real(1.0))
      .def(
          "current",
          [](const TemperatureSource& t, const Real& f) { return t.current(f.get("current: frustration")); },
          py::arg("frustration") = real(0.0), "The temperature for the next action.")
      .def("advance", &TemperatureSource::advance, "One step of the annealing clock.")
      .def("reset", &TemperatureSource::reset, "Back to t = 0.");

  m.def(
      "softmax_sample",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& q, const Real& temperature, Rng& rng) {
        const std::vector<double> v = values_of(q);
        return softmax_sample(v, temperature.get("softmax_sample: temperature"), rng);
      },
      py::arg("q"), py::arg("temperature"), py::arg("rng"),
      "Draws an index with probability exp(q/T)/sum exp(q/T), computed stably (one uniform draw).");
  m.def(
      "softmax_probabilities",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& q, const Real& temperature) {
        const std::vector<double> p =
            softmax_probabilities(values_of(q), temperature.get("softmax_probabilities: temperature"));
        return py::array_t<double>(static_cast<py::ssize_t>(p.size()), p.data());
      },
      py::arg("q"), py::arg("temperature"), "The softmax distribution, as a NumPy array.");
  m.def(
      "softmax_entropy",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& q, const Real& temperature) {
        return softmax_entropy(values_of(q), temperature.get("softmax_entropy: temperature"));
      },
      py::arg("q"), py::arg("temperature"), "Entropy (nats) of the softmax distribution.");
  m.def(
      "bootstrap_mean_ci",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& values, const Int& resamples_arg,
         const Real& level_arg, Rng& rng) {
        const std::vector<double> v = values_of(values);
        if (v.empty()) throw ConfigError("bootstrap_mean_ci: no values");
        const int resamples = resamples_arg.in_int("bootstrap_mean_ci: resamples", 1, 10'000'000);
        const double level = level_arg.get("bootstrap_mean_ci: level");
        if (!(level > 0.0 && level < 1.0)) throw ConfigError("bootstrap_mean_ci: level must be in (0, 1)");
        const Interval i = bootstrap_mean_ci(v, resamples, level, rng);
        return py::make_tuple(i.low, i.high);
      },
      py::arg("values"), py::arg("resamples") = Int{py::int_(1000)}, py::arg("level") = real(0.95), py::arg("rng"),
      "The percentile bootstrap interval (low, high) of the mean of `values` at `level`, from `resamples` "
      "resamples drawn with `rng`: the interval soc's tables give (run.bootstrap resamples, 1000 by default).");
  using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto better_of = [](const std::string& b) {
    if (b == "lower") return Better::kLower;
    if (b == "higher") return Better::kHigher;
    throw ConfigError("better must be 'lower' or 'higher', got '" + b + "'");
  };
  const auto checked = [](const Int& resamples, const Real& level, const char* who) {
    const int r = resamples.in_int(std::string(who) + ": resamples", 1, 10'000'000);
    const double l = level.get(std::string(who) + ": level");
    if (!(l > 0.0 && l < 1.0)) throw ConfigError(std::string(who) + ": level must be in (0, 1)");
    return std::pair{r, l};
  };
  const auto nonempty = [](const Values& v, const char* who) {
    std::vector<double> out = values_of(v);
    if (out.empty()) throw ConfigError(std::string(who) + ": no values");
    return out;
  };
  m.def(
      "interquartile_mean",
      [nonempty](const Values& values) { return interquartile_mean(nonempty(values, "interquartile_mean")); },
      py::arg("values"),
      "The mean of the middle half of `values` (floor(n/4) cut from each end: rliable's IQM, Agarwal et al. 2021).");
  m.def(
      "probability_of_improvement",
      [nonempty, better_of](const Values& x, const Values& y, const std::string& better) {
        return probability_of_improvement(nonempty(x, "probability_of_improvement"),
                                          nonempty(y, "probability_of_improvement"), better_of(better));
      },
      py::arg("x"), py::arg("y"), py::arg("better") = "lower",
      "The probability that a run of x improves on a run of y: over every pair, 1 where x's is better ('lower' "
      "or 'higher' values), 1/2 where they tie (the Mann-Whitney U over n m; Agarwal et al. 2021).");
  m.def(
      "mean_difference",
      [nonempty, checked](const Values& x, const Values& y, Rng& rng, const Flag& paired, const Int& resamples,
                          const Real& level) {
        const auto [r, l] = checked(resamples, level, "mean_difference");
        const std::vector<double> a = nonempty(x, "mean_difference"), b = nonempty(y, "mean_difference");
        if (paired.get("mean_difference: paired") && a.size() != b.size()) {
          throw ConfigError("mean_difference: paired samples need the same size");
        }
        const Estimate e = paired.get("mean_difference: paired") ? paired_mean_difference(a, b, r, l, rng)
                                                                 : mean_difference(a, b, r, l, rng);
        return py::make_tuple(e.value, e.interval.low, e.interval.high);
      },
      py::arg("x"), py::arg("y"), py::arg("rng"), py::arg("paired") = Flag{py::bool_(false)},
      py::arg("resamples") = Int{py::int_(1000)}, py::arg("level") = real(0.95),
      "(mean(x) - mean(y), low, high): the difference with its percentile bootstrap interval, each group "
      "resampled on its own, or with paired=True (the same mazes or seeds) the differences x_i - y_i resampled.");
  m.def(
      "error_factor",
      [](const Real& f, const Real& k) { return error_factor(f.get("error_factor: f"), k.get("error_factor: k")); },
      py::arg("f"), py::arg("k") = real(2.0), "E_f = 1 - exp(-f/k) (the paper's eq. 5), raw: negative for negative f (Frustration.e_f() is the factor the model uses, in [0, 1]).");
}

}  // namespace soc::python
