#pragma once
// The engine's side of a lane kernel (maze_engine.hpp): what every lane keeps whatever its agent,
// and what an agent type provides to run in lanes. Internal to the engine and the kernels.
//
// The shared step (lane_step-inl.hpp) does what every agent does: load the Q row of each lane's
// state, its maximum and the lane's stream; then, after the agent's choice, the maze's move, the
// Q backup, the step count and the end of an epoch. An agent type runs in lanes when its
// `<name>-inl.hpp`, beside its header in agents/ and listed at the end of catalogue.hpp, defines
// a kernel class K (the traits of the step, as Highway's vqsort is written once over its traits)
// and specialises LaneKernel<Spec> (`using type = K;`, the double lanes) and, for a kernel
// written over the number type (K = KOf<T>), FloatLaneKernel<Spec> (`using type = KOf<float>;`):
//
//   compiled once (the scalar part, which soc::engine's LaneBatch<K> calls):
//     using Spec = ...;                   the agent's spec
//     using Real = double or float;       the lanes' number type
//     K(const Spec&, std::size_t lanes, int states);  its constants and lane state, allocated
//     bool one_word_per_step() const;     every step draws exactly one word (LaneBatch then starts
//                                         runs at even steps, so one Philox block serves two)
//     void start_run(l, LaneSharedOf<Real>&, MazeRun&, epochs);  lane l starts a run (LaneShared's part is
//                                         done; alpha[l] is spec.q.alpha, the kernel may change it)
//     void start_epoch(l);                lane l starts an epoch
//     void end_epoch(l, epoch, steps, MazeRun&) const;  what the kernel records of an epoch
//     void after_step(l, LaneSharedOf<Real>&);  a lane the step flagged (learn's return) and which did
//                                         not end its epoch, or which just started the next one
//     void trace(l, tau, MazeTraceStep&) const;  the kernel's fields of a traced step
//   (LaneKernelHooks gives each of the last five a default: nothing to do, and a trace with no
//   frustration, the step's temperature and no regime; a kernel derives from it and writes the
//   hooks it needs.)
//   compiled per Highway target, in soc::engine::HWY_NAMESPACE:
//     template <> struct LaneOps<K> {
//       template <class D> static VI choose(K&, DrawState<D>&);  phase 0: draws, the action
//       template <class D> static bool learn(K&, LearnState<D>&);  phase 1: after the backup;
//                                         true if some lane needs after_step
//     };
//
// Structure of arrays: entry l of every array is lane l. A kernel is written once over the lanes'
// number type T (double, or float for the float lanes; LaneTypes): its index lanes are as wide
// as T, so that an index lane lines up with a number lane on every target (one run per lane
// for both). A kernel class K<T> has `using Real = T;`.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "soc/engine/log.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/engine/random.hpp"
#include "soc/engine/xoshiro.hpp"

