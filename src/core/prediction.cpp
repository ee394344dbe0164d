#include "soc/core/prediction.hpp"

#include <algorithm>

#include "soc/core/frustration.hpp"

namespace soc {

double update_prediction(double p, double outcome, double frustration, double k) {
  const double ef = std::clamp(error_factor(frustration, k), 0.0, 1.0);
  return p + ef * (outcome - p);
}

}  // namespace soc
