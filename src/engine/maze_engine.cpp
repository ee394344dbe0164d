// The lockstep maze engine (maze_engine.hpp): the batch step of every agent type with a lane
// kernel (lanes.hpp's contract; the shared step in lane_step-inl.hpp, each kernel in its agent's
// -inl file), compiled for every Highway target and dispatched once per batch, and the scalar
// bookkeeping of the epochs and runs (LaneBatch<K>, written once over the kernels).
//
// Only the per-target part is compiled per target; everything in the HWY_ONCE part is compiled
// once, for the baseline. Both do only exactly rounded IEEE operations and integer arithmetic
// (and exp_vector, exp_scalar's twin), so no part depends on the target's instructions.
#include "soc/engine/maze_engine.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <variant>

#include "soc/engine/lanes.hpp"
#include "soc/engine/random.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/maze_engine.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/lane_step-inl.hpp"
// The catalogue's lane kernels, per target.
#define SOC_LANE_KERNELS 1
#include "soc/agents/catalogue.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {

// The batch step in lanes of T of each type of soc::AgentSpec, by index: lane_step<K> for a type
// with kernel K in those lanes, nullptr for the others.
template <class Spec, class T>
constexpr LaneStepFunctionOf<T> step_function_of() {
  if constexpr (HasKernelOf<Spec, T>) {
    return &lane_step<typename KernelOf<Spec, T>::type>;
  } else {
    return nullptr;
  }
}

