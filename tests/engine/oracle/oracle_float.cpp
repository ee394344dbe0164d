// The float lanes' oracle (docs/model.md 6.3): one run of an agent type with a float kernel
// (q-softmax with every temperature and signal variant, epsilon-greedy, VDBE-Softmax) written from
// the equations in binary32, one scalar step after another, with the scalar xoshiro128++ stream
// (xoshiro.hpp) and exp_scalar_f32, the definitions the engine's vector streams and exponential
// are tested against (xoshiro_test.cpp, exp_float_test.cpp); the rest is not the engine's code.
// The float lanes' contract
// that it follows: every constant of a spec is its double value rounded to float once (the
// integrator's keep and gain computed in double, as the double lanes compute them), and every
// operation of the definitions is a float operation in the definitions' order.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <stdexcept>
#include <variant>
#include <vector>

#include "soc/core/controller.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/xoshiro.hpp"
#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

// soc::RegimeClassifier::update's statements on a float signal, the thresholds rounded to float.
class RegimesF {
 public:
  explicit RegimesF(const RegimeParams& p)
      : optimal_low_(static_cast<float>(p.optimal_low)),
        frustrated_above_(static_cast<float>(p.frustrated_above)),
        helpless_above_(static_cast<float>(p.helpless_above)),
        elation_drop_(static_cast<float>(p.elation_drop)),
        helpless_after_(p.helpless_after),
        elation_after_(p.elation_after),
        elation_max_(p.elation_max) {}
  Regime update(float f) {
    const bool sudden_fall = has_previous_ && previous_ - f >= elation_drop_;
    const bool long_spell = above_frustrated_ >= elation_after_;
    above_frustrated_ = f > frustrated_above_ ? above_frustrated_ + 1 : 0;
    above_helpless_ = f > helpless_above_ ? above_helpless_ + 1 : 0;
    previous_ = f;
    has_previous_ = true;
    if (sudden_fall && long_spell && f < optimal_low_) {
      in_elation_ = 0;
      return regime_ = Regime::kElation;
    }
    if (regime_ == Regime::kElation) {
      ++in_elation_;
      if (f < optimal_low_ && in_elation_ < elation_max_) return regime_;
    }
    regime_ = above_helpless_ >= helpless_after_ ? Regime::kHelpless
              : above_frustrated_ > 0            ? Regime::kFrustrated
                                                 : Regime::kControl;
    return regime_;
  }

 private:
  float optimal_low_, frustrated_above_, helpless_above_, elation_drop_;
  std::int64_t helpless_after_, elation_after_, elation_max_;
  float previous_ = 0.0f;
  bool has_previous_ = false;
  std::int64_t above_frustrated_ = 0, above_helpless_ = 0, in_elation_ = 0;
  Regime regime_ = Regime::kControl;
};

// One agent of the three types, in float.
class FloatAgent {
 public:
  FloatAgent(const AgentSpec& spec, int states) {
    if (const auto* e = std::get_if<EpsilonGreedySpec>(&spec)) {
      kind_ = Kind::kEpsilon;
      q_ = e->q;
      epsilon_ = static_cast<float>(e->epsilon);
    } else if (const auto* v = std::get_if<VdbeSpec>(&spec)) {
      kind_ = Kind::kVdbe;
      q_ = v->q;
      tau_ = static_cast<float>(v->tau);
      sigma_ = static_cast<float>(v->sigma);
      table_.assign(static_cast<std::size_t>(states), static_cast<float>(v->epsilon0));
    } else if (const auto* s = std::get_if<QSoftmaxSpec>(&spec)) {
      q_ = s->q;
      softmax(*s);
    } else {
      throw std::invalid_argument("no float oracle for agent type " + std::string(agent_type(spec)));
    }
    alpha_ = static_cast<float>(q_.alpha);
    if (kind_ == Kind::kFrustration && scaled_) alpha_ = rate(sigma());
  }

  [[nodiscard]] const QParams& q() const { return q_; }
  [[nodiscard]] float alpha() const { return alpha_; }
  [[nodiscard]] bool records() const { return kind_ == Kind::kFrustration; }

  int act(const float* q, int state, Xoshiro128pp& rng) {
    switch (kind_) {
      case Kind::kEpsilon:
        return rng.uniform() < epsilon_ ? static_cast<int>(rng.below(4)) : greedy_draw(q, rng);
      case Kind::kVdbe:
        return rng.uniform() < table_[static_cast<std::size_t>(state)] ? softmax_draw(q, tau_, rng)
                                                                       : greedy_draw(q, rng);
      case Kind::kConstant:
        return softmax_draw(q, tau_, rng);
      case Kind::kAnnealed:
        return softmax_draw(q, std::max(floor_, level_), rng);
      case Kind::kFrustration:
        return softmax_draw(q, std::min(std::max(floor_, scale_ * sigma()), std::numeric_limits<float>::max()), rng);
    }
    return 0;
  }

