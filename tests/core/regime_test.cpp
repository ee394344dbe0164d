#include "soc/core/regime.hpp"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace soc {
namespace {

RegimeParams small() {
  return {.optimal_low = 0.5,
          .frustrated_above = 2.0,
          .helpless_above = 5.0,
          .helpless_after = 3,
          .elation_drop = 1.5,
          .elation_after = 2,
          .elation_max = 3};
}

std::vector<Regime> classify(RegimeClassifier& c, const std::vector<double>& trace) {
  std::vector<Regime> out;
  for (double f : trace) out.push_back(c.update(f));
  return out;
}

constexpr Regime C = Regime::kControl;
constexpr Regime F = Regime::kFrustrated;
constexpr Regime H = Regime::kHelpless;
constexpr Regime E = Regime::kElation;

TEST(Regime, ControlFrustratedHelpless) {
  RegimeClassifier c(small());
  EXPECT_EQ(classify(c, {1.0, 2.5, 6.0, 6.0, 6.0, 6.0, 4.0, 1.0}),
            (std::vector<Regime>{C, F, F, F, H, H, F, C}));
}

TEST(Regime, ElationAfterASuddenFallFromAProlongedSpell) {
  RegimeClassifier c(small());
  // Two updates above 2 then a fall of 2.7 to below the optimal level: elation,
  // which lasts while f < 0.5 and at most 3 updates.
  EXPECT_EQ(classify(c, {3.0, 3.0, 0.3, 0.2, 0.2, 0.2, 0.2}), (std::vector<Regime>{F, F, E, E, E, C, C}));
  c.reset();
  // Elation ends as soon as f is back at the optimal level.
  EXPECT_EQ(classify(c, {3.0, 3.0, 0.3, 0.6}), (std::vector<Regime>{F, F, E, C}));
}

TEST(Regime, NoElationWithoutAProlongedSpellOrASuddenFall) {
  RegimeClassifier c(small());
  EXPECT_EQ(classify(c, {3.0, 0.1}), (std::vector<Regime>{F, C}));  // the spell was one update
  c.reset();
  EXPECT_EQ(classify(c, {3.0, 3.0, 2.5, 1.9, 0.1}), (std::vector<Regime>{F, F, F, C, C}));  // gradual
}

TEST(Regime, RejectsInconsistentThresholds) {
  RegimeParams p = small();
  p.helpless_above = 1.0;  // below frustrated_above
  EXPECT_THROW(RegimeClassifier{p}, std::invalid_argument);
  p = small();
  p.helpless_after = 0;
  EXPECT_THROW(RegimeClassifier{p}, std::invalid_argument);
  p = small();
  p.elation_drop = 0.0;
  EXPECT_THROW(RegimeClassifier{p}, std::invalid_argument);
}

TEST(Regime, Names) {
  EXPECT_EQ(to_string(Regime::kHelpless), "helpless");
  EXPECT_EQ(to_string(Regime::kElation), "elation");
}

}  // namespace
}  // namespace soc

namespace soc {
namespace {

// The three shapes of the paper's Fig. 3 on one trace: frustration rises (frustrated),
// stays high (helpless after the plateau's duration), then falls suddenly (elation).
TEST(Regime, RisePlateauAndSuddenFall) {
  RegimeClassifier c({.optimal_low = 0.5,
                      .frustrated_above = 2.0,
                      .helpless_above = 5.0,
                      .helpless_after = 4,
                      .elation_drop = 3.0,
                      .elation_after = 5,
                      .elation_max = 10});
  std::vector<double> trace;
  for (double f = 0.0; f <= 6.0; f += 1.0) trace.push_back(f);  // the rise: 0 .. 6
  for (int i = 0; i < 5; ++i) trace.push_back(6.0);              // the plateau
  trace.push_back(0.2);                                          // the sudden fall
  trace.push_back(0.3);
  trace.push_back(1.0);  // back at the optimal level
  std::vector<Regime> got;
  for (double f : trace) got.push_back(c.update(f));
  const std::vector<Regime> want = {C, C, C, F, F, F, F,  // 0..6: above 2 from f = 3
                                    F, F, H, H, H,        // 6 x 5: helpless from the 4th update above 5
                                    E, E,                 // the fall from 6 to 0.2, then 0.3 < 0.5
                                    C};
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace soc
