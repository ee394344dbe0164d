#include "soc/agents/reacher.hpp"

#include "soc/core/prediction.hpp"

namespace soc {

ReachAttempt reach_trial(double& p, Frustration& f, bool reachable, const ReacherParams& params, Rng& rng) {
  ReachAttempt a;
  a.reached_for = rng.uniform() < p;
  if (!a.reached_for) {
    f.update(params.outcome_no_reach);
    return a;
  }
  a.success = reachable;
  const double outcome = a.success ? params.outcome_success : params.outcome_failure;
  if (params.timing == ErrorFactorTiming::kAfter) f.update(outcome);
  p = update_prediction(p, a.success ? 1.0 : 0.0, f.value(), params.k);
  if (params.timing == ErrorFactorTiming::kBefore) f.update(outcome);
  return a;
}

}  // namespace soc
