#include "soc/envs/body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "soc/core/validate.hpp"
#include "soc/io/config.hpp"

namespace soc {

namespace {
constexpr double kMaxBodyCm = 1000.0;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-9;  // slack on the joint limits for rounding, degrees
double clamp1(double c) { return std::clamp(c, -1.0, 1.0); }

void require_order(const char* low_name, double low, const char* high_name, double high) {
  if (!(low <= high)) {
    throw std::invalid_argument(fmt::format("{} ({}) must not exceed {} ({})", low_name, low, high_name, high));
  }
}
}  // namespace

std::string_view to_string(ReachOutcome outcome) {
  switch (outcome) {
    case ReachOutcome::kReached: return "reached";
    case ReachOutcome::kTooFar: return "too far";
    case ReachOutcome::kTooClose: return "too close";
    case ReachOutcome::kJointLimit: return "joint limit";
  }
  return "?";
}

Body::Body(const BodyParams& p) : params_(p) {
  require_finite_above("torso", p.torso, 0.0);
  require_finite_above("upper_arm", p.upper_arm, 0.0);
  require_finite_above("forearm", p.forearm, 0.0);
  require_in_range("lean_min", p.lean_min, -90.0, 90.0);
  require_in_range("lean_max", p.lean_max, -90.0, 90.0);
  require_order("lean_min", p.lean_min, "lean_max", p.lean_max);
  require_in_range("shoulder_min", p.shoulder_min, -180.0, 180.0);
  require_in_range("shoulder_max", p.shoulder_max, -180.0, 180.0);
  require_order("shoulder_min", p.shoulder_min, "shoulder_max", p.shoulder_max);
  require_in_range("elbow_min", p.elbow_min, 0.0, 180.0);
  require_in_range("elbow_max", p.elbow_max, 0.0, 180.0);
  require_order("elbow_min", p.elbow_min, "elbow_max", p.elbow_max);
  require_finite("object_height", p.object_height);
  require_finite_at_least("step", p.step, 0.0);
}

Point Body::hand(double lean, double shoulder, double elbow) const {
  const double th = lean * kDeg;
  const double a1 = (shoulder - lean) * kDeg;  // the upper arm's angle from the horizontal
  const double a2 = a1 + elbow * kDeg;         // flexion turns the forearm up
  return {params_.step + params_.torso * std::sin(th) + params_.upper_arm * std::cos(a1) +
              params_.forearm * std::cos(a2),
          params_.torso * std::cos(th) + params_.upper_arm * std::sin(a1) + params_.forearm * std::sin(a2)};
}

ReachSolution Body::arm_at(double th, Point t) const {
  const double l1 = params_.upper_arm;
  const double l2 = params_.forearm;
  const double dx = t.x - params_.step - params_.torso * std::sin(th);
  const double dy = t.y - params_.torso * std::cos(th);
  const double r = std::hypot(dx, dy);
  ReachSolution s;
  s.lean = th / kDeg;
  if (r < 1e-12) {
    s.outcome = ReachOutcome::kTooClose;
    return s;
  }
  // Elbow flexion from the law of cosines; the upper arm's offset from the shoulder-target
  // line from the same angle, so that the hand lies exactly on that line even where the
  // cosine is ill-conditioned (a nearly straight arm at the edge of the reach).
  const double q2 = std::numbers::pi - std::acos(clamp1((l1 * l1 + l2 * l2 - r * r) / (2 * l1 * l2)));
  const double a1 = std::atan2(dy, dx) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  s.elbow = q2 / kDeg;
  // The shoulder angle is defined up to whole turns: take the representative in
  // [shoulder_min, shoulder_min + 360), which is within the limits if any is.
  const double raw = a1 / kDeg + s.lean;
  const double turns = std::floor((raw - params_.shoulder_min + kTol) / 360.0);
  s.shoulder = raw - 360.0 * turns;
  const bool elbow_ok = s.elbow >= params_.elbow_min - kTol && s.elbow <= params_.elbow_max + kTol;
  const bool shoulder_ok = s.shoulder >= params_.shoulder_min - kTol && s.shoulder <= params_.shoulder_max + kTol;
  s.outcome = elbow_ok && shoulder_ok ? ReachOutcome::kReached : ReachOutcome::kJointLimit;
  return s;
}

ReachSolution Body::solve(Point t) const {
  const BodyParams& p = params_;
  const double l1 = p.upper_arm;
  const double l2 = p.forearm;
  // The arm spans shoulder-target distances [r_lo, r_hi] within its elbow limits.
  const double r_hi = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(p.elbow_min * kDeg));
  const double r_lo = std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(p.elbow_max * kDeg)));
  // Shoulder-target distance as a function of the lean theta:
  //   rho(theta)^2 = D^2 + T^2 - 2 T D cos(theta - alpha),  (x', y) = D (sin alpha, cos alpha)
  const double x = t.x - p.step;
  const double tt = p.torso;
  const double d = std::hypot(x, t.y);
  const double alpha = std::atan2(x, t.y);
  const double lo = p.lean_min * kDeg;
  const double hi = p.lean_max * kDeg;
  auto rho = [&](double th) { return std::hypot(x - tt * std::sin(th), t.y - tt * std::cos(th)); };

  // |theta - alpha| in [w_near, w_far] keeps rho in [r_lo, r_hi].
  auto half_width = [&](double r) {
    if (d < 1e-12) return r >= tt ? std::numbers::pi : -1.0;
    const double c = (d * d + tt * tt - r * r) / (2 * tt * d);
    return c > 1.0 ? -1.0 : c < -1.0 ? std::numbers::pi : std::acos(c);
  };
  const double w_far = half_width(r_hi);
  const double w_near = r_lo <= 0.0 ? 0.0 : std::max(0.0, half_width(r_lo));
  // The leans (within the limits, and with the angle's 2 pi periodicity) at which the
  // shoulder-target distance is within the arm's span.
  struct Span {
    double from;
    double to;
  };
  std::vector<Span> spans;
  if (w_far >= 0.0) {
    for (const double shift : {-2.0 * std::numbers::pi, 0.0, 2.0 * std::numbers::pi}) {
      for (const auto& [a, b] :
           {std::pair{alpha - w_far, alpha - w_near}, std::pair{alpha + w_near, alpha + w_far}}) {
        const double from = std::max(a + shift, lo);
        const double to = std::min(b + shift, hi);
        if (from <= to) spans.push_back({from, to});
      }
    }
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.from < b.from; });
  // Within a span the arm reaches the target; the shoulder limit may exclude part of it.
  // The shoulder angle moves continuously with the lean: scan each span, most upright
  // first, and refine the first feasible lean by bisection.
  ReachSolution last;
  constexpr int kScan = 64;
  for (const Span& sp : spans) {
    last = arm_at(sp.from, t);
    if (last.reached()) return last;
    double before = sp.from;
    for (int i = 1; i <= kScan; ++i) {
      const double th = sp.from + (sp.to - sp.from) * i / kScan;
      last = arm_at(th, t);
      if (!last.reached()) {
        before = th;
        continue;
      }
      double feasible = th;
      for (int k = 0; k < 60 && feasible - before > 1e-13; ++k) {
        const double mid = 0.5 * (before + feasible);
        (arm_at(mid, t).reached() ? feasible : before) = mid;
      }
      return arm_at(feasible, t);
    }
  }
  if (!spans.empty()) {
    last.outcome = ReachOutcome::kJointLimit;
    return last;
  }
  // Nothing within the lean limits: too far if even the nearest lean is beyond the arm.
  const double nearest = std::clamp(alpha, lo, hi);
  ReachSolution s;
  s.outcome = rho(nearest) > r_hi ? ReachOutcome::kTooFar : ReachOutcome::kTooClose;
  return s;
}

double Body::max_reach() const {
  // Beyond torso + arm + step nothing is reachable; search down from there.
  double far = params_.step + params_.torso + params_.upper_arm + params_.forearm + 1.0;
  double near = far;
  // Half a centimetre: finer than any shell of reachable distances a body with
  // joint limits leaves (a larger stride could step over a thin one).
  const double stride = 0.5;
  while (near > -far && !solve_distance(near).reached()) near -= stride;
  if (!solve_distance(near).reached()) return std::nan("");
  far = near + stride;
  // Bisection to 1e-10 cm, or until near and far are neighbouring doubles (past
  // ~10^6 cm their spacing is above 1e-10 and the interval cannot shrink further).
  for (;;) {
    const double mid = 0.5 * (near + far);
    if (far - near <= 1e-10 || mid <= near || mid >= far) break;
    (solve_distance(mid).reached() ? near : far) = mid;
  }
  return near;
}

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

}  // namespace soc
