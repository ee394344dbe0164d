// The lane kernel of epsilon-greedy Q-learning (epsilon_greedy.hpp) in the engine's lockstep step
// (soc/engine/lanes.hpp has the contract, lane_step-inl.hpp the shared step). Per lane: one
// uniform; if it is below epsilon, a = below(4), else the greedy action: the first of the maximal
// values in action order, or, with t > 1 of them, the below(t)-th (soc::greedy_action); then the
// shared backup. No temperature (a traced step's is NaN).

#ifndef SOC_AGENTS_EPSILON_GREEDY_INL_ONCE_
#define SOC_AGENTS_EPSILON_GREEDY_INL_ONCE_
#include <cstddef>
#include <limits>

#include "soc/agents/epsilon_greedy.hpp"
#include "soc/engine/lanes.hpp"
#include "soc/engine/maze_run.hpp"

namespace soc::engine {

template <class T>
class EpsilonGreedyLanesOf : public LaneKernelHooks {
 public:
  using Spec = EpsilonGreedySpec;
  using Real = T;
  EpsilonGreedyLanesOf(const EpsilonGreedySpec& spec, std::size_t /*lanes*/, int /*states*/) : epsilon(T(spec.epsilon)) {}

  [[nodiscard]] bool one_word_per_step() const noexcept { return false; }  // ties and explorations draw more
  void trace(std::size_t l, double /*tau*/, MazeTraceStep& step) const {
    LaneKernelHooks::trace(l, std::numeric_limits<double>::quiet_NaN(), step);  // no temperature
  }

  T epsilon;
};
using EpsilonGreedyLanes = EpsilonGreedyLanesOf<double>;

template <>
struct LaneKernel<EpsilonGreedySpec> {
  using type = EpsilonGreedyLanes;
};
template <>
struct FloatLaneKernel<EpsilonGreedySpec> {
  using type = EpsilonGreedyLanesOf<float>;
};

}  // namespace soc::engine
#endif  // SOC_AGENTS_EPSILON_GREEDY_INL_ONCE_

// The vector step, per Highway target.
#if defined(SOC_AGENTS_EPSILON_GREEDY_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_AGENTS_EPSILON_GREEDY_INL_HPP_
#undef SOC_AGENTS_EPSILON_GREEDY_INL_HPP_
#else
#define SOC_AGENTS_EPSILON_GREEDY_INL_HPP_
#endif

#include "soc/engine/lane_step-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
struct LaneOps<EpsilonGreedyLanesOf<T>> {
  template <class D>
  static HWY_INLINE hn::Vec<hn::RebindToSigned<D>> choose(EpsilonGreedyLanesOf<T>& c, DrawState<D>& st) {
    const D d;
    // The explore uniform for every lane, then the greedy choice, whose call also draws the
    // exploring lanes' below(4).
    const auto explore = hn::Lt(st.uniform(hn::FirstN(d, hn::Lanes(d))), hn::Set(d, c.epsilon));
    return greedy_choice<true>(st, explore, hn::Zero(hn::RebindToSigned<D>()));
  }

  template <class D>
  static HWY_INLINE bool learn(EpsilonGreedyLanesOf<T>& /*c*/, LearnState<D>& /*st*/) {
    return false;
  }
};

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_AGENTS_EPSILON_GREEDY_INL_HPP_
