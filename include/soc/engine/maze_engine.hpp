#pragma once
// The lockstep maze engine: a batch of independent runs of one agent on the changing maze,
// stepped together, one run per lane, with the lanes' state in arrays (structure of arrays).
//
//   const soc::engine::MazeTables maze(config.schedule, config.cap, config.rewards, config.epochs);
//   const soc::engine::MazeAgent agent = soc::engine::maze_agent(named.spec).value();
//   std::vector<std::uint64_t> runs(100);
//   std::iota(runs.begin(), runs.end(), 0);
//   std::vector<soc::MazeRun> out = soc::engine::run_maze_engine(
//       maze, agent, {.seed = 0, .experiment = "maze", .agent = named.name}, runs,
//       {.width = 16, .threads = 2});
//
// What a run computes is what soc::run_maze_once computes (maze_run.hpp),
// with the engine's random streams (Philox4x32-10, random.hpp) and exponential (exp_scalar,
// exp.hpp) in place of PCG64 and glibc's exp: a new sequence of runs with the same distribution,
// not the same numbers. A run's output depends only on its stream key, soc::stream_key(seed,
// experiment, agent, run), and the configuration: never on the batch width, the Highway target,
// the thread count, the lane it ran in or which runs shared its batch
// (tests/engine/maze_engine_test.cpp checks all five, bit for bit).
//
// Lanes. A batch has W lanes (any W >= 1). Lane l holds one run: its Q table (states x 4 doubles,
// contiguous, lane after lane), position, step in the epoch, epoch, temperature or frustration
// state, regime classifier, per-epoch accumulators and its Philox stream (entry l of a
// PhiloxBatch: key, words drawn, spare word; the counter starts at 0 for each run). A lane whose
// run ends takes the next run of the batch's queue (at once, or, for the agents that draw one word
// per step, at the next even batch step, so that one Philox block serves two steps of a whole
// vector), so lanes idle only at the end of the queue and for at most one step between runs. Lanes never read each other's state; the lockstep only shares the dispatched vector
// calls of a step.
//
// One step of the Q-softmax agents, per lane, is this sequence of IEEE operations (the
// definition; width 1 and width W execute exactly it):
//   tau      = the lane's temperature (below);        inv = 1 / tau
//   m        = q0; m = q1 > m ? q1 : m; ... (q_i the row of the lane's state, in action order)
//   x_i      = (q_i - m) * inv                         for i = 0..3
//   w_i      = 1 if q_i == m, else 0 if x_i < -38, else exp_scalar(x_i)
//   total    = ((w0 + w1) + w2) + w3
//   u        = the lane's next uniform (53 bits, one Philox word) * total
//   a        = the number of c_k = w0 + ... + w_k, k = 0..2, with c_k <= u; then while a > 0 and
//              w_a == 0, a = a - 1
// Times 1/tau rather than a division per action, and the two shortcuts of docs/model.md 2.1
// (the maximum weighs exactly 1 even when 1/tau overflows; a weight below e^-38 of the maximum
// is 0), as soc::softmax_sample. Then the maze moves, the backup is
//   target = r if the move reached the goal, else r + gamma * max_b Q(s', b) (max as above)
//   Q(s, a) = Q(s, a) + alpha * (target - Q(s, a))
// and the temperature advances:
//   constant     tau = value
//   annealed     tau = max(floor, T), T = tau0 at the start of a run, T = T * decay after each
//                step while T > floor (the clock runs over all epochs)
//   frustration  f = keep * f + gain * A_o (keep = exp_scalar(-L dt), gain = -expm1_scalar(-L dt) / L,
//                dt when L = 0; Euler: 1 - L dt and dt), the lane's regime classifier fed f
//                (soc::RegimeClassifier::update), and tau = min(max(floor, scale * f), DBL_MAX);
//                with learning_rate = "frustration", alpha = alpha0 * clamp(1 - exp_scalar(-f / k),
//                0, 1). The signal's variants (soc::SignalParams): the integrator is fed
//                x = A_o - w * (target - Q(s, a)) when w = prediction_error != 0 (Q(s, a) before
//                the backup); f = minimum where f < minimum when a minimum is set; with slow_leak a
//                second integrator g = keep' * g + gain' * x (clamped alike, starting at f0 * L / L'), and
//                f - (L'/L) g in place of f for tau, alpha, the classifier and the epoch's mean. (soc_core computes E_f with std::expm1, whose glibc implementation is
//                chosen by CPU; the engine's own exponential keeps the bits the same everywhere.
//                The two differ by about 1e-16 in absolute terms.)
//
// The other agents, per lane:
//   epsilon-greedy  one uniform; if it is below epsilon, a = below(4), else the greedy action:
//                   the first of the maximal values in action order, or, with t > 1 of them,
//                   the below(t)-th (soc::greedy_action); then the backup above.
//   VDBE-Softmax    one uniform against epsilon(s); below it, the softmax draw above at the
//                   spec's tau (a second uniform), else the greedy action as above; after the
//                   backup, x = exp_scalar(-|Q_new - Q_old| / sigma), f = (1 - x) / (1 + x),
//                   epsilon(s) = (1/4) f + (3/4) epsilon(s).
//   meta-learners   every `hold` steps (and before the first) s = noise * a standard normal
//                   (Marsaglia's polar method, the first deviate of each accepted pair, with the
//                   engine's log_scalar, log.hpp); beta = clamp(exp_scalar(b + s), beta_min,
//                   beta_max) (the deterministic variant: beta_scale * exp_scalar(r_mid -
//                   r_long)), the softmax draw above at tau = 1 / beta; after the backup
//                   r_mid += (r - r_mid) / tau_mid, r_long likewise, and b = clamp(b + mu (r_mid -
//                   r_long) s, log_scalar(beta_min), log_scalar(beta_max)), as soc::MetaAgent.
//
// What is vectorised: the whole step of every agent above. One dispatched call per batch step
// (softmax_step_target in maze_engine.cpp) runs it on vectors of lanes, in two phases over all
// the batch's vectors: first the draws (the Q row of the lane's state, kept from the previous
// step's gather of the next row; maximum, 1/tau, the exponentials (skipped for a vector in which
// no lane needs one: every weight 1 or 0), weights, Philox uniforms, inverse CDF; the explore
// uniform and the greedy choice with its tie draw, masked to the lanes that draw), then the move
// (gathered from the layout's table), the backup (the next row gathered, the new Q(s, a)
// scattered) and every update (temperature, integrator, learning rate, regime classifier,
// epsilon(s), the meta-learners' averages and b), each scalar operation of the definitions one
// vector operation, each conditional a select. The masked draws give each lane exactly the words
// its definition draws. Only the ends of epochs and runs (results, refills) and the
// meta-learners' normal deviates are scalar, for the lanes the step flags. exp_vector gives
// exp_scalar's bits on every lane of every target, the uniforms are PhiloxStream's, and the rest
// is IEEE arithmetic, comparisons and integer counts, so which target ran and which lanes shared
// a vector changes nothing. bench/README.md has the measurements and what bounds them.
//
// Dyna-Q+ (soc::DynaSpec) is not run in lanes: each real step makes `planning` (10) simulated
// backups, each drawing a visited state and one of its tried actions from per-run lists of
// varying length, so its step is about 20 random draws and scattered model reads, scalar in any
// layout. In lanes it would be that same scalar code with a Philox word per draw (5 ns, against
// PCG64's 1.9 ns: bench/README.md), slower than the one-step loop. run_maze_jobs steps it with
// soc::run_maze_once (Stepper::kReference); its runs depend on (seed, experiment, agent, run)
// alone as well.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "soc/agents/catalogue.hpp"
#include "soc/engine/maze_run.hpp"
#include "soc/envs/maze.hpp"