  // After the backup of Q(s, a): before and after it, and its target.
  void learn(int state, MazeEvent event, float target, float before, float after) {
    if (kind_ == Kind::kVdbe) {
      const float x = exp_scalar_f32(-std::fabs(after - before) / sigma_);
      float& eps = table_[static_cast<std::size_t>(state)];
      eps = 0.25f * ((1.0f - x) / (1.0f + x)) + 0.75f * eps;
      return;
    }
    if (kind_ == Kind::kAnnealed) {
      if (level_ > floor_) level_ *= decay_;
      return;
    }
    if (kind_ != Kind::kFrustration) return;
    float x = outcome_[static_cast<std::size_t>(event)];
    if (surprise_ != 0.0f) x = x - surprise_ * (target - before);
    f_ = keep_ * f_ + gain_ * x;
    if (clamp_ && f_ < minimum_) f_ = minimum_;
    if (two_) {
      g_ = keep_slow_ * g_ + gain_slow_ * x;
      if (clamp_ && g_ < minimum_) g_ = minimum_;
    }
    const float s = sigma();
    ++in_regime_[static_cast<std::size_t>(regimes_->update(s))];
    if (scaled_) alpha_ = rate(s);
    // The epoch's sum, compensated (Kahan).
    const float y = s - f_low_;
    const float t = f_sum_ + y;
    f_low_ = (t - f_sum_) - y;
    f_sum_ = t;
  }

  void start_epoch() {
    if (kind_ == Kind::kAnnealed && per_epoch_) level_ = tau0_;
    f_sum_ = f_low_ = 0.0f;
    in_regime_ = {};
  }
  [[nodiscard]] double epoch_mean(int steps) const { return static_cast<double>(f_sum_) / steps; }
  [[nodiscard]] Regime epoch_regime() const {
    return static_cast<Regime>(std::max_element(in_regime_.begin(), in_regime_.end()) - in_regime_.begin());
  }

 private:
  enum class Kind { kEpsilon, kVdbe, kConstant, kAnnealed, kFrustration };

  void softmax(const QSoftmaxSpec& s) {
    if (s.controller) {
      kind_ = Kind::kFrustration;
      const ControllerParams& p = *s.controller;
      const FrustrationParams& fp = p.frustration;
      // keep and gain as the double lanes compute them, rounded to float.
      auto constants = [&](double l, float& k, float& g) {
        if (fp.scheme == IntegrationScheme::kExact) {
          k = static_cast<float>(exp_scalar(-l * fp.dt));
          g = static_cast<float>(l == 0.0 ? fp.dt : -expm1_scalar(-l * fp.dt) / l);
        } else {
          k = static_cast<float>(1.0 - l * fp.dt);
          g = static_cast<float>(fp.dt);
        }
      };
      constants(fp.leak, keep_, gain_);
      for (std::size_t e = 0; e < 3; ++e) outcome_[e] = static_cast<float>(s.outcomes[e]);
      surprise_ = static_cast<float>(p.signal.prediction_error);
      clamp_ = p.signal.minimum > -std::numeric_limits<double>::infinity();
      minimum_ = static_cast<float>(p.signal.minimum);
      two_ = p.signal.slow_leak.has_value();
      f_ = static_cast<float>(fp.initial);
      if (two_) {
        constants(*p.signal.slow_leak, keep_slow_, gain_slow_);
        g_ = static_cast<float>(fp.initial * fp.leak / *p.signal.slow_leak);
        weight_ = static_cast<float>(*p.signal.slow_leak / fp.leak);
      }
      floor_ = static_cast<float>(p.temperature.floor);
      scale_ = static_cast<float>(p.temperature.scale);
      scaled_ = p.learning_rate.kind == LearningRateKind::kFrustration;
      alpha0_ = static_cast<float>(p.learning_rate.alpha);
      k_ = static_cast<float>(p.learning_rate.k);
      regimes_.emplace(p.regimes);
    } else if (s.temperature.kind == TemperatureKind::kAnnealed) {
      kind_ = Kind::kAnnealed;
      floor_ = static_cast<float>(s.temperature.floor);
      decay_ = static_cast<float>(s.temperature.decay);
      tau0_ = level_ = static_cast<float>(s.temperature.tau0);
      per_epoch_ = s.temperature.per_epoch;
    } else if (s.temperature.kind == TemperatureKind::kConstant) {
      kind_ = Kind::kConstant;
      tau_ = static_cast<float>(s.temperature.value);
    } else {  // a frustration temperature without a controller: f = 0 for good, in double
      kind_ = Kind::kConstant;
      tau_ = static_cast<float>(std::min(std::max(s.temperature.floor, s.temperature.scale * 0.0),
                                         std::numeric_limits<double>::max()));
    }
  }
  [[nodiscard]] float sigma() const { return two_ ? f_ - weight_ * g_ : f_; }
  [[nodiscard]] float rate(float level) const {
    const float ef = 1.0f - exp_scalar_f32(-level / k_);
    return alpha0_ * (ef < 0.0f ? 0.0f : 1.0f < ef ? 1.0f : ef);
  }