template <class T>
LaneStepFunctionOf<T> step_function_in(std::size_t type_index) {
  static constexpr auto kTable = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array<LaneStepFunctionOf<T>, sizeof...(I)>{
        step_function_of<std::variant_alternative_t<I, AgentSpec>, T>()...};
  }(std::make_index_sequence<std::variant_size_v<AgentSpec>>{});
  return kTable[type_index];
}
// Named per lane type for HWY_EXPORT.
LaneStepFunction lane_step_function(std::size_t type_index) { return step_function_in<double>(type_index); }
LaneStepFunctionOf<float> float_lane_step_function(std::size_t type_index) {
  return step_function_in<float>(type_index);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "soc/core/error.hpp"
#include "soc/core/random.hpp"
#include "soc/engine/dispatch.hpp"
#include "soc/core/parallel.hpp"
#include "soc/io/progress.hpp"

namespace soc::engine {

HWY_EXPORT(lane_step_function);
HWY_EXPORT(float_lane_step_function);

MazeTables::MazeTables(const MazeSchedule& schedule, int cap, const MazeRewards& rewards,
                       int epochs)
    : cap_(cap), epochs_(epochs), rewards_{rewards.move, rewards.bump, rewards.goal} {
  // soc::MazeEnv's checks (schedule, cap, rewards), so that both engines accept the same input.
  { const MazeEnv check(schedule, cap, rewards); }
  if (epochs < 1) throw std::invalid_argument(fmt::format("epochs must be >= 1, got {}", epochs));
  build(schedule);
  for (int e = 1; e <= epochs; ++e) layout_of_epoch_.push_back(schedule.layout_at(e));
}

MazeTables::MazeTables(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t steps)
    : run_steps_(steps), switch_steps_(schedule.switch_after_steps), rewards_{rewards.move, rewards.bump, rewards.goal} {
  if (steps < 1 || steps > kMaxContinuingSteps) {
    throw std::invalid_argument(fmt::format("a continuing run's steps must be in [1, {}], got {}", kMaxContinuingSteps, steps));
  }
  if (!schedule.switch_after.empty()) {
    throw std::invalid_argument("a continuing run's schedule switches by steps, not by epochs");
  }
  cap_ = static_cast<int>(steps);
  { const MazeEnv check(schedule, cap_, rewards); }
  build(schedule);
  // Every epoch but the one after a switch takes at least its layout's shortest path.
  int shortest = std::numeric_limits<int>::max();
  for (const MazeLayout& m : schedule.layouts) shortest = std::min(shortest, std::max(1, m.shortest_path()));
  epochs_ = static_cast<int>(steps / shortest + static_cast<std::int64_t>(switch_steps_.size()) + 1);
}

void MazeTables::build(const MazeSchedule& schedule) {
  states_ = schedule.layouts.front().cells();
  // As MazeEnv::build_table: a move that stays is a bump, a move onto the goal ends the epoch.
  for (const MazeLayout& m : schedule.layouts) {
    for (int s = 0; s < states_; ++s) {
      const Cell from = m.cell(s);
      for (int a = 0; a < kMazeActions; ++a) {
        const Cell to = m.target(from, static_cast<MazeAction>(a));
        const MazeEvent e = to == from       ? MazeEvent::kBump
                            : to == m.goal() ? MazeEvent::kGoal
                                             : MazeEvent::kMove;
        codes_.push_back(std::int64_t{m.index(to)} * 4 + static_cast<std::int64_t>(e));
        codes32_.push_back(static_cast<std::int32_t>(codes_.back()));
      }
    }
    starts_.push_back(m.index(m.start()));
  }
}

std::size_t MazeTables::layout_after_steps(std::int64_t steps) const noexcept {
  std::size_t i = 0;
  while (i < switch_steps_.size() && steps >= switch_steps_[i]) ++i;
  return i;
}

std::int64_t MazeTables::next_stop(std::int64_t steps) const noexcept {
  for (const std::int64_t s : switch_steps_) {
    if (s > steps) return std::min(s, run_steps_);
  }
  return run_steps_;
}

void check_float_lanes(const MazeTables& maze, std::size_t lanes) {
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  const std::uint64_t q = static_cast<std::uint64_t>(lanes) * static_cast<std::uint64_t>(maze.states()) * kMazeActions;
  if (q > kMax || maze.code_count() > kMax) {
    throw ConfigError(fmt::format(
        "float lanes: {} Q values in a batch of {} lanes or {} transitions exceed their 32-bit indices (2^31 - 1); "
        "use the double lanes ([run] engine = \"double\")",
        q, lanes, maze.code_count()));
  }
}

namespace {
template <class T>
bool has_kernel_in(const AgentSpec& spec) {
  return std::visit([](const auto& s) { return HasKernelOf<std::decay_t<decltype(s)>, T>; }, spec);
}
}  // namespace

bool has_lane_kernel(const AgentSpec& spec) { return has_kernel_in<double>(spec); }

namespace {

constexpr std::size_t kIdle = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kWaiting = kIdle - 1;  // takes the next run at the next even step (LaneBatch)

// The index of type S in soc::AgentSpec.
template <class S>
constexpr std::size_t type_index() {
  return []<std::size_t... I>(std::index_sequence<I...>) {
    std::size_t index = 0;
    ((std::is_same_v<S, std::variant_alternative_t<I, AgentSpec>> ? (index = I, true) : false) || ...);
    return index;
  }(std::make_index_sequence<std::variant_size_v<AgentSpec>>{});
}

// A batch of lanes of one agent with lane kernel K: the shared lane state in arrays and the
// kernel's own, stepped by the dispatched lane_step<K>; this class does what is left, the ends
// of epochs and runs, for the lanes the step flags, and the kernel's scalar hooks there.
template <class K>
class LaneBatch {
 public:
  using Spec = typename K::Spec;
  using T = typename K::Real;
  using Int = LaneInt<T>;

  LaneBatch(const MazeTables& maze, std::size_t lanes, std::span<const std::uint64_t> keys, std::span<MazeRun> out,
            const Spec& spec, std::vector<MazeTraceStep>* trace = nullptr)
      : trace_(trace),
        maze_(maze),
        keys_(keys),
        out_(out),
        lanes_(lanes),
        row_stride_(checked_stride(maze, lanes)),
        q_initial_(static_cast<T>(spec.q.initial)),
        fixed_alpha_(static_cast<T>(spec.q.alpha)),
        kernel_(spec, lanes, maze.states()),
        step_(step_function(type_index<Spec>())),
        // Philox computes two words a block: see end_run. xoshiro128++ has no blocks.
        aligned_(std::is_same_v<T, double> && kernel_.one_word_per_step()) {
    q_.assign(lanes * row_stride_, T(0));
    base_.resize(lanes);
    for (std::size_t l = 0; l < lanes; ++l) base_[l] = static_cast<Int>(l * row_stride_);
    for (auto* v : {&row_, &tab_, &steps_, &done_, &action_}) v->assign(lanes, 0);
    clock_.assign(lanes, 0);
    caps_.assign(lanes, static_cast<Int>(maze.cap()));
    for (auto* v : {&alpha_, &current_[0], &current_[1], &current_[2], &current_[3]}) v->assign(lanes, T(0));
    run_.assign(lanes, kIdle);
    epoch_.assign(lanes, 0);
    streams_.resize(lanes);
    s_ = {.lanes = lanes,
          .q = q_.data(),
          .table = maze.codes_as<Int>(),
          .base = base_.data(),
          .row = row_.data(),
          .tab = tab_.data(),
          .steps = steps_.data(),
          .caps = caps_.data(),
          .done = done_.data(),
          .alpha = alpha_.data(),
          .current = {current_[0].data(), current_[1].data(), current_[2].data(), current_[3].data()},
          .action = action_.data(),
          .tau = nullptr,
          .streams = &streams_,
          .gamma = static_cast<T>(spec.q.gamma),
          .reward = {static_cast<T>(maze.reward(0)), static_cast<T>(maze.reward(1)), static_cast<T>(maze.reward(2))}};
    if (trace_ != nullptr) {
      if (lanes != 1) throw std::invalid_argument("a traced batch has one lane");
      tau_.assign(lanes, T(0));
      s_.tau = tau_.data();
    }
  }

  void set_stop(const std::atomic<bool>* stop) noexcept { stop_ = stop; }

  void run() {
    for (std::size_t l = 0; l < lanes_; ++l) {
      ++active_;
      take(l);
    }
    while (active_ > 0) {
      const std::int64_t state_row = row_[0] - base_[0];  // a traced batch's one lane, before the step
      const bool flagged = step_(&kernel_, s_);
      ++batch_steps_;
      if (trace_ != nullptr && run_[0] != kIdle && run_[0] != kWaiting) record_step(state_row);
      if (stop_ != nullptr && (batch_steps_ & 4095) == 0 && stop_->load(std::memory_order_relaxed)) throw Cancelled();
      if (!flagged && waiting_ == 0) continue;
      for (std::size_t l = 0; l < lanes_; ++l) {
        if (run_[l] == kIdle) continue;
        if (run_[l] == kWaiting) {
          if (batch_steps_ % 2 == 0) {
            --waiting_;
            take(l);
          }
          continue;
        }
        if (done_[l] != 0) {
          end_epoch(l);
        } else {
          kernel_.after_step(l, s_);
        }
      }
    }
  }

 private:
  // A lane's Q table's size; the float lanes' bounds are checked first, before the kernel
  // allocates its own per-lane tables.
  static std::size_t checked_stride(const MazeTables& maze, std::size_t lanes) {
    if constexpr (!std::is_same_v<T, double>) check_float_lanes(maze, lanes);
    return static_cast<std::size_t>(maze.states()) * kMazeActions;
  }

  // The dispatched batch step of kernel K (lanes.hpp).
  static LaneStepFunctionOf<T> step_function(std::size_t type) {
    if constexpr (std::is_same_v<T, double>) {
      return HWY_DYNAMIC_DISPATCH(lane_step_function)(type);
    } else {
      return HWY_DYNAMIC_DISPATCH(float_lane_step_function)(type);
    }
  }

  // Lane l takes the next run of the queue, or goes idle (and keeps stepping its old state,
  // which nothing reads: its run is written, and no run comes after the queue's last).
  void take(std::size_t l) {
    if (next_ == keys_.size()) {
      run_[l] = kIdle;
      --active_;
      return;
    }
    const std::size_t r = next_++;
    run_[l] = r;
    streams_.seed(l, keys_[r]);
    std::fill_n(q_.begin() + static_cast<std::ptrdiff_t>(l * row_stride_), row_stride_, q_initial_);
    epoch_[l] = 0;
    clock_[l] = 0;
    start_epoch(l, continuing() ? maze_.layout_after_steps(0) : maze_.layout_of_epoch(0));
    alpha_[l] = fixed_alpha_;
    const auto epochs = static_cast<std::size_t>(maze_.epochs());
    MazeRun& o = out_[r];
    o.steps.assign(epochs, 0);
    o.frustration_mean.clear();
    o.regime.clear();
    kernel_.start_run(l, s_, o, epochs);
  }

  // The step lane 0 just took from the state whose Q row starts at `state_row`.
  void record_step(std::int64_t state_row) {
    const std::int64_t action = action_[0];
    const auto code = maze_.codes()[static_cast<std::size_t>(tab_[0] + state_row + action)];
    MazeTraceStep step{.epoch = epoch_[0] + 1,
                       .step = static_cast<int>(steps_[0]),
                       .state = static_cast<int>(state_row / kMazeActions),
                       .action = static_cast<int>(action),
                       .event = static_cast<MazeEvent>(code & 3)};
    kernel_.trace(0, static_cast<double>(tau_[0]), step);
    trace_->push_back(step);
  }

  [[nodiscard]] bool continuing() const noexcept { return maze_.run_steps() > 0; }

  // Lane l's epoch starts in `layout`; a continuing run's stops at the next switch or its end.
  void start_epoch(std::size_t l, std::size_t layout) {
    steps_[l] = 0;
    row_[l] = static_cast<Int>(base_[l] + Int{maze_.layout_start(layout)} * kMazeActions);
    for (std::size_t k = 0; k < kMazeActions; ++k) current_[k][l] = q_[static_cast<std::size_t>(row_[l]) + k];
    tab_[l] = static_cast<Int>(maze_.layout_offset(layout));
    if (continuing()) caps_[l] = static_cast<Int>(maze_.next_stop(clock_[l]) - clock_[l]);
    kernel_.start_epoch(l);
  }

  // The continuing protocol: lane l reached the goal, or a switch or its run's last step.
  void end_continuing(std::size_t l) {
    const std::int64_t now = clock_[l] + steps_[l];
    MazeRun& o = out_[run_[l]];
    if (done_[l] == 2) {
      const auto ei = static_cast<std::size_t>(epoch_[l]);
      const auto steps = static_cast<int>(steps_[l]);
      o.steps[ei] = steps;
      kernel_.end_epoch(l, ei, steps, o);
      ++epoch_[l];
      clock_[l] = now;
      if (now == maze_.run_steps()) {
        end_run(l);
        return;
      }
      start_epoch(l, maze_.layout_after_steps(now));
    } else if (now == maze_.run_steps()) {
      end_run(l);  // inside an epoch, which is not recorded
      return;
    } else {
      // A switch inside the epoch: the lane moves on from where it is, in the next layout.
      tab_[l] = static_cast<Int>(maze_.layout_offset(maze_.layout_after_steps(now)));
      caps_[l] = static_cast<Int>(maze_.next_stop(now) - clock_[l]);
    }
    kernel_.after_step(l, s_);  // the step may have flagged the lane too
  }

  // Lane l's run has ended: what it recorded is cut to its epochs, and the lane takes the next.
  void end_run(std::size_t l) {
    MazeRun& o = out_[run_[l]];
    if (continuing()) {
      const auto n = static_cast<std::size_t>(epoch_[l]);
      o.steps.resize(n);
      if (!o.frustration_mean.empty()) o.frustration_mean.resize(n);
      if (!o.regime.empty()) o.regime.resize(n);
    }
    // Philox computes a block (two words) for a vector when one of its lanes is at an even
    // position. The kernels that draw one word per step (and normals two per try) keep every
    // lane's position as even as the step count if each run starts at an even step, so that
    // a block serves two steps of the whole vector: a new run waits for one. Its results do
    // not depend on when it starts.
    if (aligned_ && batch_steps_ % 2 != 0 && next_ < keys_.size()) {
      run_[l] = kWaiting;
      ++waiting_;
    } else {
      take(l);
    }
  }

  void end_epoch(std::size_t l) {
    if (continuing()) {
      end_continuing(l);
      return;
    }
    const int e = epoch_[l];
    const auto ei = static_cast<std::size_t>(e);
    const auto steps = static_cast<int>(steps_[l]);
    MazeRun& o = out_[run_[l]];
    o.steps[ei] = done_[l] == 2 ? steps : maze_.cap() + 1;
    kernel_.end_epoch(l, ei, steps, o);
    if (e + 1 == maze_.epochs()) {
      end_run(l);
    } else {
      epoch_[l] = e + 1;
      start_epoch(l, maze_.layout_of_epoch(e + 1));
      kernel_.after_step(l, s_);  // the step that ended the epoch may have flagged the lane too
    }
  }

  std::vector<MazeTraceStep>* trace_;  // every step of the one lane, when traced
  const std::atomic<bool>* stop_ = nullptr;  // set: stop with soc::Cancelled
  const MazeTables& maze_;
  std::span<const std::uint64_t> keys_;
  std::span<MazeRun> out_;
  std::size_t lanes_;
  std::size_t row_stride_;
  T q_initial_;
  T fixed_alpha_;  // alpha at the start of a run (the kernel may change it)
  K kernel_;
  LaneStepFunctionOf<T> step_;
  bool aligned_;  // the kernel draws one Philox word per step
  LaneSharedOf<T> s_;
  std::vector<T> q_, alpha_, tau_;
  std::vector<Int> base_, row_, tab_, steps_, caps_, done_, action_;
  std::vector<std::int64_t> clock_;  // a continuing run's steps before its current epoch
  std::array<std::vector<T>, 4> current_;  // Q(s, .) of each lane's state s
  std::vector<std::size_t> run_;
  std::vector<int> epoch_;
  typename LaneTypes<T>::Streams streams_;
  std::size_t next_ = 0;
  std::size_t active_ = 0;
  std::uint64_t batch_steps_ = 0;  // calls of the batch step so far
  std::size_t waiting_ = 0;        // lanes in kWaiting
};

// f(spec, (LaneBatch<K>*) nullptr), K the lane kernel of spec's type (its float kernel with
// `float_lanes`, where it has one); std::invalid_argument for a type without a lane kernel.
template <class F>
void with_lane_batch(const AgentSpec& spec, bool float_lanes, F&& f) {
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (HasFloatLaneKernel<S>) {
          if (float_lanes) {
            f(s, static_cast<LaneBatch<typename FloatLaneKernel<S>::type>*>(nullptr));
            return;
          }
        }
        if constexpr (HasLaneKernel<S>) {
          f(s, static_cast<LaneBatch<typename LaneKernel<S>::type>*>(nullptr));
        } else {
          throw std::invalid_argument(fmt::format("agents of type {} do not run in lanes", agent_type(spec)));
        }
      },
      spec);
}

}  // namespace

