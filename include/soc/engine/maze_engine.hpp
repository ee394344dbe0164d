#pragma once
// The lockstep maze engine: a batch of independent runs of one agent on the changing maze,
// stepped together, one run per lane, with the lanes' state in arrays (structure of arrays).
//
//   const soc::engine::MazeTables maze(config.schedule, config.cap, config.rewards, config.epochs);
//   std::vector<std::uint64_t> runs(100);
//   std::iota(runs.begin(), runs.end(), 0);
//   std::vector<soc::MazeRun> out = soc::engine::run_maze_engine(
//       maze, named.spec, {.seed = 0, .experiment = "maze", .agent = named.name}, runs,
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
// contiguous, lane after lane), position, step in the epoch, epoch, its kernel's state (e.g. the
// temperature, the integrator, the regime classifier, per-epoch accumulators) and its Philox stream (entry l of a
// PhiloxBatch: key, words drawn, spare word; the counter starts at 0 for each run). A lane whose
// run ends takes the next run of the batch's queue (at once, or, for the agents that draw one word
// per step, at the next even batch step, so that one Philox block serves two steps of a whole
// vector), so lanes idle only at the end of the queue and for at most one step between runs.
// Lanes never read each other's state; the lockstep only shares the dispatched vector calls of a
// step.
//
// One step, per lane, is the agent's choice, the maze's move and the Q backup, then the agent's
// own updates. Every agent type with a lane kernel (soc/engine/lanes.hpp) defines its choice and
// its updates in its own <name>-inl.hpp beside its header in agents/, the sequence of IEEE
// operations width 1 and width W execute exactly. Where the choice is a softmax draw at
// temperature tau (the shared step's softmax_choice, lane_step-inl.hpp) it is:
//   inv      = 1 / tau
//   m        = q0; m = q1 > m ? q1 : m; ... (q_i the row of the lane's state, in action order)
//   x_i      = (q_i - m) * inv                         for i = 0..3
//   w_i      = 1 if q_i == m, else 0 if x_i < -38, else exp_scalar(x_i)
//   total    = ((w0 + w1) + w2) + w3
//   u        = the lane's next uniform (53 bits, one Philox word) * total
//   a        = the number of c_k = w0 + ... + w_k, k = 0..2, with c_k <= u; then while a > 0 and
//              w_a == 0, a = a - 1
// Times 1/tau rather than a division per action, and the two shortcuts of docs/model.md 2.1
// (the maximum weighs exactly 1 even when 1/tau overflows; a weight below e^-38 of the maximum
// is 0), as soc::softmax_sample. A greedy choice (greedy_choice) is the first of the maximal
// values in action order, or, with t > 1 of them, the below(t)-th (soc::greedy_action). Then the
// maze moves, and the backup is
//   target = r if the move reached the goal, else r + gamma * max_b Q(s', b) (max as above)
//   Q(s, a) = Q(s, a) + alpha * (target - Q(s, a))
//
// What is vectorised: the whole step. One dispatched call per batch step (lane_step<K>) runs it on
// vectors of lanes, in two phases over all the batch's vectors: first the draws (the Q row of the
// lane's state, kept from the previous step's gather of the next row; the kernel's choice: its
// temperature, the exponentials (skipped for a vector in which no lane needs one: every weight 1
// or 0), Philox uniforms, inverse CDF, masked to the lanes that draw), then the move (gathered
// from the layout's table), the backup (the next row gathered, the new Q(s, a) scattered) and
// the kernel's updates, each scalar operation of the definitions one vector operation, each
// conditional a select. The masked draws give each lane exactly the words its definition draws.
// Only the ends of epochs and runs (results, refills) and what a kernel's scalar part does for
// the lanes the step flags (for instance a normal deviate) are scalar. exp_vector gives
// exp_scalar's bits on every lane of every target, the uniforms are PhiloxStream's, and the rest
// is IEEE arithmetic, comparisons and integer counts, so which target ran and which lanes shared
// a vector changes nothing. bench/README.md has the measurements and what bounds them.
//
// An agent type without a lane kernel (the model-based ones: their step makes simulated backups
// from per-run lists of varying length, scalar in any layout) runs in the reference stepper,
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
  /// The continuing protocol (soc::run_maze_continuing): `steps` steps a run, no cap, the layouts
  /// switching by the schedule's switch_after_steps.
  MazeTables(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t steps);

  [[nodiscard]] int states() const noexcept { return states_; }
  [[nodiscard]] int cap() const noexcept { return cap_; }
  /// Epochs of a run; for the continuing protocol, the most a run can have.
  [[nodiscard]] int epochs() const noexcept { return epochs_; }
  /// Steps of a continuing run; 0 for the epoch protocol.
  [[nodiscard]] std::int64_t run_steps() const noexcept { return run_steps_; }
  /// The continuing protocol: the layout in force after `steps` steps of the run, and the step
  /// after `steps` at which an epoch must stop (the next switch, or the run's end).
  [[nodiscard]] std::size_t layout_after_steps(std::int64_t steps) const noexcept;
  [[nodiscard]] std::int64_t next_stop(std::int64_t steps) const noexcept;
  /// Where layout `layout`'s codes start, and its start cell.
  [[nodiscard]] std::int64_t layout_offset(std::size_t layout) const noexcept {
    return static_cast<std::int64_t>(layout * static_cast<std::size_t>(states_) * kMazeActions);
  }
  [[nodiscard]] std::int32_t layout_start(std::size_t layout) const noexcept { return starts_[layout]; }
  /// The layout of epoch `e` (0-based) of the epoch protocol.
  [[nodiscard]] std::size_t layout_of_epoch(int e) const noexcept {
    return layout_of_epoch_[static_cast<std::size_t>(e)];
  }
  [[nodiscard]] double reward(int event) const noexcept {
    return rewards_[static_cast<std::size_t>(event)];
  }
  /// Every layout's transitions as codes next * 4 + event (next: the cell the action leads to,
  /// the same cell for a bump; event: soc::MazeEvent), [layout][state * 4 + action] layout after
  /// layout (the vector step gathers from it; layout_offset says where each starts).
  [[nodiscard]] const std::int64_t* codes() const noexcept { return codes_.data(); }
  /// The same codes as Int (std::int64_t for the double lanes, std::int32_t for the float lanes).
  template <class Int>
  [[nodiscard]] const Int* codes_as() const noexcept {
    if constexpr (sizeof(Int) == 8) {
      return codes_.data();
    } else {
      return codes32_.data();
    }
  }
  [[nodiscard]] std::size_t code_count() const noexcept { return codes_.size(); }

 private:
  void build(const MazeSchedule& schedule);

  int states_ = 0;
  int cap_ = 0;
  int epochs_ = 0;
  std::int64_t run_steps_ = 0;
  std::vector<std::int64_t> switch_steps_;    // the continuing protocol's
  std::array<double, kMazeEvents> rewards_{};
  std::vector<std::int64_t> codes_;           // per layout, concatenated
  std::vector<std::int32_t> codes32_;         // the same
  std::vector<std::int32_t> starts_;          // per layout
  std::vector<std::size_t> layout_of_epoch_;  // per epoch, 0-based
};