  Kind kind_ = Kind::kConstant;
  QParams q_;
  float alpha_ = 1.0f;
  float epsilon_ = 0.0f, tau_ = 1.0f, sigma_ = 1.0f;
  std::vector<float> table_;  // VDBE's epsilon(s)
  float floor_ = 0.0f, decay_ = 1.0f, tau0_ = 0.0f, level_ = 0.0f;
  bool per_epoch_ = false;
  float keep_ = 1.0f, gain_ = 1.0f, keep_slow_ = 1.0f, gain_slow_ = 1.0f, weight_ = 0.0f;
  std::array<float, 3> outcome_{};
  float surprise_ = 0.0f, minimum_ = 0.0f;
  bool clamp_ = false, two_ = false, scaled_ = false;
  float f_ = 0.0f, g_ = 0.0f, scale_ = 1.0f, alpha0_ = 1.0f, k_ = 2.0f;
  std::optional<RegimesF> regimes_;
  float f_sum_ = 0.0f, f_low_ = 0.0f;
  std::array<int, 4> in_regime_{};
};

// One run's stream, agent, rewards and Q table, and its step: from `at` in layout m, the choice,
// the move, the backup and the agent's updates; the event, and `at` moved.
struct FloatRun {
  FloatRun(const MazeSchedule& schedule, const MazeRewards& rewards, const AgentSpec& spec, std::uint64_t key)
      : rng(key),
        agent(spec, schedule.layouts.front().cells()),
        reward{static_cast<float>(rewards.move), static_cast<float>(rewards.bump), static_cast<float>(rewards.goal)},
        Q(static_cast<std::size_t>(schedule.layouts.front().cells()) * 4, static_cast<float>(agent.q().initial)) {}

  MazeEvent step(const MazeLayout& m, Cell& at) {
    const auto gamma = static_cast<float>(agent.q().gamma);
    const int s = m.index(at);
    const int a = agent.act(&Q[static_cast<std::size_t>(s) * 4], s, rng);
    const Cell to = m.target(at, static_cast<MazeAction>(a));
    const MazeEvent event = to == m.goal() ? MazeEvent::kGoal : to == at ? MazeEvent::kBump : MazeEvent::kMove;
    const float r = reward[static_cast<std::size_t>(event)];
    const float target = event == MazeEvent::kGoal ? r : r + gamma * max4(&Q[static_cast<std::size_t>(m.index(to)) * 4]);
    float& qa = Q[static_cast<std::size_t>(s) * 4 + static_cast<std::size_t>(a)];
    const float before = qa;
    qa = qa + agent.alpha() * (target - qa);
    agent.learn(s, event, target, before, qa);
    at = to;
    return event;
  }

  Xoshiro128pp rng;
  FloatAgent agent;
  std::array<float, 3> reward;
  std::vector<float> Q;
};

}  // namespace

MazeRun float_oracle_run(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                         const AgentSpec& spec, std::uint64_t key) {
  FloatRun run(schedule, rewards, spec, key);
  FloatAgent& agent = run.agent;
  MazeRun out;
  out.steps.resize(static_cast<std::size_t>(epochs));
  if (agent.records()) {
    out.frustration_mean.resize(out.steps.size());
    out.regime.resize(out.steps.size());
  }
  for (int e = 1; e <= epochs; ++e) {
    const MazeLayout& m = schedule.layouts[schedule.layout_at(e)];
    Cell at = m.start();
    int steps = 0;
    bool reached = false;
    agent.start_epoch();
    while (true) {
      const MazeEvent event = run.step(m, at);
      ++steps;
      if (event == MazeEvent::kGoal) {
        reached = true;
        break;
      }
      if (steps >= cap) break;
    }
    const auto ei = static_cast<std::size_t>(e - 1);
    out.steps[ei] = reached ? steps : cap + 1;
    if (agent.records()) {
      out.frustration_mean[ei] = agent.epoch_mean(steps);
      out.regime[ei] = agent.epoch_regime();
    }
  }
  return out;
}

MazeRun float_oracle_run_continuing(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t total,
                                    const AgentSpec& spec, std::uint64_t key) {
  FloatRun run(schedule, rewards, spec, key);
  FloatAgent& agent = run.agent;
  auto layout_after = [&](std::int64_t t) -> const MazeLayout& {
    std::size_t i = 0;
    while (i < schedule.switch_after_steps.size() && t >= schedule.switch_after_steps[i]) ++i;
    return schedule.layouts[i];
  };
  MazeRun out;
  std::int64_t t = 0;
  while (t < total) {
    Cell at = layout_after(t).start();
    int steps = 0;
    bool reached = false;
    agent.start_epoch();
    while (t < total) {
      const MazeEvent event = run.step(layout_after(t), at);  // a switch can fall inside
      ++steps;
      ++t;
      if (event == MazeEvent::kGoal) {
        reached = true;
        break;
      }
    }
    if (!reached) break;  // the run ended inside the epoch
    out.steps.push_back(steps);
    if (agent.records()) {
      out.frustration_mean.push_back(agent.epoch_mean(steps));
      out.regime.push_back(agent.epoch_regime());
    }
  }
  return out;
}

}  // namespace soc::engine::test
