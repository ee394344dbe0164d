// The lane kernel of VDBE-Softmax (vdbe.hpp) in the engine's lockstep step (soc/engine/lanes.hpp
// has the contract, lane_step-inl.hpp the shared step). Per lane: one uniform against
// epsilon(s); below it, the softmax draw of maze_engine.hpp at the spec's tau (a second uniform),
// else the greedy action (soc::greedy_action, a below(ties) draw where the maximum is tied); after
// the shared backup, x = exp_scalar(-|Q_new - Q_old| / sigma), f = (1 - x) / (1 + x),
// epsilon(s) = (1/4) f + (3/4) epsilon(s). epsilon(s) is a table per lane, gathered at the
// lane's state and scattered back.

#ifndef SOC_AGENTS_VDBE_INL_ONCE_
#define SOC_AGENTS_VDBE_INL_ONCE_
#include <algorithm>
#include <cstddef>
#include <vector>

#include "soc/agents/vdbe.hpp"
#include "soc/engine/lanes.hpp"
#include "soc/engine/maze_run.hpp"

namespace soc::engine {

template <class T>
class VdbeLanesOf : public LaneKernelHooks {
 public:
  using Spec = VdbeSpec;
  using Real = T;
  VdbeLanesOf(const VdbeSpec& spec, std::size_t lanes, int states)
      : tau(T(spec.tau)),
        sigma(T(spec.sigma)),
        epsilon0(T(spec.epsilon0)),
        states(static_cast<std::size_t>(states)),
        epsilon(lanes * this->states, T(0)),
        epsilon_at(lanes, T(0)) {}

  [[nodiscard]] bool one_word_per_step() const noexcept { return false; }  // exploring and tied lanes draw more
  void start_run(std::size_t l, LaneSharedOf<T>& /*s*/, MazeRun& /*out*/, std::size_t /*epochs*/) {
    std::fill_n(epsilon.begin() + static_cast<std::ptrdiff_t>(l * states), states, epsilon0);
  }

  T tau, sigma, epsilon0;
  std::size_t states;
  std::vector<T> epsilon;     // epsilon(s), lane after lane; lane l's state s is at row / 4
  std::vector<T> epsilon_at;  // between the phases: epsilon(s) of the lane's state
};
using VdbeLanes = VdbeLanesOf<double>;

template <>
struct LaneKernel<VdbeSpec> {
  using type = VdbeLanes;
};
template <>
struct FloatLaneKernel<VdbeSpec> {
  using type = VdbeLanesOf<float>;
};

}  // namespace soc::engine
#endif  // SOC_AGENTS_VDBE_INL_ONCE_

// The vector step, per Highway target.
#if defined(SOC_AGENTS_VDBE_INL_HPP_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOC_AGENTS_VDBE_INL_HPP_
#undef SOC_AGENTS_VDBE_INL_HPP_
#else
#define SOC_AGENTS_VDBE_INL_HPP_
#endif

#include "soc/engine/exp-inl.hpp"
#include "soc/engine/lane_step-inl.hpp"
#include "soc/envs/maze.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
struct LaneOps<VdbeLanesOf<T>> {
  template <class D>
  static HWY_INLINE hn::Vec<hn::RebindToSigned<D>> choose(VdbeLanesOf<T>& c, DrawState<D>& st) {
    const D d;
    const hn::RebindToSigned<D> di;
    const auto epsilon = hn::GatherIndex(d, c.epsilon.data(), hn::ShiftRight<2>(st.row));
    const auto explore = hn::Lt(st.uniform(hn::FirstN(d, hn::Lanes(d))), epsilon);
    const auto tau = hn::Set(d, c.tau);
    st.tau = tau;
    auto a = hn::Zero(di);
    if (!hn::AllFalse(d, explore)) a = softmax_choice(st, tau, explore);  // the exploring lanes
    hn::StoreU(epsilon, d, c.epsilon_at.data() + st.i);
    return greedy_choice<false>(st, explore, a);
  }

  template <class D>
  static HWY_INLINE bool learn(VdbeLanesOf<T>& c, LearnState<D>& st) {
    const D d;
    using V = hn::Vec<D>;
    const V one = hn::Set(d, T(1));
    // Tokic & Palm: x = exp(-|dQ| / sigma), f = (1 - x) / (1 + x), eps = f / 4 + (3/4) eps.
    const V x = exp_lanes(d, hn::Div(hn::Neg(hn::Abs(hn::Sub(st.updated, st.qa))), hn::Set(d, c.sigma)));
    const V f = hn::Div(hn::Sub(one, x), hn::Add(one, x));
    const V eps = hn::Add(hn::Mul(hn::Set(d, T(1.0 / kMazeActions)), f),
                          hn::Mul(hn::Set(d, T(1.0 - 1.0 / kMazeActions)), hn::LoadU(d, c.epsilon_at.data() + st.i)));
    hn::ScatterIndex(eps, d, c.epsilon.data(), hn::ShiftRight<2>(st.row));
    return false;
  }
};

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SOC_AGENTS_VDBE_INL_HPP_
