#pragma once
// The lane state of the vector step (maze_engine.cpp), shared between the part of
// maze_engine.cpp compiled once and the part compiled per Highway target (which re-includes the
// file, so these types cannot be defined there). Internal to the engine.
//
// Structure of arrays: entry l of every array is lane l. Integers are 64-bit so that an integer
// lane lines up with a double lane on every target (one run per lane for both).
#include <array>
#include <cstddef>
#include <cstdint>

#include "soc/core/regime.hpp"
#include "soc/engine/random.hpp"

namespace soc::engine::detail {

/// The agents of the vector step.
enum Kind : int { kConstant = 0, kAnnealed = 1, kFrustration = 2, kVdbe = 3, kMeta = 4, kEpsilonGreedy = 5 };

/// What every lane of a batch shares: the agent's constants and the maze's.
struct SoftmaxConstants {
  int kind = kConstant;
  double value = 1.0;             // constant and VDBE: tau
  double floor = 0.0;             // annealed, frustration
  double decay = 1.0;             // annealed
  double scale = 1.0;             // frustration: tau = min(max(floor, scale * f), DBL_MAX)
  double keep = 1.0, gain = 1.0;  // frustration: f = keep * f + gain * A_o
  // The signal's variants (soc::SignalParams): x = A_o - surprise * delta; each integrator clamped
  // below at `minimum` when `clamp`; with `two`, a slow integrator g = keep_slow g + gain_slow x and
  // the signal f - slow_weight g (slow_weight = L' / L).
  double surprise = 0.0;
  bool clamp = false;
  double minimum = 0.0;
  bool two = false;
  double keep_slow = 1.0, gain_slow = 1.0, slow_weight = 0.0;
  bool scale_learning = false;    // learning_rate = "frustration"
  double alpha0 = 1.0, k = 2.0;   // alpha = alpha0 * clamp(1 - exp(-f / k), 0, 1)
  double gamma = 0.99;
  std::array<double, 3> reward{};   // by soc::MazeEvent
  std::array<double, 3> outcome{};  // A_o by soc::MazeEvent
  std::int64_t cap = 1;
  RegimeParams regimes{};
  double epsilon = 0.1;  // epsilon-greedy
  double sigma = 1.0;    // VDBE
  // The meta-learners (soc::MetaSpec): beta = clamp(exp(b + s)) or clamp(beta_scale exp(r_mid - r_long)).
  bool perturb = true;
  double tau_mid = 100.0, tau_long = 1000.0, mu = 0.1, beta_scale = 1.0;
  double beta_min = 1e-3, beta_max = 1e3, log_min = 0.0, log_max = 0.0;  // log_* = log_scalar(beta_*)
  std::int64_t hold = 100;
};

/// Every lane's state (pointers into arrays of `lanes` entries owned by the batch).
struct SoftmaxLanes {
  std::size_t lanes = 0;
  double* q = nullptr;                  // the Q tables, lane after lane
  const std::int64_t* table = nullptr;  // every layout's moves: next * 4 + event
  const std::int64_t* base = nullptr;   // where lane l's Q table starts in q
  std::int64_t* row = nullptr;          // where its state's row starts in q
  std::int64_t* tab = nullptr;          // where its epoch's layout starts in table
  std::int64_t* steps = nullptr;        // steps taken in the epoch
  std::int64_t* done = nullptr;         // after a step: 0, 1 (capped) or 2 (reached the goal)
  double* level = nullptr;              // f (frustration) or T (annealed)
  double* slow = nullptr;               // g (frustration with two integrators)
  double* alpha = nullptr;
  double* f_sum = nullptr;  // sum of f over the epoch's steps
  // soc::RegimeClassifier's state, field by field.
  std::int64_t* regime = nullptr;
  double* previous = nullptr;
  std::int64_t* has_previous = nullptr;
  std::int64_t* above_frustrated = nullptr;
  std::int64_t* above_helpless = nullptr;
  std::int64_t* in_elation = nullptr;
  std::array<std::int64_t*, 4> in_regime{};  // steps of the epoch spent in each regime
  std::array<double*, 4> current{};          // Q(s, a) of the lane's state s, a = 0..3
  double* epsilon = nullptr;  // VDBE: epsilon(s), lane after lane; lane l's state s at row / 4
  // The meta-learners: b, the perturbation s, the running averages, steps s has been held, and
  // whether a new s is due (drawn by the scalar part, from the lane's stream, before the step).
  double* b = nullptr;
  double* perturbation = nullptr;
  double* r_mid = nullptr;
  double* r_long = nullptr;
  std::int64_t* held = nullptr;
  std::int64_t* due = nullptr;
  // Between the step's two phases (maze_engine.cpp): the action, and VDBE's epsilon(s).
  std::int64_t* action = nullptr;
  double* epsilon_at = nullptr;
  double* tau = nullptr;  // when not null (a traced batch): each lane's temperature of the step
  PhiloxBatch* streams = nullptr;
};

}  // namespace soc::engine::detail
