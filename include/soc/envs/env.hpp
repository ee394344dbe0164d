#pragma once
// What every environment of soc offers an agent, as a C++20 concept (checked at compile time,
// no virtual call on the step): the maze (maze.hpp) and the reaching task (reaching_env.hpp)
// satisfy it, and tests/envs/env_test.cpp runs one suite over both.
//
//   int s = env.reset(rng);                 // an episode: a maze epoch, a reaching session
//   auto st = env.step(a);                  // st.observation, st.reward, st.terminated,
//                                           // st.truncated, st.event (an index of env.events())
//   env.observations(), env.actions()       // the sizes of the tabular spaces
//   env.events()                            // soc::OutcomeEvents: each event's name and the
//                                           // paper's outcome A_o for it
//
// The event index is what an agent with frustration looks its outcome up by
// (soc::Transition::event): the maze's move, bump and goal; the reaching task's failure, success
// and no_reach.
#include <concepts>

#include "soc/core/outcomes.hpp"
#include "soc/core/random.hpp"

namespace soc {

template <class E>
concept Environment = requires(E& env, const E& cenv, Rng& rng, int action) {
  { env.reset(rng) } -> std::convertible_to<int>;
  { env.step(action).observation } -> std::convertible_to<int>;
  { env.step(action).reward } -> std::convertible_to<double>;
  { env.step(action).terminated } -> std::convertible_to<bool>;
  { env.step(action).truncated } -> std::convertible_to<bool>;
  { static_cast<int>(env.step(action).event) } -> std::convertible_to<int>;
  { cenv.observations() } -> std::convertible_to<int>;
  { cenv.actions() } -> std::convertible_to<int>;
  { cenv.events() } -> std::convertible_to<const OutcomeEvents&>;
};

}  // namespace soc
