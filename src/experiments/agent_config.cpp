#include "soc/experiments/agent_config.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "soc/core/error.hpp"

namespace soc {

namespace {
constexpr double kMaxBodyCm = 1000.0;

QParams parse_q(ConfigSection a, const QParams& d) {
  QParams q;
  q.gamma = a.number("gamma", d.gamma, Range::closed(0.0, 1.0));
  q.alpha = a.number("alpha", d.alpha, Range::half_open(0.0, 1.0));
  q.initial = a.number("q_init", d.initial);
  return q;
}

template <class F>
auto checked(ConfigSection& a, F&& build) {
  try {
    return build();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(a.where("type") + ": [" + a.dotted() + "]: " + e.what());
  }
}
}  // namespace

BodyParams parse_body(ConfigSection b, const BodyParams& d) {
  BodyParams p;
  // Lengths in cm, at most 10 m: a reach search steps through the body's span.
  p.torso = b.number("torso", d.torso, Range::half_open(0.0, kMaxBodyCm));
  p.upper_arm = b.number("upper_arm", d.upper_arm, Range::half_open(0.0, kMaxBodyCm));
  p.forearm = b.number("forearm", d.forearm, Range::half_open(0.0, kMaxBodyCm));
  // Each limit pair: both in range, then the lower one not above the upper one (the error names both).
  auto limits = [&](const char* lo_key, double lo_default, const char* hi_key, double hi_default, Range range,
                    double& lo, double& hi) {
    lo = b.number(lo_key, lo_default, range);
    hi = b.number(hi_key, hi_default, range);
    if (lo > hi) {
      b.fail(b.has(lo_key) ? lo_key : hi_key,
             fmt::format("the lower limit {} = {} is above the upper limit {} = {}", b.name(lo_key), lo,
                         b.name(hi_key), hi));
    }
  };
  limits("lean_min", d.lean_min, "lean_max", d.lean_max, Range::closed(-90.0, 90.0), p.lean_min, p.lean_max);
  limits("shoulder_min", d.shoulder_min, "shoulder_max", d.shoulder_max, Range::closed(-180.0, 180.0),
         p.shoulder_min, p.shoulder_max);
  limits("elbow_min", d.elbow_min, "elbow_max", d.elbow_max, Range::closed(0.0, 180.0), p.elbow_min, p.elbow_max);
  p.object_height = b.number("object_height", d.object_height, Range::closed(-kMaxBodyCm, kMaxBodyCm));
  p.step = b.number("step", d.step, Range::closed(0.0, kMaxBodyCm));
  return p;
}
RegimeParams parse_regimes(ConfigSection r, const RegimeParams& d) {
  RegimeParams p;
  p.optimal_low = r.number("optimal_low", d.optimal_low);
  p.frustrated_above = r.number("frustrated_above", d.frustrated_above, Range::at_least(p.optimal_low));
  p.helpless_above = r.number("helpless_above", d.helpless_above, Range::at_least(p.frustrated_above));
  p.helpless_after = r.integer("helpless_after", d.helpless_after, 1, 1'000'000'000);
  p.elation_drop = r.number("elation_drop", d.elation_drop, Range::above(0.0));
  p.elation_after = r.integer("elation_after", d.elation_after, 1, 1'000'000'000);
  p.elation_max = r.integer("elation_max", d.elation_max, 1, 1'000'000'000);
  return p;
}

QSoftmaxSpec parse_q_softmax(ConfigSection a, const std::vector<std::string>& event_names,
                             const std::vector<double>& default_outcomes) {
  QSoftmaxSpec s;
  const std::string kind = a.string("temperature", "annealed", {"constant", "annealed", "frustration"});
  s.q = parse_q(a, QParams{});
  if (kind == "constant") {
    s.temperature.kind = TemperatureKind::kConstant;
    s.temperature.value = a.number("value", 1.0, Range::above(0.0));
  } else if (kind == "annealed") {
    s.temperature.kind = TemperatureKind::kAnnealed;
    s.temperature.tau0 = a.number("tau0", 9.0, Range::above(0.0));
    s.temperature.decay = a.number("decay", 0.9, Range::half_open(0.0, 1.0));
    s.temperature.per_epoch = a.string("clock", "steps", {"steps", "epochs"}) == "epochs";
    s.temperature.floor = a.number("floor", 0.001, Range::above(0.0));
  } else {
    ControllerParams c;
    c.temperature.floor = a.number("floor", 0.001, Range::above(0.0));
    c.temperature.scale = a.number("scale", 1.0, Range::at_least(0.0));
    c.frustration.leak = a.number("leak", 1.0, Range::at_least(0.0));
    c.frustration.dt = a.number("dt", 1.0, Range::above(0.0));
    c.frustration.initial = a.number("initial", 0.0);
    c.frustration.scheme = parse_scheme(a.string("scheme", "exact", {"exact", "euler"}));
    c.learning_rate.kind = parse_learning_rate_kind(a.string("learning_rate", "constant", {"constant", "frustration"}));
    c.learning_rate.alpha = s.q.alpha;
    if (c.learning_rate.kind == LearningRateKind::kFrustration) c.learning_rate.k = a.number("k", 2.0, Range::above(0.0));
    c.regimes = parse_regimes(a.section("regimes"), RegimeParams{});
    // The signal's variants (docs/model.md 12); absent, the paper's integrator.
    c.signal.prediction_error = a.number("prediction_error", 0.0, Range::at_least(0.0));
    if (const auto m = a.optional_number("minimum")) c.signal.minimum = *m;
    c.signal.slow_leak = a.optional_number("slow_leak", Range::above(0.0));
    ConfigSection out = a.section("outcomes");
    for (std::size_t i = 0; i < event_names.size(); ++i) s.outcomes[i] = out.number(event_names[i], default_outcomes[i]);
    s.controller = c;
  }
  try {
    // Construct once so that every cross-parameter check runs now, with the place named.
    QSoftmaxAgent probe(s, 1, 1);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(a.where("temperature") + ": [" + a.dotted() + "]: " + e.what());
  }
  return s;
}

const std::vector<std::string>& agent_types() {
  static const std::vector<std::string> types = {"q-softmax", "epsilon-greedy", "meta", "vdbe", "dyna-q+"};
  return types;
}


AgentSpec parse_agent(ConfigSection a, const std::vector<std::string>& event_names,
                      const std::vector<double>& default_outcomes) {
  const std::string type = a.string("type", "q-softmax", agent_types());
  if (type == "q-softmax") return parse_q_softmax(a, event_names, default_outcomes);
  if (type == "epsilon-greedy") {
    EpsilonGreedySpec s;
    s.q = parse_q(a, s.q);
    s.epsilon = a.number("epsilon", 0.1, Range::closed(0.0, 1.0));
    checked(a, [&] { return EpsilonGreedyAgent(s, 1, 1).q().states(); });
    return s;
  }
  if (type == "meta") {
    MetaSpec s;
    s.q = parse_q(a, s.q);
    s.perturb = a.boolean("perturb", true);
    if (s.perturb) {
      s.beta0 = a.number("beta0", s.beta0, Range::above(0.0));
      s.mu = a.number("mu", s.mu, Range::at_least(0.0));
      s.noise = a.number("noise", s.noise, Range::at_least(0.0));
      s.hold = static_cast<int>(a.integer("hold", s.hold, 1, 100000000));
    } else {
      s.beta_scale = a.number("beta_scale", s.beta_scale, Range::above(0.0));
    }
    s.tau_mid = a.number("tau_mid", s.tau_mid, Range::at_least(1.0));
    s.tau_long = a.number("tau_long", s.tau_long, Range::above(s.tau_mid));
    s.beta_min = a.number("beta_min", s.beta_min, Range::above(0.0));
    s.beta_max = a.number("beta_max", s.beta_max, Range::at_least(s.beta_min));
    checked(a, [&] { return MetaAgent(s, 1, 1).q().states(); });
    return s;
  }
  if (type == "vdbe") {
    VdbeSpec s;
    s.q = parse_q(a, s.q);
    s.sigma = a.number("sigma", s.sigma, Range::above(0.0));
    s.tau = a.number("tau", s.tau, Range::above(0.0));
    s.epsilon0 = a.number("epsilon0", s.epsilon0, Range::closed(0.0, 1.0));
    checked(a, [&] { return VdbeAgent(s, 1, 1).q().states(); });
    return s;
  }
  DynaSpec s;
  s.q = parse_q(a, s.q);
  s.epsilon = a.number("epsilon", s.epsilon, Range::closed(0.0, 1.0));
  s.planning = static_cast<int>(a.integer("planning", s.planning, 0, 100000));
  s.kappa = a.number("kappa", s.kappa, Range::at_least(0.0));
  checked(a, [&] { return DynaQPlusAgent(s, 1, 1).q().states(); });
  return s;
}

std::unique_ptr<Agent> make_agent(const AgentSpec& spec, int states, int actions) {
  return std::visit(
      [&](const auto& s) -> std::unique_ptr<Agent> {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, QSoftmaxSpec>) return std::make_unique<QSoftmaxAgent>(s, states, actions);
        if constexpr (std::is_same_v<S, EpsilonGreedySpec>) return std::make_unique<EpsilonGreedyAgent>(s, states, actions);
        if constexpr (std::is_same_v<S, MetaSpec>) return std::make_unique<MetaAgent>(s, states, actions);
        if constexpr (std::is_same_v<S, VdbeSpec>) return std::make_unique<VdbeAgent>(s, states, actions);
        if constexpr (std::is_same_v<S, DynaSpec>) return std::make_unique<DynaQPlusAgent>(s, states, actions);
      },
      spec);
}

std::vector<NamedAgent> parse_agents(ConfigSection agents, const std::vector<std::string>& event_names,
                                     const std::vector<double>& default_outcomes) {
  std::vector<NamedAgent> out;
  for (const std::string& name : agents.named_tables("agent", {"temperature", "type"})) {
    out.push_back({name, parse_agent(agents.section(name), event_names, default_outcomes)});
  }
  if (out.empty()) throw ConfigError(agents.where("") + ": no agents: add at least one [agents.NAME] table");
  return out;
}

}  // namespace soc