namespace soc {
class Progress;
}

namespace soc::engine {

/// The maze schedule as the engine steps it: one transition table per layout, built once and
/// shared read-only by every lane and thread.
class MazeTables {
 public:
  /// Validates as soc::MazeEnv does (soc::ConfigError, std::invalid_argument).
  MazeTables(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs);

  [[nodiscard]] int states() const noexcept { return states_; }
  [[nodiscard]] int cap() const noexcept { return cap_; }
  [[nodiscard]] int epochs() const noexcept { return epochs_; }
  [[nodiscard]] double reward(int event) const noexcept {
    return rewards_[static_cast<std::size_t>(event)];
  }
  /// Every layout's transitions as codes next * 4 + event (next: the cell the action leads to,
  /// the same cell for a bump; event: soc::MazeEvent), [layout][state * 4 + action] layout after
  /// layout (the vector step gathers from it), and where the layout of epoch `e` (0-based)
  /// starts in it.
  [[nodiscard]] const std::int64_t* codes() const noexcept { return codes_.data(); }
  [[nodiscard]] std::int64_t code_offset(int e) const noexcept {
    return static_cast<std::int64_t>(layout_of_epoch_[static_cast<std::size_t>(e)] *
                                     static_cast<std::size_t>(states_) * kMazeActions);
  }
  /// The start cell of the layout in force at epoch `e` (0-based).
  [[nodiscard]] std::int32_t start(int e) const noexcept {
    return starts_[layout_of_epoch_[static_cast<std::size_t>(e)]];
  }

