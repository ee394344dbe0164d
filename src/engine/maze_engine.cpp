// The lockstep maze engine (maze_engine.hpp): the vector step of the Q-softmax agents
// (softmax_step_target, compiled for every Highway target and dispatched once per batch step)
// with the scalar bookkeeping of their epochs and runs (SoftmaxBatch), and the scalar lane
// kernel of epsilon-greedy with its batch loop (run_batch).
//
// Only softmax_step_target is compiled per target; everything in the HWY_ONCE part is compiled
// once, for the baseline. Both do only exactly rounded IEEE operations and integer arithmetic
// (and exp_vector, exp_scalar's twin), so no part depends on the target's instructions.
#include "soc/engine/maze_engine.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>

#include "soc/engine/maze_engine_lanes.hpp"
#include "soc/engine/random.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/maze_engine.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/exp-inl.hpp"
#include "soc/engine/random-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One step of every lane of a Q-softmax batch on vectors of lanes: the softmax draw (the op
// sequence of maze_engine.hpp), the maze's move, the backup, the temperature or frustration
// update and the regime classifier, each scalar operation of those definitions one vector
// operation here, every conditional a select (a masked blend picks, per lane, the operand the
// scalar code computes). Rows of Q and moves are gathered per lane, the new Q(s, a) scattered;
// lanes never share a table, so no two lanes of a scatter write one address. Returns whether
// some lane ended its epoch (done != 0), which the scalar bookkeeping then handles.
template <class D>
HWY_INLINE bool step_at(D d, const detail::SoftmaxConstants& c, detail::SoftmaxLanes& s,
                        std::size_t i) {
  using V = hn::Vec<D>;
  const hn::RebindToSigned<D> di;
  using VI = hn::Vec<decltype(di)>;
  const V one = hn::Set(d, 1.0);
  const V zero = hn::Zero(d);
  const VI ione = hn::Set(di, 1);
  const VI izero = hn::Zero(di);
  auto mask_i = [&](auto m) { return hn::RebindMask(di, m); };
  auto mask_d = [&](auto m) { return hn::RebindMask(d, m); };
  auto ge_i = [&](VI a, VI b) { return hn::Not(hn::Lt(a, b)); };

  // The Q row of each lane's state, and the temperature.
  const VI row = hn::LoadU(di, s.row + i);
  const V q0 = hn::GatherIndex(d, s.q, row);
  const V q1 = hn::GatherIndex(d, s.q, hn::Add(row, ione));
  const V q2 = hn::GatherIndex(d, s.q, hn::Add(row, hn::Set(di, 2)));
  const V q3 = hn::GatherIndex(d, s.q, hn::Add(row, hn::Set(di, 3)));
  V level = hn::LoadU(d, s.level + i);
  const V floor = hn::Set(d, c.floor);
  V tau;
  if (c.kind == 2) {
    // min(max(floor, scale * f), DBL_MAX)
    const V sf = hn::Mul(hn::Set(d, c.scale), level);
    const V t = hn::IfThenElse(hn::Lt(floor, sf), sf, floor);
    const V big = hn::Set(d, std::numeric_limits<double>::max());
    tau = hn::IfThenElse(hn::Lt(big, t), big, t);
  } else if (c.kind == 1) {
    tau = hn::IfThenElse(hn::Lt(floor, level), level, floor);  // max(floor, T)
  } else {
    tau = hn::Set(d, c.value);
  }

  // The softmax draw. m = q_i > m ? q_i : m in action order (not hn::Max, which may treat equal
  // zeros and NaNs differently from the scalar comparison).
  V m = q0;
  m = hn::IfThenElse(hn::Gt(q1, m), q1, m);
  m = hn::IfThenElse(hn::Gt(q2, m), q2, m);
  m = hn::IfThenElse(hn::Gt(q3, m), q3, m);
  const V inv = hn::Div(one, tau);
  const V negligible = hn::Set(d, kNegligibleExponent);  // docs/model.md 2.1: e^-38
  // The exponential only where some lane needs it: when every lane's weight is 1 (the maximum)
  // or 0 (below e^-38), as in most steps of a nearly greedy agent, its result would be selected
  // away in every lane.
  auto weight = [&](V qk) {
    const V x = hn::Mul(hn::Sub(qk, m), inv);
    const auto at_max = hn::Eq(qk, m);
    const auto negligible_x = hn::Lt(x, negligible);
    const V fixed = hn::IfThenElseZero(at_max, one);
    if (hn::AllTrue(d, hn::Or(at_max, negligible_x))) return fixed;
    return hn::IfThenElse(at_max, one, hn::IfThenElse(negligible_x, zero, exp_vector(d, x)));
  };
  const V w0 = weight(q0), w1 = weight(q1), w2 = weight(q2), w3 = weight(q3);
  const V total = hn::Add(hn::Add(hn::Add(w0, w1), w2), w3);
  const hn::RebindToUnsigned<D> du;
  hn::Vec<decltype(du)> key, position, spare;
  load_streams(du, *s.streams, i, key, position, spare);
  const V u = hn::Mul(
      uniform_vector(d, key, s.streams->substream, position, spare, hn::FirstN(d, hn::Lanes(d))),
      total);
  store_streams(du, *s.streams, i, position, spare);
  V cum = w0;
  VI a = hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione);
  cum = hn::Add(cum, w1);
  a = hn::Add(a, hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione));
  cum = hn::Add(cum, w2);
  a = hn::Add(a, hn::IfThenElseZero(mask_i(hn::Le(cum, u)), ione));
  auto pick = [&](VI at, V v0, V v1, V v2, V v3) {
    return hn::IfThenElse(
        mask_d(hn::Eq(at, ione)), v1,
        hn::IfThenElse(mask_d(hn::Eq(at, hn::Set(di, 2))), v2,
                       hn::IfThenElse(mask_d(hn::Eq(at, hn::Set(di, 3))), v3, v0)));
  };
  // A zero weight at the drawn index is rare (rounding at the top of the total): a branch that
  // is nearly always predicted, not three rounds of selects on every step.
  auto step_back = [&](VI at) {
    return hn::And(hn::Gt(at, izero), mask_i(hn::Eq(pick(at, w0, w1, w2, w3), zero)));
  };
  for (auto back = step_back(a); !hn::AllFalse(di, back); back = step_back(a)) {
    a = hn::IfThenElse(back, hn::Sub(a, ione), a);
  }

  // The move: next * 4 + event from the lane's layout.
  const VI base = hn::LoadU(di, s.base + i);
  const VI code = hn::GatherIndex(
      di, s.table, hn::Add(hn::LoadU(di, s.tab + i), hn::Add(hn::Sub(row, base), a)));
  const VI event = hn::And(code, hn::Set(di, 3));
  const auto goal = hn::Eq(event, hn::Set(di, 2));
  const auto bump = hn::Eq(event, ione);
  const VI next_row = hn::Add(base, hn::AndNot(hn::Set(di, 3), code));
  auto by_event = [&](const std::array<double, 3>& v) {
    return hn::IfThenElse(mask_d(goal), hn::Set(d, v[2]),
                          hn::IfThenElse(mask_d(bump), hn::Set(d, v[1]), hn::Set(d, v[0])));
  };

  // The backup: target = r at the goal, r + gamma max Q(s', .) otherwise.
  const V r = by_event(c.reward);
  const V n0 = hn::GatherIndex(d, s.q, next_row);
  const V n1 = hn::GatherIndex(d, s.q, hn::Add(next_row, ione));
  const V n2 = hn::GatherIndex(d, s.q, hn::Add(next_row, hn::Set(di, 2)));
  const V n3 = hn::GatherIndex(d, s.q, hn::Add(next_row, hn::Set(di, 3)));
  V m2 = n0;
  m2 = hn::IfThenElse(hn::Gt(n1, m2), n1, m2);
  m2 = hn::IfThenElse(hn::Gt(n2, m2), n2, m2);
  m2 = hn::IfThenElse(hn::Gt(n3, m2), n3, m2);
  const V target = hn::IfThenElse(mask_d(goal), r, hn::Add(r, hn::Mul(hn::Set(d, c.gamma), m2)));
  const V qa = pick(a, q0, q1, q2, q3);
  V alpha = hn::LoadU(d, s.alpha + i);
  hn::ScatterIndex(hn::Add(qa, hn::Mul(alpha, hn::Sub(target, qa))), d, s.q, hn::Add(row, a));

  if (c.kind == 2) {
    // The integrator, then soc::RegimeClassifier::update, statement by statement.
    const V f = hn::Add(hn::Mul(hn::Set(d, c.keep), level),
                        hn::Mul(hn::Set(d, c.gain), by_event(c.outcome)));
    level = f;
    const RegimeParams& p = c.regimes;
    const V previous = hn::LoadU(d, s.previous + i);
    const VI has_previous = hn::LoadU(di, s.has_previous + i);
    VI above_f = hn::LoadU(di, s.above_frustrated + i);
    VI above_h = hn::LoadU(di, s.above_helpless + i);
    VI in_elation = hn::LoadU(di, s.in_elation + i);
    const VI regime = hn::LoadU(di, s.regime + i);
    const auto sudden_fall =
        hn::And(hn::Ne(has_previous, izero),
                mask_i(hn::Ge(hn::Sub(previous, f), hn::Set(d, p.elation_drop))));
    const auto long_spell = ge_i(above_f, hn::Set(di, p.elation_after));
    above_f = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, p.frustrated_above))),
                             hn::Add(above_f, ione), izero);
    above_h = hn::IfThenElse(mask_i(hn::Gt(f, hn::Set(d, p.helpless_above))),
                             hn::Add(above_h, ione), izero);
    const auto low = mask_i(hn::Lt(f, hn::Set(d, p.optimal_low)));
    const VI elation = hn::Set(di, static_cast<std::int64_t>(Regime::kElation));
    const auto enter = hn::And(hn::And(sudden_fall, long_spell), low);
    const auto was_elation = hn::AndNot(enter, hn::Eq(regime, elation));
    const VI counted = hn::Add(in_elation, ione);
    const auto stay =
        hn::And(hn::And(was_elation, low), hn::Lt(counted, hn::Set(di, p.elation_max)));
    const VI ordinary =
        hn::IfThenElse(ge_i(above_h, hn::Set(di, p.helpless_after)),
                       hn::Set(di, static_cast<std::int64_t>(Regime::kHelpless)),
                       hn::IfThenElse(hn::Gt(above_f, izero),
                                      hn::Set(di, static_cast<std::int64_t>(Regime::kFrustrated)),
                                      hn::Set(di, static_cast<std::int64_t>(Regime::kControl))));
    const VI new_regime = hn::IfThenElse(hn::Or(enter, stay), elation, ordinary);
    in_elation = hn::IfThenElse(enter, izero, hn::IfThenElse(was_elation, counted, in_elation));
    hn::StoreU(f, d, s.previous + i);
    hn::StoreU(ione, di, s.has_previous + i);
    hn::StoreU(above_f, di, s.above_frustrated + i);
    hn::StoreU(above_h, di, s.above_helpless + i);
    hn::StoreU(in_elation, di, s.in_elation + i);
    hn::StoreU(new_regime, di, s.regime + i);
    for (std::int64_t k = 0; k < 4; ++k) {
      std::int64_t* counts = s.in_regime[static_cast<std::size_t>(k)] + i;
      hn::StoreU(hn::Add(hn::LoadU(di, counts),
                         hn::IfThenElseZero(hn::Eq(new_regime, hn::Set(di, k)), ione)),
                 di, counts);
    }
    if (c.scale_learning) {
      // alpha0 * clamp(1 - exp(-f / k), 0, 1)
      const V ef = hn::Sub(one, exp_vector(d, hn::Div(hn::Neg(f), hn::Set(d, c.k))));
      const V clamped =
          hn::IfThenElse(hn::Lt(ef, zero), zero, hn::IfThenElse(hn::Lt(one, ef), one, ef));
      alpha = hn::Mul(hn::Set(d, c.alpha0), clamped);
      hn::StoreU(alpha, d, s.alpha + i);
    }
    hn::StoreU(hn::Add(hn::LoadU(d, s.f_sum + i), f), d, s.f_sum + i);
  } else if (c.kind == 1) {
    level = hn::IfThenElse(hn::Gt(level, floor), hn::Mul(level, hn::Set(d, c.decay)), level);
  }
  hn::StoreU(level, d, s.level + i);

  const VI steps = hn::Add(hn::LoadU(di, s.steps + i), ione);
  hn::StoreU(steps, di, s.steps + i);
  hn::StoreU(next_row, di, s.row + i);
  const VI done = hn::IfThenElse(goal, hn::Set(di, 2),
                                 hn::IfThenElseZero(ge_i(steps, hn::Set(di, c.cap)), ione));
  hn::StoreU(done, di, s.done + i);
  return !hn::AllTrue(di, hn::Eq(done, izero));
}

