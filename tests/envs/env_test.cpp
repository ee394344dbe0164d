// One suite over every environment (soc::Environment, envs/env.hpp): the maze and the reaching task.
#include "soc/envs/env.hpp"

#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "soc/envs/maze.hpp"
#include "soc/envs/reaching_env.hpp"
#include "soc/experiments/common.hpp"

namespace soc {
namespace {

static_assert(Environment<MazeEnv>);
static_assert(Environment<ReachingEnv>);

template <class E>
E make_env();
template <>
MazeEnv make_env<MazeEnv>() {
  MazeSchedule s;
  s.layouts.push_back(MazeLayout::load(find_data_file("data/mazes/m1.txt")));
  s.layouts.push_back(MazeLayout::load(find_data_file("data/mazes/m2.txt")));
  s.switch_after = {2};
  return MazeEnv(s, 200);
}
template <>
ReachingEnv make_env<ReachingEnv>() {
  return ReachingEnv(ReachingEnvParams{});
}

struct Step {
  int observation;
  double reward;
  bool terminated, truncated;
  int event;
  bool operator==(const Step&) const = default;
};

// One episode under a uniformly random policy drawn from `policy`; the environment's own draws
// (the reaching task's trial order) come from `rng`.
template <class E>
std::vector<Step> episode(E& env, Rng& rng, Rng& policy) {
  std::vector<Step> out;
  out.push_back({env.reset(rng), 0.0, false, false, -1});
  for (int t = 0; t < 100000; ++t) {
    const auto s = env.step(static_cast<int>(policy.below(static_cast<std::uint64_t>(env.actions()))));
    out.push_back({s.observation, s.reward, s.terminated, s.truncated, static_cast<int>(s.event)});
    if (s.terminated || s.truncated) break;
  }
  return out;
}

template <class E>
class Environments : public ::testing::Test {};
using Types = ::testing::Types<MazeEnv, ReachingEnv>;
TYPED_TEST_SUITE(Environments, Types);

TYPED_TEST(Environments, EventsNameTheirOutcomes) {
  const TypeParam env = make_env<TypeParam>();
  const OutcomeEvents& e = env.events();
  ASSERT_FALSE(e.names.empty());
  EXPECT_EQ(e.names.size(), e.defaults.size());
  EXPECT_EQ(std::set<std::string>(e.names.begin(), e.names.end()).size(), e.names.size());
  EXPECT_GE(env.observations(), 1);
  EXPECT_GE(env.actions(), 2);
}

TYPED_TEST(Environments, AnEpisodeStaysInItsSpacesAndEnds) {
  TypeParam env = make_env<TypeParam>();
  Rng rng(1), policy(2);
  for (int ep = 0; ep < 4; ++ep) {
    const std::vector<Step> steps = episode(env, rng, policy);
    ASSERT_GE(steps.size(), 2u);
    EXPECT_TRUE(steps.back().terminated || steps.back().truncated);
    for (const Step& s : steps) {
      EXPECT_GE(s.observation, 0);
      EXPECT_LT(s.observation, env.observations());
    }
    for (std::size_t i = 1; i < steps.size(); ++i) {
      EXPECT_GE(steps[i].event, 0);
      EXPECT_LT(steps[i].event, static_cast<int>(env.events().names.size()));
      if (i + 1 < steps.size()) EXPECT_FALSE(steps[i].terminated || steps[i].truncated);
    }
  }
}

TYPED_TEST(Environments, TheSameStreamsGiveTheSameEpisodes) {
  TypeParam a = make_env<TypeParam>();
  TypeParam b = make_env<TypeParam>();
  Rng ra(7), pa(8), rb(7), pb(8);
  for (int ep = 0; ep < 3; ++ep) EXPECT_EQ(episode(a, ra, pa), episode(b, rb, pb)) << "episode " << ep;
}

// The reaching task draws each block's order when the block begins: every block is a
// permutation of the distances, and an agent's draws between trials move the later blocks.
TEST(ReachingEnvBlocks, EachBlockIsAPermutationDrawnWhenItBegins) {
  ReachingEnvParams p;
  p.repeats = 4;
  ReachingEnv env(p);
  Rng rng(3);
  std::vector<int> seen = {env.reset(rng)};
  for (int t = 0; t < env.trials(); ++t) {
    const ReachingStep s = env.step(1);
    if (!s.terminated) seen.push_back(s.observation);
  }
  ASSERT_EQ(static_cast<int>(seen.size()), env.trials());
  const std::size_t n = p.distances.size();
  for (std::size_t b = 0; b < seen.size(); b += n) {
    EXPECT_EQ(std::set<int>(seen.begin() + static_cast<long>(b), seen.begin() + static_cast<long>(b + n)).size(), n);
  }
  // Drawing from the stream between trials (as soc reaching's learner does) changes the blocks
  // after the first, not the first.
  ReachingEnv other(p);
  Rng shared(3);
  std::vector<int> interleaved = {other.reset(shared)};
  for (int t = 0; t < other.trials(); ++t) {
    (void)shared.uniform();
    const ReachingStep s = other.step(1);
    if (!s.terminated) interleaved.push_back(s.observation);
  }
  EXPECT_TRUE(std::equal(seen.begin(), seen.begin() + static_cast<long>(n), interleaved.begin()));
  EXPECT_NE(seen, interleaved);
}

TEST(ReachingEnvBlocks, EventsAreTheTrialsOutcomes) {
  ReachingEnv env(ReachingEnvParams{});
  Rng rng(1);
  int obs = env.reset(rng);
  const ReachingStep none = env.step(0);
  EXPECT_EQ(none.event, ReachingEvent::kNoReach);
  obs = none.observation;
  const ReachingStep reach = env.step(1);
  EXPECT_EQ(reach.event, env.reachable(obs) ? ReachingEvent::kSuccess : ReachingEvent::kFailure);
  EXPECT_EQ(reach.success, env.reachable(obs));
}

}  // namespace
}  // namespace soc