 private:
  int states_ = 0;
  int cap_ = 0;
  int epochs_ = 0;
  std::array<double, kMazeEvents> rewards_{};
  std::vector<std::int64_t> codes_;           // per layout, concatenated
  std::vector<std::int32_t> starts_;          // per layout
  std::vector<std::size_t> layout_of_epoch_;  // per epoch, 0-based
};

/// The agents the engine runs.
using MazeAgent = std::variant<QSoftmaxSpec, EpsilonGreedySpec, VdbeSpec, MetaSpec>;
/// The engine's form of an agent of the configuration, or nullopt for the one it does not run
/// (Dyna-Q+, below).
std::optional<MazeAgent> maze_agent(const AgentSpec& spec);

/// What a run's stream key is made of, with the run index: soc::stream_key(seed, experiment,
/// agent, run).
struct RunStreams {
  std::uint64_t seed = 0;
  std::string_view experiment;  ///< the experiment whose runs these are, e.g. soc maze's "maze"
  std::string_view agent;
};

struct EngineOptions {
  std::size_t width = 16;         ///< lanes per batch, >= 1 (bench/README.md: 16 is the fastest)
  int threads = 1;                ///< as soc::parallel_for (0 = every core)
  std::size_t runs_per_task = 0;  ///< runs per thread-pool task; 0 = 4 * width
  /// Step every run with the one-step API instead (soc::run_maze_once: soc::MazeEnv, the
  /// agents, PCG64 streams, glibc's exp): the readable reference the engine is checked against.
  /// Its runs are other runs (another generator), from the same distribution.
  bool reference = false;
};

/// The options soc maze and soc compare run the engine with, and record in the manifest.
inline EngineOptions experiment_engine_options(bool reference, int threads) {
  return {.threads = threads, .reference = reference};
}

/// How a run of an agent is stepped: by the engine's lanes, or by the one-step loop
/// (soc::run_maze_once), for the agents the engine does not run (Dyna-Q+) or on request.
enum class Stepper { kLanes, kReference };
[[nodiscard]] Stepper stepper_of(const AgentSpec& spec, const EngineOptions& options);
[[nodiscard]] const char* stepper_name(Stepper s) noexcept;  ///< "lanes", "reference"

/// One group of runs for run_maze_jobs: one agent on one changing maze, the runs with these
/// stream keys (soc::stream_key), results into `out` (out.size() == keys.size()). Every pointer
/// must outlive the call.
struct MazeJob {
  const MazeSchedule* schedule = nullptr;
  int cap = 5000;
  const MazeRewards* rewards = nullptr;
  int epochs = 140;
  const NamedAgent* agent = nullptr;
  std::span<const std::uint64_t> keys;
  std::span<MazeRun> out;
};

/// Every job's runs on one thread pool: tasks of options.runs_per_task consecutive runs of one
/// job, job after job, each a batch of lanes (or, for Stepper::kReference, runs one at a time
/// through soc::run_maze_once with the stream soc::Rng(key)). Every run is written to its own
/// slot, so nothing depends on the thread count; `progress` advances by the runs finished.
/// Configuration errors (soc::ConfigError, std::invalid_argument) are thrown before any run
/// starts.
void run_maze_jobs(std::span<const MazeJob> jobs, const EngineOptions& options,
                   Progress* progress = nullptr);

/// Run `run` of `job` again, stepped as run_maze_jobs steps it (so the result is the same run,
/// byte for byte), with every step appended to `trace`: the lanes in a batch of one lane, the
/// reference stepper through soc::run_maze_once.
MazeRun trace_maze_run(const MazeJob& job, std::size_t run, const EngineOptions& options,
                       std::vector<MazeTraceStep>& trace);

/// The manifest's record of what stepped the runs: {"stepper": {agent: "lanes" | "reference"},
/// "target": the Highway target (dispatch_target_name), "width": lanes per batch}. Results do
/// not depend on the target or the width; they are recorded for the speed.
nlohmann::json engine_record(std::span<const NamedAgent> agents, const EngineOptions& options);

/// The runs with these stream keys in one batch of `width` lanes, on the calling thread:
/// out[i] is the run of keys[i] (out.size() == keys.size()). Throws std::invalid_argument for
/// an invalid agent or width 0.
/// With `stop`, the batch checks it every 4096 steps and throws soc::Cancelled once it is set (soc.run's
/// Ctrl-C: a batch of capped runs takes a second and more).
void run_maze_lanes(const MazeTables& maze, const MazeAgent& agent,
                    std::span<const std::uint64_t> keys, std::size_t width, std::span<MazeRun> out,
                    const std::atomic<bool>* stop = nullptr);

/// Runs `runs` (run indices) of one agent on a thread pool, each task a batch of
/// options.runs_per_task consecutive runs written to their own slots: result[i] is run
/// runs[i], whatever the thread count.
std::vector<MazeRun> run_maze_engine(const MazeTables& maze, const MazeAgent& agent,
                                     const RunStreams& streams, std::span<const std::uint64_t> runs,
                                     const EngineOptions& options = {});

}  // namespace soc::engine
