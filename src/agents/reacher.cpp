#include "soc/agents/reacher.hpp"

#include "soc/core/prediction.hpp"
#include "soc/envs/reaching_env.hpp"
#include "soc/io/config.hpp"

namespace soc {

void parse_reach_outcomes(ConfigSection o, ReacherParams& params) {
  const OutcomeEvents& events = reaching_outcome_events();
  auto outcome = [&](ReachingEvent e) {
    const auto i = static_cast<std::size_t>(e);
    return o.number(events.names[i], events.defaults[i]);
  };
  params.outcome_failure = outcome(ReachingEvent::kFailure);
  params.outcome_success = outcome(ReachingEvent::kSuccess);
  params.outcome_no_reach = outcome(ReachingEvent::kNoReach);
}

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
