#pragma once
// The reaching learner of the paper's second simulation, shared by the robot
// (soc reaching) and the simulated infants (soc infants). One trial:
//
//   1. reach with probability p (the reach prediction for the object's distance);
//   2. if it reached: success is what the know-how module says; the prediction
//      learns from it, p <- p + E_f(f) (A - p) (eqs. 4, 5; core/prediction.hpp);
//   3. frustration integrates the outcome (eq. 3): failure, success or no reach.
//
// With timing kBefore, E_f uses f before the trial's outcome is integrated (the
// sense of control the learner had when it acted); kAfter includes it.
#include "soc/core/frustration.hpp"
#include "soc/core/random.hpp"

namespace soc {

class ConfigSection;

enum class ErrorFactorTiming { kBefore, kAfter };

struct ReacherParams {
  double k = 2.0;             ///< E_f = 1 - exp(-f/k), > 0
  ErrorFactorTiming timing = ErrorFactorTiming::kBefore;
  double outcome_failure = 0.3;   ///< A_o of a failed reach
  double outcome_success = 0.0;   ///< A_o of a successful reach
  double outcome_no_reach = 0.0;  ///< A_o of a trial without a reach
};

struct ReachAttempt {
  bool reached_for = false;
  bool success = false;
};

/// The reach outcomes A_o of an `outcomes` table (failure, success, no_reach: the reaching task's
/// events, reaching_outcome_events(), with their defaults) into `params`.
void parse_reach_outcomes(ConfigSection outcomes, ReacherParams& params);

/// One trial with an object the body can (`reachable`) or cannot reach. Updates
/// `prediction` and `frustration` in place.
ReachAttempt reach_trial(double& prediction, Frustration& frustration, bool reachable, const ReacherParams& params,
                         Rng& rng);

}  // namespace soc
