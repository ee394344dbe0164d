#include "soc/core/temperature.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "soc/core/controller.hpp"

namespace soc {
namespace {

TEST(Temperature, AnnealedFollowsThePaperSchedule) {
  TemperatureSource t({.kind = TemperatureKind::kAnnealed, .tau0 = 9.0, .decay = 0.9, .floor = 0.05});
  EXPECT_DOUBLE_EQ(t.current(), 9.0);
  t.advance();
  EXPECT_DOUBLE_EQ(t.current(), 8.1);
  t.advance();
  EXPECT_DOUBLE_EQ(t.current(), 7.29);
  for (int i = 2; i < 49; ++i) t.advance();
  EXPECT_NEAR(t.current(), 0.051537752073201194, 1e-15);  // 9 * 0.9^49
  t.advance();
  EXPECT_EQ(t.current(), 0.05);  // 9 * 0.9^50 = 0.0464 is below the floor
  for (int i = 0; i < 100000; ++i) t.advance();
  EXPECT_EQ(t.current(), 0.05);
  t.reset();
  EXPECT_EQ(t.current(), 9.0);
}

TEST(Temperature, ConstantAndFrustration) {
  TemperatureSource c({.kind = TemperatureKind::kConstant, .value = 0.7});
  c.advance();
  EXPECT_EQ(c.current(123.0), 0.7);
  TemperatureSource f({.kind = TemperatureKind::kFrustration, .floor = 0.001, .scale = 2.0});
  EXPECT_EQ(f.current(1.5), 3.0);
  EXPECT_EQ(f.current(-0.5), 0.001);  // bumps drive f negative; the floor holds
  EXPECT_EQ(f.current(0.0), 0.001);
}

TEST(Temperature, NonPositiveFloorIsAnError) {
  EXPECT_THROW(TemperatureSource({.kind = TemperatureKind::kFrustration, .floor = 0.0}), std::invalid_argument);
  EXPECT_THROW(TemperatureSource({.kind = TemperatureKind::kAnnealed, .floor = -1.0}), std::invalid_argument);
  EXPECT_THROW(TemperatureSource({.kind = TemperatureKind::kAnnealed, .decay = 1.5}), std::invalid_argument);
  EXPECT_THROW(TemperatureSource({.kind = TemperatureKind::kConstant, .value = 0.0}), std::invalid_argument);
  EXPECT_THROW(TemperatureSource({.kind = TemperatureKind::kFrustration, .scale = -1.0}), std::invalid_argument);
  EXPECT_THROW(parse_temperature_kind("boltzmann"), std::invalid_argument);
}

TEST(LearningRate, FrustrationScalesAlphaByErrorFactor) {
  LearningRate lr({.kind = LearningRateKind::kFrustration, .alpha = 0.5, .k = 2.0});
  EXPECT_DOUBLE_EQ(lr.current(2.0), 0.5 * 0.6321205588285577);
  EXPECT_EQ(lr.current(-3.0), 0.0);  // clamped: negative frustration does not unlearn
  EXPECT_NEAR(lr.current(100.0), 0.5, 1e-12);
  LearningRate c({.alpha = 0.3});
  EXPECT_EQ(c.current(5.0), 0.3);
  EXPECT_THROW(LearningRate({.alpha = 0.0}), std::invalid_argument);
  EXPECT_THROW(LearningRate({.alpha = 1.1}), std::invalid_argument);
}

TEST(Controller, DrivesTemperatureAndLearningRateFromFrustration) {
  FrustrationController ctl({.frustration = {.leak = 1.0},
                             .temperature = {.floor = 0.01, .scale = 1.0},
                             .learning_rate = {.kind = LearningRateKind::kFrustration, .alpha = 1.0, .k = 2.0}});
  EXPECT_EQ(ctl.temperature(), 0.01);
  ctl.observe(10.0);
  EXPECT_DOUBLE_EQ(ctl.frustration(), 6.321205588285577);
  EXPECT_DOUBLE_EQ(ctl.temperature(), 6.321205588285577);
  EXPECT_DOUBLE_EQ(ctl.learning_rate(), -std::expm1(-6.321205588285577 / 2.0));
  EXPECT_DOUBLE_EQ(ctl.error_factor(), ctl.learning_rate());
  ctl.set_frustration(-1.0);
  EXPECT_EQ(ctl.temperature(), 0.01);
  EXPECT_EQ(ctl.learning_rate(), 0.0);
  ctl.reset();
  EXPECT_EQ(ctl.frustration(), 0.0);
}

TEST(Temperature, TheAnnealingClockRunsOverTheRunOrRestartsEachEpoch) {
  for (const bool per_epoch : {false, true}) {
    TemperatureSource t({.kind = TemperatureKind::kAnnealed, .tau0 = 9.0, .decay = 0.9, .floor = 0.05,
                         .per_epoch = per_epoch});
    t.reset();
    t.advance();
    t.advance();
    EXPECT_DOUBLE_EQ(t.current(), 9.0 * 0.9 * 0.9);
    t.start_epoch();  // a new epoch: back to tau0 only with the per-epoch clock
    EXPECT_DOUBLE_EQ(t.current(), per_epoch ? 9.0 : 9.0 * 0.9 * 0.9);
  }
}

}  // namespace
}  // namespace soc
