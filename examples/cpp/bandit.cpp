// The frustration module in an agent of your own: a two-armed bandit whose arms
// swap halfway through. The agent keeps its own value estimates and its own
// softmax; soc's FrustrationController only tells it the temperature to use.
//
//   ./build/examples/soc_example_bandit
//
// Outcomes fed to frustration: a reward of 0 (a failure) raises it by 1, a reward
// of 1 (a success) lowers it by 1. After the swap the once-good arm keeps failing,
// frustration climbs, the temperature rises and the agent tries the other arm.
#include <array>
#include <cstdio>

#include "soc/core/controller.hpp"
#include "soc/core/random.hpp"
#include "soc/core/softmax.hpp"

int main() {
  soc::FrustrationController ctl({.frustration = {.leak = 0.3},
                                  .temperature = {.floor = 0.02, .scale = 0.2}});
  soc::Rng rng(2011);
  std::array<double, 2> value = {0.0, 0.0};  // the agent's own estimates
  const double alpha = 0.1;
  const int trials = 2000;
  std::array<int, 2> best_picks = {0, 0};  // picks of the better arm before and after the swap
  double peak_after_swap = 0.0;

  for (int t = 0; t < trials; ++t) {
    const bool swapped = t >= trials / 2;
    const std::array<double, 2> p_reward = swapped ? std::array{0.2, 0.8} : std::array{0.8, 0.2};
    const auto arm = soc::softmax_sample(value, ctl.temperature(), rng);
    const double reward = rng.uniform() < p_reward[arm] ? 1.0 : 0.0;
    value[arm] += alpha * (reward - value[arm]);
    ctl.observe(reward > 0.0 ? -1.0 : 1.0);
    if (swapped) peak_after_swap = std::max(peak_after_swap, ctl.frustration());
    best_picks[swapped ? 1 : 0] += (arm == (swapped ? 1u : 0u)) ? 1 : 0;
  }
  const double before = 2.0 * best_picks[0] / trials;
  const double after = 2.0 * best_picks[1] / trials;
  std::printf("better arm chosen: %.2f before the swap, %.2f after it; peak frustration after the swap %.2f\n",
              before, after, peak_after_swap);
  // The example is also a test: the agent must find the better arm in both halves.
  return before > 0.6 && after > 0.6 ? 0 : 1;
}
