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
#include <span>
#include <string>
#include <string_view>
#include <vector>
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

  /// A checkpoint: everything reset() clears and act()/observe() change, as numbers (counts and
  /// flags exactly; every one within 2^53). An agent of the same spec and sizes that restore()s it
  /// continues exactly as this one would (Python's pickle and copy). Take it between steps, after
  /// observe(): the stream an act() draws with is the caller's, not the agent's, and a model-based
  /// agent plans in observe() with the stream of the act() before it.
  [[nodiscard]] virtual std::vector<double> state() const = 0;
  /// Throws std::invalid_argument naming what is wrong (the length, a value out of its range), and
  /// then leaves the agent as it was.
  virtual void restore(std::span<const double> state) = 0;
};

/// Reads a checkpoint (Agent::state) back, value by value, with the checks restore() promises.
class StateReader {
 public:
  StateReader(std::span<const double> state, std::string_view who) : state_(state), who_(who) {}
  /// The next value, finite.
  double real(std::string_view what);
  /// The next value, an integer in [low, high].
  std::int64_t integer(std::string_view what, std::int64_t low, std::int64_t high);
  bool flag(std::string_view what) { return integer(what, 0, 1) != 0; }
  /// The next out.size() values, finite.
  void reals(std::string_view what, std::span<double> out);
  /// Throws unless every value was read.
  void finish() const;

 private:
  double next(std::string_view what);
  std::span<const double> state_;
  std::size_t at_ = 0;
  std::string who_;
};

inline constexpr int kMaxEvents = 8;

}  // namespace soc