/// Whether agents of this spec's type run in lanes: whether the type has a lane kernel (the
/// catalogue's list, soc/agents/catalogue.hpp). The others run in the reference stepper.
[[nodiscard]] bool has_lane_kernel(const AgentSpec& spec);

/// The float lanes' indices are 32-bit: a batch of `lanes` lanes on this maze must have fewer
/// than 2^31 Q values and the maze fewer than 2^31 transitions; soc::ConfigError otherwise (a
/// configuration the float lanes cannot run, which names the double lanes). run_maze_jobs checks
/// it before any run starts. (A run's step counts are 32-bit too: an epoch has at most the cap,
/// below 2^31, and the regime classifier's counts of consecutive steps saturate at 2^31 - 1.)
void check_float_lanes(const MazeTables& maze, std::size_t lanes);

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
  /// Step the agents that have a float lane kernel (q-softmax, epsilon-greedy, vdbe) in float
  /// lanes: Q values, temperatures and frustration in float, 16 lanes per AVX-512 vector, with
  /// xoshiro128++ streams (xoshiro.hpp) and the float exponential (exp_scalar_f32). Other runs
  /// than the double lanes' (another generator, float rounding), with the same determinism
  /// contract; the other agents stay in double lanes. The experiments' default ([run] engine =
  /// "float"); the library's default stays the double lanes, which the oracle tests check bit for
  /// bit (tests/engine/oracle).
  bool float_lanes = false;
};

/// The options soc maze, compare and continuing run the engine with, and record in the manifest.
inline EngineOptions experiment_engine_options(EngineKind kind, int threads) {
  return {.threads = threads, .reference = kind == EngineKind::kReference, .float_lanes = kind == EngineKind::kFloatLanes};
}

/// How a run of an agent is stepped: by the engine's double or float lanes, or by the one-step
/// loop (soc::run_maze_once), for the agents without a lane kernel or on request.
enum class Stepper { kLanes, kFloatLanes, kReference };
[[nodiscard]] Stepper stepper_of(const AgentSpec& spec, const EngineOptions& options);
[[nodiscard]] const char* stepper_name(Stepper s) noexcept;  ///< "double lanes", "float lanes", "reference"

/// One group of runs for run_maze_jobs: one agent on one changing maze, the runs with these
/// stream keys (soc::stream_key), results into `out` (out.size() == keys.size()). Every pointer
/// must outlive the call.
struct MazeJob {
  const MazeSchedule* schedule = nullptr;
  int cap = 5000;
  const MazeRewards* rewards = nullptr;
  int epochs = 140;
  /// > 0: the continuing protocol instead (soc::run_maze_continuing), `steps` steps a run; cap
  /// and epochs are not used.
  std::int64_t steps = 0;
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
/// an invalid agent, an agent without a lane kernel, or width 0.
/// With `stop`, the batch checks it every 4096 steps and throws soc::Cancelled once it is set (soc.run's
/// Ctrl-C: a batch of capped runs takes a second and more).
/// With `float_lanes`, an agent with a float lane kernel runs in float lanes (EngineOptions).
void run_maze_lanes(const MazeTables& maze, const AgentSpec& agent,
                    std::span<const std::uint64_t> keys, std::size_t width, std::span<MazeRun> out,
                    const std::atomic<bool>* stop = nullptr, bool float_lanes = false);

/// Runs `runs` (run indices) of one agent on a thread pool, each task a batch of
/// options.runs_per_task consecutive runs written to their own slots: result[i] is run
/// runs[i], whatever the thread count.
std::vector<MazeRun> run_maze_engine(const MazeTables& maze, const AgentSpec& agent,
                                     const RunStreams& streams, std::span<const std::uint64_t> runs,
                                     const EngineOptions& options = {});

}  // namespace soc::engine
