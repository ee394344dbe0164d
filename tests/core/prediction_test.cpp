#include "soc/core/prediction.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace soc {
namespace {

TEST(Prediction, DeltaRuleScaledByErrorFactor) {
  // f = 2: E_f = 1 - e^-1; a failure from 0.95: 0.95 - E_f * 0.95 = 0.95 e^-1.
  EXPECT_DOUBLE_EQ(update_prediction(0.95, 0.0, 2.0), 0.34948546911287015);
  // f = 0.1 (elation): E_f = 1 - e^-0.05, the error is almost ignored.
  EXPECT_DOUBLE_EQ(update_prediction(0.95, 0.0, 0.1), 0.9036679532756783);
  // A success moves the prediction up: 0.2 + (1 - e^-0.75) * 0.8.
  EXPECT_DOUBLE_EQ(update_prediction(0.2, 1.0, 1.5), 0.6221067578071883);
}

TEST(Prediction, MovesTowardsTheOutcomeNeverAway) {
  for (double f : {0.0, 0.5, 2.0, 10.0}) {
    EXPECT_LE(update_prediction(0.7, 0.0, f), 0.7) << f;
    EXPECT_GE(update_prediction(0.7, 1.0, f), 0.7) << f;
  }
  EXPECT_EQ(update_prediction(0.7, 0.0, 0.0), 0.7);   // E_f(0) = 0: nothing learned
  EXPECT_EQ(update_prediction(0.7, 0.0, -3.0), 0.7);  // negative E_f clamped to 0
  EXPECT_NEAR(update_prediction(0.7, 0.0, 80.0), 0.0, 1e-12);
  EXPECT_THROW(update_prediction(0.5, 1.0, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace soc