void run_maze_lanes(const MazeTables& maze, const AgentSpec& agent,
                    std::span<const std::uint64_t> keys, std::size_t width,
                    std::span<MazeRun> out, const std::atomic<bool>* stop, bool float_lanes) {
  if (width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  if (out.size() != keys.size()) {
    throw std::invalid_argument("run_maze_lanes: one output slot per stream key is needed");
  }
  if (keys.empty()) return;
  // More lanes than runs would only step idle lanes; a run's result does not depend on it.
  const std::size_t lanes = std::min(width, keys.size());
  // Each spec's validation, as its agent's constructor does it.
  { const std::unique_ptr<Agent> check = make_agent(agent, maze.states(), kMazeActions); }
  with_lane_batch(agent, float_lanes, [&]<class Batch>(const auto& spec, Batch*) {
    Batch batch(maze, lanes, keys, out, spec);
    batch.set_stop(stop);
    batch.run();
  });
}

std::vector<MazeRun> run_maze_engine(const MazeTables& maze, const AgentSpec& agent,
                                     const RunStreams& streams, std::span<const std::uint64_t> runs,
                                     const EngineOptions& options) {
  if (options.width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  std::vector<std::uint64_t> keys(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    keys[i] = stream_key(streams.seed, streams.experiment, streams.agent, runs[i]);
  }
  std::vector<MazeRun> out(runs.size());
  const std::size_t chunk = options.runs_per_task != 0 ? options.runs_per_task : 4 * options.width;
  const std::size_t tasks = (runs.size() + chunk - 1) / chunk;
  // Each task is a batch of consecutive runs written to their own slots: the thread count
  // decides only which thread steps which batch.
  parallel_for(tasks, options.threads, [&](std::size_t t) {
    const std::size_t first = t * chunk;
    const std::size_t n = std::min(chunk, runs.size() - first);
    run_maze_lanes(maze, agent, std::span(keys).subspan(first, n), options.width,
                   std::span(out).subspan(first, n), nullptr, options.float_lanes);
  });
  return out;
}

Stepper stepper_of(const AgentSpec& spec, const EngineOptions& options) {
  if (options.reference || !has_lane_kernel(spec)) return Stepper::kReference;
  return options.float_lanes && has_kernel_in<float>(spec) ? Stepper::kFloatLanes : Stepper::kLanes;
}

const char* stepper_name(Stepper s) noexcept {
  switch (s) {
    case Stepper::kLanes: return "double lanes";
    case Stepper::kFloatLanes: return "float lanes";
    case Stepper::kReference: break;
  }
  return "reference";
}

nlohmann::json engine_record(std::span<const NamedAgent> agents, const EngineOptions& options) {
  nlohmann::json steppers = nlohmann::json::object();
  for (const NamedAgent& a : agents) steppers[a.name] = stepper_name(stepper_of(a.spec, options));
  return {{"stepper", steppers}, {"target", dispatch_target_name()}, {"width", options.width}};
}

namespace {
// A run of `job` through the one-step API, by its protocol.
MazeRun run_once(const MazeJob& job, std::uint64_t key, std::vector<MazeTraceStep>* trace) {
  if (job.steps > 0) return run_maze_continuing(*job.schedule, *job.rewards, job.steps, *job.agent, Rng(key), trace);
  return run_maze_once(*job.schedule, job.cap, *job.rewards, job.epochs, *job.agent, Rng(key), trace);
}
}  // namespace

void run_maze_jobs(std::span<const MazeJob> jobs, const EngineOptions& options, Progress* progress) {
  if (options.width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  // Everything that can be refused is refused here, before the first run: the maze (as
  // soc::MazeEnv does) and each agent's specification (as its constructor does).
  std::vector<std::optional<MazeTables>> tables(jobs.size());
  std::vector<char> in_lanes(jobs.size(), 0);
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const MazeJob& job = jobs[j];
    if (job.schedule == nullptr || job.rewards == nullptr || job.agent == nullptr) {
      throw std::invalid_argument("run_maze_jobs: a job without its maze, rewards or agent");
    }
    if (job.out.size() != job.keys.size()) {
      throw std::invalid_argument("run_maze_jobs: one output slot per stream key is needed");
    }
    if (job.steps > 0) {
      tables[j].emplace(*job.schedule, *job.rewards, job.steps);
    } else {
      tables[j].emplace(*job.schedule, job.cap, *job.rewards, job.epochs);
    }
    { const std::unique_ptr<Agent> check = make_agent(job.agent->spec, tables[j]->states(), kMazeActions); }
    const Stepper stepper = stepper_of(job.agent->spec, options);
    if (stepper == Stepper::kFloatLanes) check_float_lanes(*tables[j], std::min(options.width, job.keys.size()));
    in_lanes[j] = stepper != Stepper::kReference ? 1 : 0;
  }
  const std::size_t chunk = options.runs_per_task != 0 ? options.runs_per_task : 4 * options.width;
  struct Task {
    std::size_t job, first, count;
  };
  // The first task of every job goes first, then the rest job after job: the progress line then
  // knows early what a run of each job costs. The order changes no result (each run has its slot).
  std::vector<Task> tasks;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!jobs[j].keys.empty()) tasks.push_back({j, 0, std::min(chunk, jobs[j].keys.size())});
  }
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (std::size_t first = chunk; first < jobs[j].keys.size(); first += chunk) {
      tasks.push_back({j, first, std::min(chunk, jobs[j].keys.size() - first)});
    }
  }
  std::vector<std::size_t> groups(jobs.size(), Progress::kNoGroup);
  if (progress != nullptr) {
    for (std::size_t j = 0; j < jobs.size(); ++j) groups[j] = progress->add_group(jobs[j].keys.size());
  }
  parallel_for(tasks.size(), options.threads, [&](std::size_t t) {
    const auto started = std::chrono::steady_clock::now();
    const Task& task = tasks[t];
    const MazeJob& job = jobs[task.job];
    const auto keys = job.keys.subspan(task.first, task.count);
    const auto out = job.out.subspan(task.first, task.count);
    if (in_lanes[task.job] != 0) {
      run_maze_lanes(*tables[task.job], job.agent->spec, keys, options.width, out,
                     progress != nullptr ? progress->cancel_flag() : nullptr, options.float_lanes);
    } else {
      for (std::size_t i = 0; i < keys.size(); ++i) out[i] = run_once(job, keys[i], nullptr);
    }
    if (progress != nullptr) {
      double steps = 0.0;
      if (job.steps > 0) {
        steps = static_cast<double>(job.steps) * static_cast<double>(out.size());
      } else {
        for (const MazeRun& r : out) {
          for (const int n : r.steps) steps += std::min(n, job.cap);
        }
      }
      progress->advance(task.count, steps,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
                        groups[task.job]);
    }
  });
}

MazeRun trace_maze_run(const MazeJob& job, std::size_t run, const EngineOptions& options,
                       std::vector<MazeTraceStep>& trace) {
  if (job.schedule == nullptr || job.rewards == nullptr || job.agent == nullptr) {
    throw std::invalid_argument("trace_maze_run: a job without its maze, rewards or agent");
  }
  if (run >= job.keys.size()) throw std::invalid_argument("trace_maze_run: the job has no such run");
  if (stepper_of(job.agent->spec, options) == Stepper::kReference) return run_once(job, job.keys[run], &trace);
  const MazeTables tables = job.steps > 0 ? MazeTables(*job.schedule, *job.rewards, job.steps)
                                          : MazeTables(*job.schedule, job.cap, *job.rewards, job.epochs);
  std::vector<MazeRun> out(1);
  with_lane_batch(job.agent->spec, options.float_lanes, [&]<class Batch>(const auto& spec, Batch*) {
    Batch(tables, 1, job.keys.subspan(run, 1), out, spec, &trace).run();
  });
  return std::move(out[0]);
}

}  // namespace soc::engine
#endif  // HWY_ONCE
