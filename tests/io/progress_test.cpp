// The progress line's estimate: the work done and left come from what the finished runs cost,
// group by group, not from how many there are; and a monitor sees the state and stops the run.
#include "soc/io/progress.hpp"

#include <atomic>
#include <cmath>

#include <gtest/gtest.h>

#include "soc/core/parallel.hpp"

namespace soc {
namespace {

TEST(Progress, EstimatesFromTheCostOfEachGroup) {
  Progress p("test", 20, false);
  const std::size_t cheap = p.add_group(10);
  const std::size_t dear = p.add_group(10);
  // Five cheap runs of 10 steps each, one dear run of 1000 steps.
  for (int i = 0; i < 5; ++i) p.advance(1, 10.0, 1.0, cheap);
  p.advance(1, 1000.0, 100.0, dear);
  const ProgressState s = p.state();
  EXPECT_EQ(s.runs_done, 6U);
  EXPECT_EQ(s.runs_total, 20U);
  EXPECT_DOUBLE_EQ(s.steps_done, 1050.0);
  // Left: 5 cheap runs x 10 + 9 dear runs x 1000 = 9050 steps; done 1050 of 10100.
  EXPECT_DOUBLE_EQ(s.fraction, 1050.0 / 10100.0);
  // Thread time left: 5 x 1 + 9 x 100 = 905 s against 105 s done; counting runs would say 14/6.
  EXPECT_NEAR(s.left_s, s.elapsed_s / 105.0 * 905.0, 1e-12);
  EXPECT_FALSE(s.finished);
}

TEST(Progress, AGroupWithNothingFinishedCostsTheMeanSoFar) {
  Progress p("test", 8, false);
  const std::size_t a = p.add_group(4);
  p.add_group(4);
  p.advance(2, 30.0, -1.0, a);  // 15 steps a run
  // Left: 2 runs of a at 15 and 4 of the other group at the mean, 15: 90 steps.
  EXPECT_DOUBLE_EQ(p.state().fraction, 30.0 / 120.0);
}

TEST(Progress, AGroupWithNothingFinishedCostsItsPriorScaled) {
  // Three cells of one run each with priors 100, 100, 1000 (upper bounds of their steps).
  Progress p("cells", 3, false);
  const std::size_t a = p.add_group(1, 100.0);
  p.add_group(1, 100.0);
  p.add_group(1, 1000.0);
  p.advance(1, 50.0, 2.0, a);  // half its prior, 2 s
  // Left: 100 x 0.5 + 1000 x 0.5 = 550 steps; 100 x 0.02 + 1000 x 0.02 = 22 s.
  const ProgressState s = p.state();
  EXPECT_DOUBLE_EQ(s.fraction, 50.0 / 600.0);
  EXPECT_NEAR(s.left_s, s.elapsed_s / 2.0 * 22.0, 1e-12);
}

TEST(Progress, RunsWithoutStepsCountOneEach) {
  Progress p("test", 4, false);
  p.advance();
  EXPECT_DOUBLE_EQ(p.state().fraction, 0.25);
  EXPECT_TRUE(std::isfinite(p.state().left_s));
  p.advance(3);
  EXPECT_DOUBLE_EQ(p.state().fraction, 1.0);
  EXPECT_DOUBLE_EQ(p.state().left_s, 0.0);
}

TEST(Progress, NothingDoneNothingKnown) {
  Progress p("test", 4, false);
  EXPECT_DOUBLE_EQ(p.state().fraction, 0.0);
  EXPECT_TRUE(std::isnan(p.state().left_s));
}

TEST(Progress, AMonitorSeesEveryAdvanceAndTheEnd) {
  ProgressMonitor m;
  std::size_t version = 7;
  (void)m.latest(&version);
  EXPECT_EQ(version, 0U);
  Progress p("watched", 3, false, &m);
  p.advance(1, 5.0);
  EXPECT_EQ(m.latest(&version).runs_done, 1U);
  EXPECT_EQ(version, 1U);
  EXPECT_EQ(m.latest().label, "watched");
  p.finish();
  EXPECT_TRUE(m.latest().finished);
  EXPECT_DOUBLE_EQ(m.latest().fraction, 1.0);
}

TEST(Progress, ACancelledMonitorStopsThePool) {
  ProgressMonitor m;
  Progress p("stopped", 1000, false, &m);
  std::atomic<int> ran{0};
  m.cancel();
  EXPECT_THROW(parallel_for(1000, 2, [&](std::size_t) { ++ran; }, &p), Cancelled);
  // Each thread stops after the task it was running when it saw the cancellation.
  EXPECT_LE(ran.load(), 2);
}

}  // namespace
}  // namespace soc
