#pragma once
// One run of an agent on the changing maze, stepped by the one-step API (soc::MazeEnv and the
// agent's act/observe): what the engine's lanes compute (maze_engine.hpp), in its readable form,
// and the run records both write.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "soc/agents/catalogue.hpp"
#include "soc/core/random.hpp"
#include "soc/core/regime.hpp"
#include "soc/envs/maze.hpp"

namespace soc {

/// What steps an experiment's maze runs ([run] engine): the engine's float lanes ("float", the
/// default: 16 lanes per AVX-512 vector for the agents with a float kernel, the others in double
/// lanes), its double lanes ("double") or the one-step reference loop ("reference").
enum class EngineKind { kLanes, kFloatLanes, kReference };

/// One run of one agent: per epoch, the steps recorded (cap + 1 when capped),
/// and for frustration agents the mean frustration over the epoch's steps and
/// the regime it spent most steps in.
struct MazeRun {
  std::vector<int> steps;
  std::vector<double> frustration_mean;  ///< empty for agents without frustration
  std::vector<Regime> regime;            ///< empty for agents without frustration
};

/// One step of a traced run (trace.csv): the agent in `state` took `action` at `temperature`
/// (NaN for an agent without one), the move's outcome was `event`, after which the agent's frustration
/// was `frustration` and its regime `regime` (NaN and -1 for agents without frustration).
/// `epoch` counts from 1, `step` from 1 within the epoch; a state is row * cols + col.
struct MazeTraceStep {
  int epoch = 0;
  int step = 0;
  int state = 0;
  int action = 0;
  MazeEvent event = MazeEvent::kMove;
  double frustration = 0.0;
  double temperature = 0.0;
  int regime = -1;
};

/// One run of any agent on a schedule with the given stream, stepped by the one-step API
/// (soc::MazeEnv and the agent's act/observe): the engine's reference, and what it runs for the
/// agents it has no lanes for (soc::engine::run_maze_jobs).
/// With `trace`, every step is appended to it.
MazeRun run_maze_once(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                      const NamedAgent& agent, Rng rng, std::vector<MazeTraceStep>* trace = nullptr);

/// The most steps a continuing run may have (an epoch of it is counted in an int).
inline constexpr std::int64_t kMaxContinuingSteps = 1'000'000'000;

/// One run of the continuing protocol (Sutton & Barto 2018, Examples 8.2 and 8.3): `steps` agent
/// steps in all, each epoch from the start to the goal with no cap, the next epoch at once, the
/// layouts switching by the schedule's switch_after_steps (or by nothing: one layout). The run
/// records the epochs that reached the goal (steps: their lengths, in order, so the k-th goal
/// falls at step steps[0] + ... + steps[k-1]); the epoch the run ends in is not recorded. With
/// `trace`, every step is appended to it.
MazeRun run_maze_continuing(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t steps,
                            const NamedAgent& agent, Rng rng, std::vector<MazeTraceStep>* trace = nullptr);

/// Epochs after `switch_after` until the first epoch e from which every `window`-epoch window
/// (e..e+window-1, e+1..e+window, ...) has a mean <= factor x shortest, or nullopt for never
/// (`soc compare`'s recovery and the maze's recovery_epochs in runs.csv).
std::optional<int> recovery_epochs(std::span<const int> steps, int switch_after, double shortest, int window = 5,
                                   double factor = 1.5);

}  // namespace soc
