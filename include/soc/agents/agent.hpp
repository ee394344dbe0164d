#pragma once
// The interface every tabular agent offers to an experiment:
//
//   agent.reset();                                  // a fresh run
//   int a = agent.act(s, rng);
//   agent.observe({s, a, r, s2, terminated, event});
//
// The event index (e.g. soc::MazeEvent) selects the outcome A_o an agent with frustration is fed.
// The agents themselves are in the catalogue (catalogue.hpp), one header each.
#include <cstdint>
#include <limits>
#include <optional>

#include "soc/agents/q_table.hpp"
#include "soc/core/random.hpp"
#include "soc/core/regime.hpp"

namespace soc {

struct Transition {
  int state = 0;
  int action = 0;
  double reward = 0.0;
  int next_state = 0;
  bool terminated = false;
  int event = 0;  ///< the environment's event index (outcome lookup)
};

class Agent {
 public:
  virtual ~Agent() = default;
  /// Forgets everything learned: the start of a run.
  virtual void reset() = 0;
  /// The start of an episode (a maze epoch); only the per-epoch annealing clock uses it.
  virtual void start_epoch() {}
  virtual int act(int state, Rng& rng) = 0;
  virtual void observe(const Transition& t) = 0;
  /// The temperature the next action will use.
  [[nodiscard]] virtual double temperature() const = 0;
  /// Frustration level, or NaN for agents without frustration.
  [[nodiscard]] virtual double frustration() const { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] virtual std::optional<Regime> regime() const { return std::nullopt; }
  /// The action values learned so far (every agent of soc is tabular).
  [[nodiscard]] virtual const QTable& q() const noexcept = 0;
};

inline constexpr int kMaxEvents = 8;

}  // namespace soc
