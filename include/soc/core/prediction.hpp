#pragma once
// Learning a prediction from outcomes, scaled by frustration (paper eqs. 4, 5).
//
//     p <- p + E_f(f) * (A - p),    E_f(f) = 1 - exp(-f/k), clamped to [0, 1]
//
// `A` is the outcome (1 success, 0 failure for a reach) and p the predicted chance
// of success. The paper prints eq. 4 for the prediction error P_e = 1 - p as
// P_e(t+1) = P_e(t) + (P_e(t) - A_o) E_f, whose steps leave [0, 1]; soc uses the
// bounded delta rule, the same as P_e <- P_e + E_f ((1 - A) - P_e)
// (docs/model.md, 2.2). With low
// frustration (elation) E_f is near 0 and errors are all but ignored; at higher
// frustration E_f approaches 1 and one error nearly resets the prediction.
namespace soc {

/// Throws std::invalid_argument for k <= 0.
double update_prediction(double p, double outcome, double frustration, double k = 2.0);

}  // namespace soc
