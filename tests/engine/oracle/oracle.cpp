#include "tests/engine/oracle/oracle.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "soc/engine/exp.hpp"
#include "soc/engine/log.hpp"

namespace soc::engine::test {
namespace {
std::map<std::string, OracleFactory, std::less<>>& oracles() {
  static std::map<std::string, OracleFactory, std::less<>> registry;
  return registry;
}
}  // namespace

bool register_oracle(std::string_view type, OracleFactory factory) {
  oracles().emplace(std::string(type), factory);
  return true;
}

bool has_oracle(std::string_view type) { return oracles().contains(type); }

double normal_deviate(PhiloxStream& rng) {
  while (true) {
    const double u = 2.0 * rng.uniform() - 1.0, v = 2.0 * rng.uniform() - 1.0;
    const double r2 = u * u + v * v;
    if (r2 < 1.0 && r2 > 0.0) return u * std::sqrt(-2.0 * log_scalar(r2) / r2);
  }
}

MazeRun oracle_run(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                   const AgentSpec& spec, std::uint64_t key) {
  PhiloxStream rng(key);
  const QParams qp = std::visit([](const auto& s) { return s.q; }, spec);
  const int states = schedule.layouts.front().cells();
  const auto found = oracles().find(agent_type(spec));
  if (found == oracles().end()) {
    throw std::invalid_argument("no oracle for agent type " + std::string(agent_type(spec)));
  }
  const std::unique_ptr<OracleAgent> agent = found->second(spec, states);
  std::vector<double> Q(static_cast<std::size_t>(states) * 4, qp.initial);
  MazeRun out;
  out.steps.resize(static_cast<std::size_t>(epochs));
  if (agent->records_frustration()) {
    out.frustration_mean.resize(out.steps.size());
    out.regime.resize(out.steps.size());
  }
  for (int e = 1; e <= epochs; ++e) {
    const MazeLayout& m = schedule.layouts[schedule.layout_at(e)];
    Cell at = m.start();
    int steps = 0;
    bool reached = false;
    agent->start_epoch();
    while (true) {
      const int s = m.index(at);
      const double* q = &Q[static_cast<std::size_t>(s) * 4];
      const int a = agent->act(q, s, rng);
      const Cell to = m.target(at, static_cast<MazeAction>(a));
      const bool goal = to == m.goal();
      const bool bump = to == at;
      const double r = goal ? rewards.goal : bump ? rewards.bump : rewards.move;
      ++steps;
      const double target = goal ? r : r + qp.gamma * max4(&Q[static_cast<std::size_t>(m.index(to)) * 4]);
      double& qa = Q[static_cast<std::size_t>(s) * 4 + static_cast<std::size_t>(a)];
      const double before = qa;
      qa += agent->alpha() * (target - qa);
      agent->learn({.state = s,
                    .action = a,
                    .event = goal ? MazeEvent::kGoal : bump ? MazeEvent::kBump : MazeEvent::kMove,
                    .reward = r,
                    .target = target,
                    .before = before,
                    .after = qa});
      at = to;
      if (goal) {
        reached = true;
        break;
      }
      if (steps >= cap) break;
    }
    const auto ei = static_cast<std::size_t>(e - 1);
    out.steps[ei] = reached ? steps : cap + 1;
    if (agent->records_frustration()) {
      out.frustration_mean[ei] = agent->epoch_mean(steps);
      out.regime[ei] = agent->epoch_regime();
    }
  }
  return out;
}

MazeRun oracle_run_continuing(const MazeSchedule& schedule, const MazeRewards& rewards, std::int64_t total,
                              const AgentSpec& spec, std::uint64_t key) {
  PhiloxStream rng(key);
  const QParams qp = std::visit([](const auto& s) { return s.q; }, spec);
  const int states = schedule.layouts.front().cells();
  const auto found = oracles().find(agent_type(spec));
  if (found == oracles().end()) {
    throw std::invalid_argument("no oracle for agent type " + std::string(agent_type(spec)));
  }
  const std::unique_ptr<OracleAgent> agent = found->second(spec, states);
  std::vector<double> Q(static_cast<std::size_t>(states) * 4, qp.initial);
  MazeRun out;
  // The layout of the step after `t` steps of the run.
  auto layout_after = [&](std::int64_t t) -> const MazeLayout& {
    std::size_t i = 0;
    while (i < schedule.switch_after_steps.size() && t >= schedule.switch_after_steps[i]) ++i;
    return schedule.layouts[i];
  };
  std::int64_t t = 0;
  while (t < total) {
    Cell at = layout_after(t).start();
    int steps = 0;
    bool reached = false;
    agent->start_epoch();
    while (t < total) {
      const MazeLayout& m = layout_after(t);  // a switch can fall inside the epoch
      const int s = m.index(at);
      const double* q = &Q[static_cast<std::size_t>(s) * 4];
      const int a = agent->act(q, s, rng);
      const Cell to = m.target(at, static_cast<MazeAction>(a));
      const bool goal = to == m.goal();
      const bool bump = to == at;
      const double r = goal ? rewards.goal : bump ? rewards.bump : rewards.move;
      ++steps;
      ++t;
      const double target = goal ? r : r + qp.gamma * max4(&Q[static_cast<std::size_t>(m.index(to)) * 4]);
      double& qa = Q[static_cast<std::size_t>(s) * 4 + static_cast<std::size_t>(a)];
      const double before = qa;
      qa += agent->alpha() * (target - qa);
      agent->learn({.state = s,
                    .action = a,
                    .event = goal ? MazeEvent::kGoal : bump ? MazeEvent::kBump : MazeEvent::kMove,
                    .reward = r,
                    .target = target,
                    .before = before,
                    .after = qa});
      at = to;
      if (goal) {
        reached = true;
        break;
      }
    }
    if (!reached) break;  // the run ended inside the epoch
    out.steps.push_back(steps);
    if (agent->records_frustration()) {
      out.frustration_mean.push_back(agent->epoch_mean(steps));
      out.regime.push_back(agent->epoch_regime());
    }
  }
  return out;
}

}  // namespace soc::engine::test
