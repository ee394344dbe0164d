#pragma once
// The engine test's oracle: one run of an agent on the changing maze, written here from the
// equations (docs/model.md, maze_engine.hpp and each lane kernel's definition) without the
// engine's kernels, one scalar step after another. The maze, the backup and the epoch records
// are here (oracle.cpp); each agent type's choice and updates are in a file of their own,
// oracle_<name>.cpp, which registers it under the type's name (OpenSpiel's registration by the
// game's own file). The engine test checks that every type with a lane kernel has one.
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "soc/agents/catalogue.hpp"
#include "soc/core/regime.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/engine/random.hpp"
#include "soc/envs/maze.hpp"

namespace soc::engine::test {

/// A step as the oracle's agents learn from it: after the backup of Q(state, action).
struct OracleStep {
  int state = 0;
  int action = 0;
  MazeEvent event = MazeEvent::kMove;
  double reward = 0.0;
  double target = 0.0;  // r at the goal, r + gamma max Q(s', .) otherwise
  double before = 0.0;  // Q(s, a) before the backup
  double after = 0.0;   // and after it
};

class OracleAgent {
 public:
  virtual ~OracleAgent() = default;
  /// The action in `state`, whose Q row is q[0..3].
  virtual int act(const double* q, int state, PhiloxStream& rng) = 0;
  /// After the backup.
  virtual void learn(const OracleStep& /*step*/) {}
  /// The learning rate of the next backup.
  [[nodiscard]] virtual double alpha() const = 0;
  virtual void start_epoch() {}
  /// Whether the run records a frustration mean and a regime per epoch, and those of the epoch
  /// just ended (of `steps` steps).
  [[nodiscard]] virtual bool records_frustration() const { return false; }
  [[nodiscard]] virtual double epoch_mean(int /*steps*/) const { return 0.0; }
  [[nodiscard]] virtual Regime epoch_regime() const { return Regime::kControl; }
};

/// Makes the oracle of a spec of one type.
using OracleFactory = std::unique_ptr<OracleAgent> (*)(const AgentSpec& spec, int states);
/// Registers the oracle of the agent type named `type` (AgentType<Spec>::name); returns true, for
/// a namespace-scope initialiser in the oracle's file.
bool register_oracle(std::string_view type, OracleFactory factory);
/// Whether an agent type has an oracle.
bool has_oracle(std::string_view type);

/// One run of the agent on the maze with the stream of `key`: what the engine must give, bit for
/// bit.
MazeRun oracle_run(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                   const AgentSpec& spec, std::uint64_t key);

/// One run of the continuing protocol (soc::run_maze_continuing): `total` steps, back to the start
/// after each goal, the layout by the run's clock (schedule.switch_after_steps), the epochs that
/// reached the goal recorded.
MazeRun oracle_run_continuing(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t total,
                              const AgentSpec& spec, std::uint64_t key);

/// One run of an agent type with a float kernel (q-softmax, epsilon-greedy, vdbe) as the float
/// lanes define it (docs/model.md 6.3), in binary32 with the xoshiro128++ stream of `key`
/// (oracle_float.cpp): what the float lanes must give, bit for bit.
MazeRun float_oracle_run(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                         const AgentSpec& spec, std::uint64_t key);
/// The continuing protocol in float lanes, as oracle_run_continuing.
MazeRun float_oracle_run_continuing(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t total,
                                    const AgentSpec& spec, std::uint64_t key);

// The choices the agents share, as maze_engine.hpp defines them, in doubles with a PhiloxStream
// (the double lanes) or in floats with an Xoshiro128pp (the float lanes).
template <class T>
T max4(const T* q) {
  T m = q[0];
  for (int i = 1; i < 4; ++i) m = q[i] > m ? q[i] : m;
  return m;
}
/// The softmax draw at temperature tau (one uniform), with the engine's exponential in T.
template <class T, class Rng>
int softmax_draw(const T* q, T tau, Rng& rng) {
  const T mx = max4(q);
  const T inv = T(1) / tau;
  T w[4];
  for (int i = 0; i < 4; ++i) {
    const T x = (q[i] - mx) * inv;
    w[i] = q[i] == mx ? T(1) : x < T(-38) ? T(0) : exp_of(x);
  }
  const T total = ((w[0] + w[1]) + w[2]) + w[3];
  const T u = rng.uniform() * total;
  T cum = 0;
  int a = 0;
  for (int i = 0; i < 3; ++i) {
    cum += w[i];
    if (cum <= u) ++a;
  }
  while (a > 0 && w[a] == T(0)) --a;
  return a;
}
/// The greedy action, ties by below(ties).
template <class T, class Rng>
int greedy_draw(const T* q, Rng& rng) {
  const T best = max4(q);
  std::vector<int> ties;
  for (int i = 0; i < 4; ++i) {
    if (q[i] == best) ties.push_back(i);
  }
  return ties.size() == 1 ? ties[0] : ties[rng.below(static_cast<std::uint32_t>(ties.size()))];
}
/// Marsaglia's polar method, the first deviate of each accepted pair, with log_scalar.
double normal_deviate(PhiloxStream& rng);

}  // namespace soc::engine::test
