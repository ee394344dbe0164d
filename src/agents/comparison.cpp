#include "soc/agents/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

int greedy_action(std::span<const double> q, Rng& rng) {
  double best = q[0];
  int ties = 1;
  for (std::size_t i = 1; i < q.size(); ++i) {
    if (q[i] > best) {
      best = q[i];
      ties = 1;
    } else if (q[i] == best) {
      ++ties;
    }
  }
  if (ties == 1) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q[i] == best) return static_cast<int>(i);
    }
  }
  auto pick = static_cast<int>(rng.below(static_cast<std::uint64_t>(ties)));
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] == best && pick-- == 0) return static_cast<int>(i);
  }
  return 0;
}

// --- epsilon-greedy ----------------------------------------------------------------------------

EpsilonGreedyAgent::EpsilonGreedyAgent(const EpsilonGreedySpec& spec, int states, int actions)
    : q_(states, actions, spec.q), epsilon_(spec.epsilon) {
  require_in_range("epsilon", spec.epsilon, 0.0, 1.0);
}

int EpsilonGreedyAgent::act(int state, Rng& rng) {
  if (rng.uniform() < epsilon_) return static_cast<int>(rng.below(static_cast<std::uint64_t>(q_.actions())));
  return greedy_action(q_.row(state), rng);
}

// --- Schweighofer & Doya meta-learning ----------------------------------------------------------

MetaAgent::MetaAgent(const MetaSpec& spec, int states, int actions) : spec_(spec), q_(states, actions, spec.q) {
  require_finite_above("beta0", spec.beta0, 0.0);
  require_finite_at_least("tau_mid", spec.tau_mid, 1.0);
  require_finite_above("tau_long", spec.tau_long, spec.tau_mid);  // equal averages could never differ
  require_finite_at_least("mu", spec.mu, 0.0);
  require_finite_at_least("noise", spec.noise, 0.0);
  if (spec.hold < 1) throw std::invalid_argument("hold must be >= 1");
  require_finite_above("beta_scale", spec.beta_scale, 0.0);
  require_finite_above("beta_min", spec.beta_min, 0.0);
  require_finite_at_least("beta_max", spec.beta_max, spec.beta_min);
  reset();
}

void MetaAgent::reset() {
  q_.reset();
  r_mid_ = r_long_ = 0.0;
  b_ = std::log(spec_.beta0);
  s_ = 0.0;
  held_ = 0;
  draw_ = true;
}

double MetaAgent::beta() const noexcept {
  const double raw = spec_.perturb ? std::exp(b_ + s_) : spec_.beta_scale * std::exp(r_mid_ - r_long_);
  return std::clamp(raw, spec_.beta_min, spec_.beta_max);
}

int MetaAgent::act(int state, Rng& rng) {
  if (spec_.perturb && draw_) {
    s_ = spec_.noise * rng.normal();
    held_ = 0;
    draw_ = false;
  }
  return static_cast<int>(softmax_sample(q_.row(state), 1.0 / beta(), rng));
}

void MetaAgent::observe(const Transition& t) {
  q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
  r_mid_ += (t.reward - r_mid_) / spec_.tau_mid;
  r_long_ += (t.reward - r_long_) / spec_.tau_long;
  if (spec_.perturb) {
    // A perturbation that lifted the mid-term reward above the long-term one moves b its way.
    b_ += spec_.mu * (r_mid_ - r_long_) * s_;
    b_ = std::clamp(b_, std::log(spec_.beta_min), std::log(spec_.beta_max));
    if (++held_ >= spec_.hold) draw_ = true;
  }
}

// --- VDBE-Softmax ------------------------------------------------------------------------------

VdbeAgent::VdbeAgent(const VdbeSpec& spec, int states, int actions) : spec_(spec), q_(states, actions, spec.q) {
  require_finite_above("sigma", spec.sigma, 0.0);
  require_finite_above("tau", spec.tau, 0.0);
  require_in_range("epsilon0", spec.epsilon0, 0.0, 1.0);
  reset();
}

void VdbeAgent::reset() {
  q_.reset();
  epsilon_.assign(static_cast<std::size_t>(q_.states()), spec_.epsilon0);
}

int VdbeAgent::act(int state, Rng& rng) {
  if (rng.uniform() < epsilon_[static_cast<std::size_t>(state)]) {
    return static_cast<int>(softmax_sample(q_.row(state), spec_.tau, rng));
  }
  return greedy_action(q_.row(state), rng);
}

void VdbeAgent::observe(const Transition& t) {
  const double before = q_.value(t.state, t.action);
  const double after = q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
  // |alpha * delta| is the size of the value change the update made.
  const double x = std::exp(-std::fabs(after - before) / spec_.sigma);
  const double f = (1.0 - x) / (1.0 + x);
  const double delta = 1.0 / static_cast<double>(q_.actions());
  double& eps = epsilon_[static_cast<std::size_t>(t.state)];
  eps = delta * f + (1.0 - delta) * eps;
}

// --- Dyna-Q+ -----------------------------------------------------------------------------------

DynaQPlusAgent::DynaQPlusAgent(const DynaSpec& spec, int states, int actions)
    : spec_(spec), q_(states, actions, spec.q), actions_(actions) {
  require_in_range("epsilon", spec.epsilon, 0.0, 1.0);
  if (spec.planning < 0) throw std::invalid_argument("planning must be >= 0");
  require_finite_at_least("kappa", spec.kappa, 0.0);
  reset();
}

void DynaQPlusAgent::reset() {
  q_.reset();
  model_.assign(static_cast<std::size_t>(q_.states() * actions_), Model{});
  visited_.assign(static_cast<std::size_t>(q_.states()), 0);
  visited_list_.clear();
  time_ = 0;
  rng_ = nullptr;
}

int DynaQPlusAgent::act(int state, Rng& rng) {
  rng_ = &rng;
  if (rng.uniform() < spec_.epsilon) return static_cast<int>(rng.below(static_cast<std::uint64_t>(actions_)));
  return greedy_action(q_.row(state), rng);
}

void DynaQPlusAgent::observe(const Transition& t) {
  ++time_;
  q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
  Model& m = model_[static_cast<std::size_t>(t.state * actions_ + t.action)];
  m = {t.reward, t.next_state, t.terminated, time_};
  if (!visited_[static_cast<std::size_t>(t.state)]) {
    visited_[static_cast<std::size_t>(t.state)] = 1;
    visited_list_.push_back(t.state);
  }
  if (rng_ != nullptr) plan(*rng_);
}

void DynaQPlusAgent::plan(Rng& rng) {
  if (visited_list_.empty()) return;
  for (int i = 0; i < spec_.planning; ++i) {
    const int s = visited_list_[rng.below(visited_list_.size())];
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(actions_)));
    const Model& m = model_[static_cast<std::size_t>(s * actions_ + a)];
    const double bonus = spec_.kappa * std::sqrt(static_cast<double>(time_ - m.last));
    if (m.next < 0) {
      q_.backup(s, a, bonus, s, false);  // untried: "stay, reward 0"
    } else {
      q_.backup(s, a, m.reward + bonus, m.next, m.terminal);
    }
  }
}

}  // namespace soc