bool softmax_step_target(const detail::SoftmaxConstants& c, detail::SoftmaxLanes& s) {
  const hn::ScalableTag<double> d;
  const std::size_t n = hn::Lanes(d);
  const std::size_t lanes = s.lanes;
  bool any = false;
  std::size_t i = 0;
  for (; i + n <= lanes; i += n) any |= step_at(d, c, s, i);
  // The rest in vectors of at most 4, 2 and 1 lanes (a width of 4 on AVX-512 is one half
  // vector, not four single lanes).
  const hn::CappedTag<double, 4> d4;
  const hn::CappedTag<double, 2> d2;
  for (; i + hn::Lanes(d4) <= lanes; i += hn::Lanes(d4)) any |= step_at(d4, c, s, i);
  for (; i + hn::Lanes(d2) <= lanes; i += hn::Lanes(d2)) any |= step_at(d2, c, s, i);
  for (; i < lanes; ++i) any |= step_at(hn::CappedTag<double, 1>(), c, s, i);
  return any;
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "soc/core/frustration.hpp"
#include "soc/core/random.hpp"
#include "soc/core/regime.hpp"
#include "soc/engine/dispatch.hpp"
#include "soc/engine/exp.hpp"
#include "soc/engine/log.hpp"
#include "soc/experiments/runner.hpp"
#include "soc/io/progress.hpp"

namespace soc::engine {

HWY_EXPORT(softmax_step_target);

MazeTables::MazeTables(const MazeSchedule& schedule, int cap, const MazeRewards& rewards,
                       int epochs)
    : cap_(cap), epochs_(epochs), rewards_{rewards.move, rewards.bump, rewards.goal} {
  // soc::MazeEnv's checks (schedule, cap, rewards), so that both engines accept the same input.
  { const MazeEnv check(schedule, cap, rewards); }
  if (epochs < 1) throw std::invalid_argument(fmt::format("epochs must be >= 1, got {}", epochs));
  states_ = schedule.layouts.front().cells();
  // As MazeEnv::build_table: a move that stays is a bump, a move onto the goal ends the epoch.
  for (const MazeLayout& m : schedule.layouts) {
    std::vector<Move> table(static_cast<std::size_t>(states_) * kMazeActions);
    for (int s = 0; s < states_; ++s) {
      const Cell from = m.cell(s);
      for (int a = 0; a < kMazeActions; ++a) {
        const Cell to = m.target(from, static_cast<MazeAction>(a));
        const MazeEvent e = to == from       ? MazeEvent::kBump
                            : to == m.goal() ? MazeEvent::kGoal
                                             : MazeEvent::kMove;
        table[static_cast<std::size_t>(s * kMazeActions + a)] = {m.index(to),
                                                                 static_cast<std::uint8_t>(e)};
      }
    }
    for (const Move& mv : table) codes_.push_back(std::int64_t{mv.next} * 4 + mv.event);
    tables_.push_back(std::move(table));
    starts_.push_back(m.index(m.start()));
  }
  for (int e = 1; e <= epochs; ++e) layout_of_epoch_.push_back(schedule.layout_at(e));
}

std::optional<MazeAgent> maze_agent(const AgentSpec& spec) {
  if (const auto* q = std::get_if<QSoftmaxSpec>(&spec)) return MazeAgent{*q};
  if (const auto* g = std::get_if<EpsilonGreedySpec>(&spec)) return MazeAgent{*g};
  if (const auto* v = std::get_if<VdbeSpec>(&spec)) return MazeAgent{*v};
  if (const auto* m = std::get_if<MetaSpec>(&spec)) return MazeAgent{*m};
  return std::nullopt;
}

namespace {

constexpr std::size_t kIdle = std::numeric_limits<std::size_t>::max();

// max_b q[b] over a row of 4, in action order (as QTable::max and the softmax's maximum).
inline double row_max(const double* q) noexcept {
  double m = q[0];
  m = q[1] > m ? q[1] : m;
  m = q[2] > m ? q[2] : m;
  m = q[3] > m ? q[3] : m;
  return m;
}

// PhiloxStream's draws on entry l of a batch (the state in its arrays), for the kernels whose
// number of draws per step varies by lane.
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
inline double next_uniform(PhiloxBatch& b, std::size_t l) noexcept {
  return uniform_from_word(next_word(b, l));
}
inline std::uint32_t next_below(PhiloxBatch& b, std::size_t l, std::uint32_t n) noexcept {
  std::uint64_t m = (next_word(b, l) >> 32) * n;
  if (static_cast<std::uint32_t>(m) < n) {
    const std::uint32_t threshold = below_threshold(n);
    while (static_cast<std::uint32_t>(m) < threshold) m = (next_word(b, l) >> 32) * n;
  }
  return static_cast<std::uint32_t>(m >> 32);
}

// The maze side of a batch: every lane's run, position, step and epoch, its Q table and its
// stream, the queue of runs, and the bookkeeping of epochs and runs. The agent kernels below do
// the rest; run_batch ties the two together.
struct MazeLanes {
  MazeLanes(const MazeTables& m, std::size_t lane_count, std::span<const std::uint64_t> run_keys,
            std::span<MazeRun> results, bool frustration_stats)
      : maze(m),
        lanes(lane_count),
        row_stride(static_cast<std::size_t>(m.states()) * kMazeActions),
        q(lane_count * row_stride),
        pos(lane_count),
        steps(lane_count),
        epoch(lane_count),
        run(lane_count, kIdle),
        table(lane_count),
        keys(run_keys),
        out(results),
        stats(frustration_stats) {
    streams.key.assign(lane_count, 0);
    streams.position.assign(lane_count, 0);
    streams.spare.assign(lane_count, 0);
  }

  // Lane l takes the next run of the queue (true), or goes idle (false).
  bool take(std::size_t l, double q_initial) {
    if (next == keys.size()) {
      run[l] = kIdle;
      --active;
      return false;
    }
    const std::size_t r = next++;
    run[l] = r;
    streams.key[l] = keys[r];
    streams.position[l] = 0;
    streams.spare[l] = 0;
    std::fill_n(q.begin() + static_cast<std::ptrdiff_t>(l * row_stride), row_stride, q_initial);
    epoch[l] = 0;
    steps[l] = 0;
    pos[l] = maze.start(0);
    table[l] = maze.table(0);
    const auto epochs = static_cast<std::size_t>(maze.epochs());
    MazeRun& o = out[r];
    o.steps.assign(epochs, 0);
    if (stats) {
      o.frustration_mean.assign(epochs, 0.0);
      o.regime.assign(epochs, Regime::kControl);
    } else {
      o.frustration_mean.clear();
      o.regime.clear();
    }
    return true;
  }

  const MazeTables& maze;
  std::size_t lanes;
  std::size_t row_stride;  // doubles per lane's Q table: states x 4
  std::vector<double> q;   // lane l's table at l * row_stride, [state * 4 + action]
  std::vector<std::int32_t> pos;
  std::vector<std::int32_t> steps;             // steps taken in the current epoch
  std::vector<std::int32_t> epoch;             // 0-based
  std::vector<std::size_t> run;                // index into keys / out, or kIdle
  std::vector<const MazeTables::Move*> table;  // the current epoch's transitions
  PhiloxBatch streams;
  std::span<const std::uint64_t> keys;
  std::span<MazeRun> out;
  bool stats;
  std::size_t next = 0;    // the next run of the queue
  std::size_t active = 0;  // lanes with a run
};

// Steps every run of the queue to its end. Kernel: start(l) (a new run in lane l),
// prepare(l) (what the next action needs, before the batch's draws), draw() (the batch's
// dispatched call), choose(l) -> action, learn(l, s, a, move, reward, terminal), and
// end_epoch(l, run, e, steps) (the epoch's frustration statistics, if any).
template <class Kernel>
void run_batch(MazeLanes& lanes, Kernel& kernel) {
  const int cap = lanes.maze.cap();
  const int epochs = lanes.maze.epochs();
  for (std::size_t l = 0; l < lanes.lanes; ++l) {
    ++lanes.active;
    if (lanes.take(l, kernel.q_initial())) {
      kernel.start(l);
      kernel.prepare(l);
    }
  }
  while (lanes.active > 0) {
    kernel.draw();
    for (std::size_t l = 0; l < lanes.lanes; ++l) {
      const std::size_t r = lanes.run[l];
      if (r == kIdle) continue;
      const int a = kernel.choose(l);
      const int s = lanes.pos[l];
      const MazeTables::Move move = lanes.table[l][s * kMazeActions + a];
      const bool terminal = move.event == static_cast<std::uint8_t>(MazeEvent::kGoal);
      const int steps = ++lanes.steps[l];
      kernel.learn(l, s, a, move, lanes.maze.reward(move.event), terminal);
      lanes.pos[l] = move.next;
      if (terminal || steps >= cap) {
        const int e = lanes.epoch[l];
        lanes.out[r].steps[static_cast<std::size_t>(e)] = terminal ? steps : cap + 1;
        kernel.end_epoch(l, r, e, steps);
        if (e + 1 == epochs) {
          if (!lanes.take(l, kernel.q_initial())) continue;
          kernel.start(l);
        } else {
          lanes.epoch[l] = e + 1;
          lanes.steps[l] = 0;
          lanes.pos[l] = lanes.maze.start(e + 1);
          lanes.table[l] = lanes.maze.table(e + 1);
        }
      }
      kernel.prepare(l);
    }
  }
}

// The Q-softmax agents (soc::QSoftmaxSpec): the lanes' state in arrays, stepped by the
// dispatched softmax_step_target; this class does what is left, the ends of epochs and runs.
class SoftmaxBatch {
 public:
  SoftmaxBatch(const MazeTables& maze, std::size_t lanes, std::span<const std::uint64_t> keys,
               std::span<MazeRun> out, const QSoftmaxSpec& spec)
      : maze_(maze),
        spec_(spec),
        keys_(keys),
        out_(out),
        lanes_(lanes),
        row_stride_(static_cast<std::size_t>(maze.states()) * kMazeActions) {
    detail::SoftmaxConstants& c = c_;
    c.gamma = spec.q.gamma;
    c.reward = {maze.reward(0), maze.reward(1), maze.reward(2)};
    c.outcome = {spec.outcomes[0], spec.outcomes[1], spec.outcomes[2]};
    c.cap = maze.cap();
    if (spec.controller) {
      const ControllerParams& p = *spec.controller;
      c.kind = 2;
      // keep and gain exactly as soc::Frustration computes them: f = 0, A_o = 1 gives
      // 0 + gain * 1 = gain; f = 1, A_o = 0 gives keep * 1 + 0 = keep.
      Frustration integrator(p.frustration);
      integrator.set_value(0.0);
      c.gain = integrator.update(1.0);
      integrator.set_value(1.0);
      c.keep = integrator.update(0.0);
      c.floor = p.temperature.floor;
      c.scale = p.temperature.scale;
      c.scale_learning = p.learning_rate.kind == LearningRateKind::kFrustration;
      c.alpha0 = p.learning_rate.alpha;
      c.k = p.learning_rate.k;
      c.regimes = p.regimes;
    } else if (spec.temperature.kind == TemperatureKind::kAnnealed) {
      c.kind = 1;
      c.floor = spec.temperature.floor;
      c.decay = spec.temperature.decay;
    } else if (spec.temperature.kind == TemperatureKind::kConstant) {
      c.value = spec.temperature.value;
    } else {
      // A frustration temperature without a controller: QSoftmaxAgent then uses f = 0 for good,
      // a constant min(max(floor, scale * 0), DBL_MAX).
      const double sf = spec.temperature.scale * 0.0;
      const double t = spec.temperature.floor < sf ? sf : spec.temperature.floor;
      c.value = std::min(t, std::numeric_limits<double>::max());
    }
    q_.assign(lanes * row_stride_, 0.0);
    base_.resize(lanes);
    for (std::size_t l = 0; l < lanes; ++l) base_[l] = static_cast<std::int64_t>(l * row_stride_);
    for (auto* v : {&row_, &tab_, &steps_, &done_, &regime_, &has_previous_, &above_f_, &above_h_,
                    &in_elation_, &counts_[0], &counts_[1], &counts_[2], &counts_[3]}) {
      v->assign(lanes, 0);
    }
    for (auto* v : {&level_, &alpha_, &f_sum_, &previous_}) v->assign(lanes, 0.0);
    run_.assign(lanes, kIdle);
    epoch_.assign(lanes, 0);
    streams_.key.assign(lanes, 0);
    streams_.position.assign(lanes, 0);
    streams_.spare.assign(lanes, 0);
    s_ = {.lanes = lanes,
          .q = q_.data(),
          .table = maze.codes(),
          .base = base_.data(),
          .row = row_.data(),
          .tab = tab_.data(),
          .steps = steps_.data(),
          .done = done_.data(),
          .level = level_.data(),
          .alpha = alpha_.data(),
          .f_sum = f_sum_.data(),
          .regime = regime_.data(),
          .previous = previous_.data(),
          .has_previous = has_previous_.data(),
          .above_frustrated = above_f_.data(),
          .above_helpless = above_h_.data(),
          .in_elation = in_elation_.data(),
          .in_regime = {counts_[0].data(), counts_[1].data(), counts_[2].data(), counts_[3].data()},
          .streams = &streams_};
  }

  void run() {
    for (std::size_t l = 0; l < lanes_; ++l) {
      ++active_;
      take(l);
    }
    while (active_ > 0) {
      if (!HWY_DYNAMIC_DISPATCH(softmax_step_target)(c_, s_)) continue;
      for (std::size_t l = 0; l < lanes_; ++l) {
        if (done_[l] != 0 && run_[l] != kIdle) end_epoch(l);
      }
    }
  }

 private:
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
    streams_.key[l] = keys_[r];
    streams_.position[l] = 0;
    streams_.spare[l] = 0;
    std::fill_n(q_.begin() + static_cast<std::ptrdiff_t>(l * row_stride_), row_stride_,
                spec_.q.initial);
    epoch_[l] = 0;
    start_epoch(l, 0);
    regime_[l] = has_previous_[l] = above_f_[l] = above_h_[l] = in_elation_[l] = 0;
    previous_[l] = 0.0;
    if (c_.kind == 2) {
      level_[l] = spec_.controller->frustration.initial;
      alpha_[l] = c_.scale_learning ? learning_rate(level_[l]) : spec_.q.alpha;
    } else {
      level_[l] = spec_.temperature.tau0;
      alpha_[l] = spec_.q.alpha;
    }
    const auto epochs = static_cast<std::size_t>(maze_.epochs());
    MazeRun& o = out_[r];
    o.steps.assign(epochs, 0);
    if (c_.kind == 2) {
      o.frustration_mean.assign(epochs, 0.0);
      o.regime.assign(epochs, Regime::kControl);
    } else {
      o.frustration_mean.clear();
      o.regime.clear();
    }
  }

  void start_epoch(std::size_t l, int e) {
    steps_[l] = 0;
    row_[l] = base_[l] + std::int64_t{maze_.start(e)} * kMazeActions;
    tab_[l] = maze_.code_offset(e);
    f_sum_[l] = 0.0;
    for (auto& c : counts_) c[l] = 0;
  }

  void end_epoch(std::size_t l) {
    const int e = epoch_[l];
    const auto ei = static_cast<std::size_t>(e);
    const auto steps = static_cast<int>(steps_[l]);
    MazeRun& o = out_[run_[l]];
    o.steps[ei] = done_[l] == 2 ? steps : maze_.cap() + 1;
    if (c_.kind == 2) {
      o.frustration_mean[ei] = f_sum_[l] / steps;
      std::size_t most = 0;  // the first regime with the most steps, as std::max_element
      for (std::size_t k = 1; k < 4; ++k) most = counts_[k][l] > counts_[most][l] ? k : most;
      o.regime[ei] = static_cast<Regime>(most);
    }
    if (e + 1 == maze_.epochs()) {
      take(l);
    } else {
      epoch_[l] = e + 1;
      start_epoch(l, e + 1);
    }
  }

  // alpha0 * clamp(E_f, 0, 1), E_f = 1 - exp(-f / k), as the vector step computes it.
  double learning_rate(double f) const noexcept {
    const double ef = 1.0 - exp_scalar(-f / c_.k);
    return c_.alpha0 * (ef < 0.0 ? 0.0 : 1.0 < ef ? 1.0 : ef);
  }

  const MazeTables& maze_;
  const QSoftmaxSpec& spec_;
  std::span<const std::uint64_t> keys_;
  std::span<MazeRun> out_;
  std::size_t lanes_;
  std::size_t row_stride_;
  detail::SoftmaxConstants c_;
  detail::SoftmaxLanes s_;
  std::vector<double> q_, level_, alpha_, f_sum_, previous_;
  std::vector<std::int64_t> base_, row_, tab_, steps_, done_, regime_, has_previous_, above_f_,
      above_h_, in_elation_;
  std::array<std::vector<std::int64_t>, 4> counts_;
  std::vector<std::size_t> run_;
  std::vector<int> epoch_;
  PhiloxBatch streams_;
  std::size_t next_ = 0;
  std::size_t active_ = 0;
};

// Epsilon-greedy (soc::EpsilonGreedyAgent): all scalar, draws from the lane's stream as it needs.
class EpsilonGreedyKernel {
 public:
  EpsilonGreedyKernel(MazeLanes& lanes, const EpsilonGreedySpec& spec)
      : lanes_(lanes), spec_(spec) {}
  double q_initial() const noexcept { return spec_.q.initial; }
  void start(std::size_t) noexcept {}
  void prepare(std::size_t) noexcept {}
  void draw() noexcept {}
  int choose(std::size_t l) noexcept {
    PhiloxBatch& streams = lanes_.streams;
    if (next_uniform(streams, l) < spec_.epsilon) {
      return static_cast<int>(next_below(streams, l, kMazeActions));
    }
    // soc::greedy_action: the highest value, ties broken uniformly with one draw.
    const double* q = row(l, lanes_.pos[l]);
    double best = q[0];
    int ties = 1;
    for (int i = 1; i < kMazeActions; ++i) {
      if (q[i] > best) {
        best = q[i];
        ties = 1;
      } else if (q[i] == best) {
        ++ties;
      }
    }
    int pick =
        ties == 1 ? 0 : static_cast<int>(next_below(streams, l, static_cast<std::uint32_t>(ties)));
    for (int i = 0; i < kMazeActions; ++i) {
      if (q[i] == best && pick-- == 0) return i;
    }
    return 0;
  }
  void learn(std::size_t l, int s, int a, MazeTables::Move move, double reward,
             bool terminal) noexcept {
    const double target = terminal ? reward : reward + spec_.q.gamma * row_max(row(l, move.next));
    double& q = row(l, s)[a];
    q += spec_.q.alpha * (target - q);
  }
  void end_epoch(std::size_t, std::size_t, int, int) noexcept {}

 private:
  double* row(std::size_t l, int s) noexcept {
    return lanes_.q.data() + l * lanes_.row_stride + static_cast<std::size_t>(s) * kMazeActions;
  }
  MazeLanes& lanes_;
  const EpsilonGreedySpec& spec_;
};

// The softmax draw of the engine's definition (maze_engine.hpp), one lane, scalar: the same
// operations as the vector step, for the lane kernels below.
inline int softmax_draw(const double* q, double tau, PhiloxBatch& streams, std::size_t l) noexcept {
  const double inv = 1.0 / tau;
  const double m = row_max(q);
  std::array<double, kMazeActions> w{};
  for (std::size_t i = 0; i < kMazeActions; ++i) {
    const double x = (q[i] - m) * inv;
    w[i] = q[i] == m ? 1.0 : x < kNegligibleExponent ? 0.0 : exp_scalar(x);
  }
  const double total = ((w[0] + w[1]) + w[2]) + w[3];
  const double u = next_uniform(streams, l) * total;
  double cum = w[0];
  int a = cum <= u ? 1 : 0;
  cum = cum + w[1];
  a += cum <= u ? 1 : 0;
  cum = cum + w[2];
  a += cum <= u ? 1 : 0;
  while (a > 0 && w[static_cast<std::size_t>(a)] == 0.0) --a;
  return a;
}

// soc::greedy_action on the lane's stream: the highest value, ties broken with one below(ties).
inline int greedy_draw(const double* q, PhiloxBatch& streams, std::size_t l) noexcept {
  double best = q[0];
  int ties = 1;
  for (int i = 1; i < kMazeActions; ++i) {
    if (q[i] > best) {
      best = q[i];
      ties = 1;
    } else if (q[i] == best) {
      ++ties;
    }
  }
  int pick = ties == 1 ? 0 : static_cast<int>(next_below(streams, l, static_cast<std::uint32_t>(ties)));
  for (int i = 0; i < kMazeActions; ++i) {
    if (q[i] == best && pick-- == 0) return i;
  }
  return 0;
}

// A standard normal deviate from the lane's stream: Marsaglia's polar method (two uniforms per
// try, 1.27 tries on average, the second deviate of the pair discarded), with the engine's own
// logarithm. soc::Rng::normal's Box-Muller needs a cosine, which would be one more function of
// the engine's own.
inline double normal_draw(PhiloxBatch& streams, std::size_t l) noexcept {
  while (true) {
    const double u = 2.0 * next_uniform(streams, l) - 1.0;
    const double v = 2.0 * next_uniform(streams, l) - 1.0;
    const double r2 = u * u + v * v;
    if (r2 < 1.0 && r2 > 0.0) return u * std::sqrt(-2.0 * log_scalar(r2) / r2);
  }
}

// The one-step Q backup of soc::QTable on a lane's table; returns the new Q(s, a).
inline double q_backup(double* q_sa, const double* next_row, double alpha, double gamma, double reward,
                       bool terminal) noexcept {
  const double target = terminal ? reward : reward + gamma * row_max(next_row);
  *q_sa += alpha * (target - *q_sa);
  return *q_sa;
}

// VDBE-Softmax (soc::VdbeAgent), scalar per lane: epsilon(s) per lane and state.
class VdbeKernel {
 public:
  VdbeKernel(MazeLanes& lanes, const VdbeSpec& spec)
      : lanes_(lanes), spec_(spec), states_(static_cast<std::size_t>(lanes.maze.states())),
        epsilon_(lanes.lanes * states_, spec.epsilon0) {}
  double q_initial() const noexcept { return spec_.q.initial; }
  void start(std::size_t l) noexcept {
    std::fill_n(epsilon_.begin() + static_cast<std::ptrdiff_t>(l * states_), states_, spec_.epsilon0);
  }
  void prepare(std::size_t) noexcept {}
  void draw() noexcept {}
  int choose(std::size_t l) noexcept {
    const int s = lanes_.pos[l];
    const double* q = row(l, s);
    if (next_uniform(lanes_.streams, l) < epsilon_[l * states_ + static_cast<std::size_t>(s)]) {
      return softmax_draw(q, spec_.tau, lanes_.streams, l);
    }
    return greedy_draw(q, lanes_.streams, l);
  }
  void learn(std::size_t l, int s, int a, MazeTables::Move move, double reward, bool terminal) noexcept {
    double* q_sa = row(l, s) + a;
    const double before = *q_sa;
    const double after = q_backup(q_sa, row(l, move.next), spec_.q.alpha, spec_.q.gamma, reward, terminal);
    const double x = exp_scalar(-std::fabs(after - before) / spec_.sigma);
    const double f = (1.0 - x) / (1.0 + x);
    constexpr double delta = 1.0 / kMazeActions;
    double& eps = epsilon_[l * states_ + static_cast<std::size_t>(s)];
    eps = delta * f + (1.0 - delta) * eps;
  }
  void end_epoch(std::size_t, std::size_t, int, int) noexcept {}

 private:
  double* row(std::size_t l, int s) noexcept {
    return lanes_.q.data() + l * lanes_.row_stride + static_cast<std::size_t>(s) * kMazeActions;
  }
  MazeLanes& lanes_;
  const VdbeSpec& spec_;
  std::size_t states_;
  std::vector<double> epsilon_;
};

// Schweighofer & Doya's meta-learner (soc::MetaAgent), both variants, scalar per lane.
class MetaKernel {
 public:
  MetaKernel(MazeLanes& lanes, const MetaSpec& spec)
      : lanes_(lanes), spec_(spec), log_beta0_(log_scalar(spec.beta0)), log_min_(log_scalar(spec.beta_min)),
        log_max_(log_scalar(spec.beta_max)), state_(lanes.lanes) {}
  double q_initial() const noexcept { return spec_.q.initial; }
  void start(std::size_t l) noexcept { state_[l] = {.b = log_beta0_}; }
  void prepare(std::size_t) noexcept {}
  void draw() noexcept {}
  int choose(std::size_t l) noexcept {
    Lane& x = state_[l];
    if (spec_.perturb && x.draw) {
      x.s = spec_.noise * normal_draw(lanes_.streams, l);
      x.held = 0;
      x.draw = false;
    }
    const double raw = spec_.perturb ? exp_scalar(x.b + x.s) : spec_.beta_scale * exp_scalar(x.r_mid - x.r_long);
    const double beta = std::clamp(raw, spec_.beta_min, spec_.beta_max);
    return softmax_draw(row(l, lanes_.pos[l]), 1.0 / beta, lanes_.streams, l);
  }
  void learn(std::size_t l, int s, int a, MazeTables::Move move, double reward, bool terminal) noexcept {
    q_backup(row(l, s) + a, row(l, move.next), spec_.q.alpha, spec_.q.gamma, reward, terminal);
    Lane& x = state_[l];
    x.r_mid += (reward - x.r_mid) / spec_.tau_mid;
    x.r_long += (reward - x.r_long) / spec_.tau_long;
    if (spec_.perturb) {
      x.b += spec_.mu * (x.r_mid - x.r_long) * x.s;
      x.b = std::clamp(x.b, log_min_, log_max_);
      if (++x.held >= spec_.hold) x.draw = true;
    }
  }
  void end_epoch(std::size_t, std::size_t, int, int) noexcept {}

 private:
  struct Lane {
    double r_mid = 0.0, r_long = 0.0, b = 0.0, s = 0.0;
    int held = 0;
    bool draw = true;
  };
  double* row(std::size_t l, int s) noexcept {
    return lanes_.q.data() + l * lanes_.row_stride + static_cast<std::size_t>(s) * kMazeActions;
  }
  MazeLanes& lanes_;
  const MetaSpec& spec_;
  double log_beta0_, log_min_, log_max_;
  std::vector<Lane> state_;
};

}  // namespace

void run_maze_lanes(const MazeTables& maze, const MazeAgent& agent,
                    std::span<const std::uint64_t> keys, std::size_t width,
                    std::span<MazeRun> out) {
  if (width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  if (out.size() != keys.size()) {
    throw std::invalid_argument("run_maze_lanes: one output slot per stream key is needed");
  }
  if (keys.empty()) return;
  // Fewer lanes than runs would only step idle lanes; a run's result does not depend on it.
  const std::size_t lanes = std::min(width, keys.size());
  if (const auto* q = std::get_if<QSoftmaxSpec>(&agent)) {
    { const QSoftmaxAgent check(*q, maze.states(), kMazeActions); }  // the spec's validation
    SoftmaxBatch(maze, lanes, keys, out, *q).run();
  } else if (const auto* g = std::get_if<EpsilonGreedySpec>(&agent)) {
    { const EpsilonGreedyAgent check(*g, maze.states(), kMazeActions); }
    MazeLanes core(maze, lanes, keys, out, false);
    EpsilonGreedyKernel k(core, *g);
    run_batch(core, k);
  } else if (const auto* v = std::get_if<VdbeSpec>(&agent)) {
    { const VdbeAgent check(*v, maze.states(), kMazeActions); }
    MazeLanes core(maze, lanes, keys, out, false);
    VdbeKernel k(core, *v);
    run_batch(core, k);
  } else {
    const auto& meta = std::get<MetaSpec>(agent);
    { const MetaAgent check(meta, maze.states(), kMazeActions); }
    MazeLanes core(maze, lanes, keys, out, false);
    MetaKernel k(core, meta);
    run_batch(core, k);
  }
}

std::vector<MazeRun> run_maze_engine(const MazeTables& maze, const MazeAgent& agent,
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
                   std::span(out).subspan(first, n));
  });
  return out;
}

