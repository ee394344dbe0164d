#pragma once
// The lane state of the vectorised Q-softmax step (maze_engine.cpp), shared between the part of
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

/// What every lane of a batch shares: the agent's constants and the maze's.
struct SoftmaxConstants {
  int kind = 0;                   // 0 constant, 1 annealed, 2 frustration (a controller)
  double value = 1.0;             // constant: tau
  double floor = 0.0;             // annealed, frustration
  double decay = 1.0;             // annealed
  double scale = 1.0;             // frustration: tau = min(max(floor, scale * f), DBL_MAX)
  double keep = 1.0, gain = 1.0;  // frustration: f = keep * f + gain * A_o
  bool scale_learning = false;    // learning_rate = "frustration"
  double alpha0 = 1.0, k = 2.0;   // alpha = alpha0 * clamp(1 - exp(-f / k), 0, 1)
  double gamma = 0.99;
  std::array<double, 3> reward{};   // by soc::MazeEvent
  std::array<double, 3> outcome{};  // A_o by soc::MazeEvent
  std::int64_t cap = 1;
  RegimeParams regimes{};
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
  PhiloxBatch* streams = nullptr;
};

}  // namespace soc::engine::detail