namespace soc::engine {

/// The lanes' number type: double (the default, 8 lanes per AVX-512 vector) or float (16: the
/// float lanes, EngineOptions::float_lanes). Index lanes have the same width, so that an index
/// lane lines up with a number lane on every target: 64-bit for double, 32-bit for float; and
/// each has its stream (Philox for double, random.hpp; xoshiro128++ for float, xoshiro.hpp).
template <class T>
struct LaneTypes;
template <>
struct LaneTypes<double> {
  using Int = std::int64_t;
  using Streams = PhiloxBatch;
};
template <>
struct LaneTypes<float> {
  using Int = std::int32_t;
  using Streams = XoshiroBatch;
};
template <class T>
using LaneInt = typename LaneTypes<T>::Int;

/// Every lane's state that the shared step reads and writes (pointers into arrays of `lanes`
/// entries owned by the batch), and the maze's constants, in lanes of T.
template <class T>
struct LaneSharedOf {
  using Real = T;
  using Int = LaneInt<T>;
  std::size_t lanes = 0;
  T* q = nullptr;                 // the Q tables, lane after lane
  const Int* table = nullptr;     // every layout's moves: next * 4 + event
  const Int* base = nullptr;      // where lane l's Q table starts in q
  Int* row = nullptr;             // where its state's row starts in q
  Int* tab = nullptr;             // where its epoch's layout starts in table
  Int* steps = nullptr;           // steps taken in the epoch
  const Int* caps = nullptr;      // steps of the epoch at which it stops: the cap, or the next
                                  // switch or end of a continuing run
  Int* done = nullptr;            // after a step: 0, 1 (at its cap) or 2 (reached the goal)
  T* alpha = nullptr;             // the learning rate of the next backup
  std::array<T*, 4> current{};    // Q(s, a) of the lane's state s, a = 0..3
  Int* action = nullptr;          // between the step's two phases
  T* tau = nullptr;               // when not null (a traced batch): the step's temperature
  typename LaneTypes<T>::Streams* streams = nullptr;
  T gamma = T(0.99);
  std::array<T, 3> reward{};  // by soc::MazeEvent
};
using LaneShared = LaneSharedOf<double>;

/// The lane kernel of an agent type, where it has one: specialised with `using type = K;` in the
/// type's -inl file. Without a specialisation the type runs in the reference stepper only.
template <class Spec>
struct LaneKernel {};
template <class Spec>
concept HasLaneKernel = requires { typename LaneKernel<Spec>::type; };
/// The float lanes' kernel of an agent type, where it has one (`using type = K<float>;`); the
/// types without one run in double lanes when float lanes are asked for.
template <class Spec>
struct FloatLaneKernel {};
template <class Spec>
concept HasFloatLaneKernel = requires { typename FloatLaneKernel<Spec>::type; };
/// The kernel of Spec's type in lanes of T, and whether it has one.
template <class Spec, class T>
using KernelOf = std::conditional_t<std::is_same_v<T, double>, LaneKernel<Spec>, FloatLaneKernel<Spec>>;
template <class Spec, class T>
concept HasKernelOf = requires { typename KernelOf<Spec, T>::type; };

/// The scalar hooks' defaults (above); a kernel's own hooks hide them.
struct LaneKernelHooks {
  template <class S>
  void start_run(std::size_t /*l*/, S& /*s*/, MazeRun& /*out*/, std::size_t /*epochs*/) {}
  void start_epoch(std::size_t /*l*/) {}
  void end_epoch(std::size_t /*l*/, std::size_t /*epoch*/, int /*steps*/, MazeRun& /*out*/) const {}
  template <class S>
  void after_step(std::size_t /*l*/, S& /*s*/) {}
  void trace(std::size_t /*l*/, double tau, MazeTraceStep& step) const {
    step.frustration = std::numeric_limits<double>::quiet_NaN();
    step.temperature = tau;
    step.regime = -1;
  }
};

/// One batch step of kernel K (both phases over every vector of lanes): the per-target function
/// the engine dispatches; true if some lane ended its epoch or was flagged by learn.
template <class T>
using LaneStepFunctionOf = bool (*)(void* kernel, LaneSharedOf<T>& shared);
using LaneStepFunction = LaneStepFunctionOf<double>;

// PhiloxStream's draws on entry l of a batch (the state in its arrays), for the scalar part.
inline std::uint64_t next_word(PhiloxBatch& b, std::size_t l) noexcept {
  std::uint64_t& position = b.position[l];
  std::uint64_t w;
  if ((position & 1) == 0) {
    const PhiloxBlock block = philox_block(b.key[l], b.substream, position >> 1);
    w = block.first;
    b.spare[l] = block.second;
  } else {
    w = b.spare[l];
  }
  ++position;
  return w;
}
inline double next_uniform(PhiloxBatch& b, std::size_t l) noexcept { return uniform_from_word(next_word(b, l)); }

/// A standard normal deviate from entry l's stream: Marsaglia's polar method (two uniforms per
/// try, 1.27 tries on average, the second deviate of the pair discarded), with the engine's own
/// logarithm. soc::Rng::normal's Box-Muller needs a cosine, which would be one more function of
/// the engine's own.
inline double normal_draw(PhiloxBatch& streams, std::size_t l) noexcept {
  while (true) {
    const double u = 2.0 * next_uniform(streams, l) - 1.0;
    const double v = 2.0 * next_uniform(streams, l) - 1.0;
    const double r2 = u * u + v * v;
    if (r2 < 1.0 && r2 > 0.0) return u * std::sqrt(-2.0 * log_scalar(r2) / r2);
  }
}

}  // namespace soc::engine
