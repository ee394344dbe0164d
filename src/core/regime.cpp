#include "soc/core/regime.hpp"

#include <stdexcept>

#include "soc/core/validate.hpp"
#include "soc/io/config.hpp"

namespace soc {

std::string_view to_string(Regime regime) {
  switch (regime) {
    case Regime::kControl: return "control";
    case Regime::kFrustrated: return "frustrated";
    case Regime::kHelpless: return "helpless";
    case Regime::kElation: return "elation";
  }
  return "?";
}

RegimeClassifier::RegimeClassifier(const RegimeParams& params) : params_(params) {
  require_finite("optimal_low", params.optimal_low);
  require_finite_at_least("frustrated_above", params.frustrated_above, params.optimal_low);
  require_finite_at_least("helpless_above", params.helpless_above, params.frustrated_above);
  require_finite_above("elation_drop", params.elation_drop, 0.0);
  if (params.helpless_after < 1) throw std::invalid_argument("helpless_after must be >= 1");
  if (params.elation_after < 1) throw std::invalid_argument("elation_after must be >= 1");
  if (params.elation_max < 1) throw std::invalid_argument("elation_max must be >= 1");
}

void RegimeClassifier::reset() noexcept {
  regime_ = Regime::kControl;
  previous_ = 0.0;
  has_previous_ = false;
  above_frustrated_ = above_helpless_ = in_elation_ = 0;
}

Regime RegimeClassifier::update(double f) noexcept {
  const bool sudden_fall = has_previous_ && previous_ - f >= params_.elation_drop;
  const bool long_spell = above_frustrated_ >= params_.elation_after;
  above_frustrated_ = f > params_.frustrated_above ? above_frustrated_ + 1 : 0;
  above_helpless_ = f > params_.helpless_above ? above_helpless_ + 1 : 0;
  previous_ = f;
  has_previous_ = true;

  if (sudden_fall && long_spell && f < params_.optimal_low) {
    regime_ = Regime::kElation;
    in_elation_ = 0;
    return regime_;
  }
  if (regime_ == Regime::kElation) {
    ++in_elation_;
    if (f < params_.optimal_low && in_elation_ < params_.elation_max) return regime_;
  }
  if (above_helpless_ >= params_.helpless_after) {
    regime_ = Regime::kHelpless;
  } else if (above_frustrated_ > 0) {
    regime_ = Regime::kFrustrated;
  } else {
    regime_ = Regime::kControl;
  }
  return regime_;
}

void RegimeClassifier::restore(const State& s) {
  if (s.above_frustrated < 0 || s.above_helpless < 0 || s.in_elation < 0) {
    throw std::invalid_argument("regime state: the counts must be >= 0");
  }
  if (static_cast<int>(s.regime) < 0 || static_cast<int>(s.regime) > static_cast<int>(Regime::kElation)) {
    throw std::invalid_argument("regime state: unknown regime");
  }
  regime_ = s.regime;
  previous_ = s.previous;
  has_previous_ = s.has_previous;
  above_frustrated_ = s.above_frustrated;
  above_helpless_ = s.above_helpless;
  in_elation_ = s.in_elation;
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

}  // namespace soc
