#include "soc/agents/meta.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "soc/core/softmax.hpp"
#include "soc/core/validate.hpp"

namespace soc {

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

MetaSpec AgentType<MetaSpec>::parse(ConfigSection a, const OutcomeEvents& /*events*/) {
  MetaSpec s;
  s.q = read_q_params(a, s.q);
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
  check_spec(a, s);
  return s;
}

std::unique_ptr<MetaAgent> AgentType<MetaSpec>::make(const MetaSpec& spec, int states, int actions) {
  return std::make_unique<MetaAgent>(spec, states, actions);
}

std::string_view AgentType<MetaSpec>::main_key(const MetaSpec& s) { return s.perturb ? "mu" : "beta_scale"; }
double& AgentType<MetaSpec>::main_value(MetaSpec& s) { return (s.perturb ? s.mu : s.beta_scale); }
double AgentType<MetaSpec>::work(const MetaSpec& /*spec*/) { return 1.0; }

std::vector<double> MetaAgent::state() const {
  std::vector<double> out;
  q_.save(out);
  out.insert(out.end(), {r_mid_, r_long_, b_, s_, static_cast<double>(held_), draw_ ? 1.0 : 0.0});
  return out;
}

void MetaAgent::restore(std::span<const double> state) {
  MetaAgent next = *this;
  StateReader in(state, "meta");
  next.q_.load(in);
  next.r_mid_ = in.real("r_mid");
  next.r_long_ = in.real("r_long");
  next.b_ = in.real("b");  // (b is not bounded: it starts at log(beta0), which may lie outside the clamp until the first step.)
  next.s_ = in.real("the perturbation");
  next.held_ = static_cast<int>(in.integer("held", 0, spec_.hold));
  next.draw_ = in.flag("draw");
  in.finish();
  *this = std::move(next);
}

}  // namespace soc