Stepper stepper_of(const AgentSpec& spec, const EngineOptions& options) {
  return options.reference || !maze_agent(spec) ? Stepper::kReference : Stepper::kLanes;
}

const char* stepper_name(Stepper s) noexcept { return s == Stepper::kLanes ? "lanes" : "reference"; }

nlohmann::json engine_record(std::span<const NamedAgent> agents, const EngineOptions& options) {
  nlohmann::json steppers = nlohmann::json::object();
  for (const NamedAgent& a : agents) steppers[a.name] = stepper_name(stepper_of(a.spec, options));
  return {{"stepper", steppers}, {"target", dispatch_target_name()}, {"width", options.width}};
}

void run_maze_jobs(std::span<const MazeJob> jobs, const EngineOptions& options, Progress* progress) {
  if (options.width == 0) throw std::invalid_argument("the engine's batch width must be >= 1");
  // Everything that can be refused is refused here, before the first run: the maze (as
  // soc::MazeEnv does) and each agent's specification (as its constructor does).
  std::vector<std::optional<MazeTables>> tables(jobs.size());
  std::vector<std::optional<MazeAgent>> agents(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const MazeJob& job = jobs[j];
    if (job.schedule == nullptr || job.rewards == nullptr || job.agent == nullptr) {
      throw std::invalid_argument("run_maze_jobs: a job without its maze, rewards or agent");
    }
    if (job.out.size() != job.keys.size()) {
      throw std::invalid_argument("run_maze_jobs: one output slot per stream key is needed");
    }
    tables[j].emplace(*job.schedule, job.cap, *job.rewards, job.epochs);
    { const std::unique_ptr<Agent> check = make_agent(job.agent->spec, tables[j]->states(), kMazeActions); }
    if (stepper_of(job.agent->spec, options) == Stepper::kLanes) agents[j] = maze_agent(job.agent->spec);
  }
  const std::size_t chunk = options.runs_per_task != 0 ? options.runs_per_task : 4 * options.width;
  struct Task {
    std::size_t job, first, count;
  };
  std::vector<Task> tasks;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    for (std::size_t first = 0; first < jobs[j].keys.size(); first += chunk) {
      tasks.push_back({j, first, std::min(chunk, jobs[j].keys.size() - first)});
    }
  }
  parallel_for(tasks.size(), options.threads, [&](std::size_t t) {
    const Task& task = tasks[t];
    const MazeJob& job = jobs[task.job];
    const auto keys = job.keys.subspan(task.first, task.count);
    const auto out = job.out.subspan(task.first, task.count);
    if (agents[task.job]) {
      run_maze_lanes(*tables[task.job], *agents[task.job], keys, options.width, out);
    } else {
      for (std::size_t i = 0; i < keys.size(); ++i) {
        out[i] = run_maze_once(*job.schedule, job.cap, *job.rewards, job.epochs, *job.agent, Rng(keys[i]));
      }
    }
    if (progress != nullptr) progress->advance(task.count);
  });
}

}  // namespace soc::engine
#endif  // HWY_ONCE
