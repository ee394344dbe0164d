#include "soc/engine/maze_run.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <type_traits>
#include <variant>

#include "soc/core/controller.hpp"

namespace soc {

namespace {

template <class AgentT>
void run_epochs(MazeEnv& env, AgentT& agent, const FrustrationController* ctl, int epochs, Rng& rng, MazeRun& out,
                std::vector<MazeTraceStep>* trace) {
  out.steps.resize(static_cast<std::size_t>(epochs));
  if (ctl != nullptr) {
    out.frustration_mean.resize(static_cast<std::size_t>(epochs));
    out.regime.resize(static_cast<std::size_t>(epochs));
  }
  for (int e = 0; e < epochs; ++e) {
    agent.start_epoch();
    int s = env.reset().observation;
    double f_sum = 0.0;
    std::array<int, 4> in_regime{};
    bool reached = false;
    while (true) {
      const double temperature = trace != nullptr ? agent.temperature() : 0.0;
      const int a = agent.act(s, rng);
      const MazeStep st = env.step(a);
      agent.observe({s, a, st.reward, st.observation, st.terminated, static_cast<int>(st.event)});
      if (trace != nullptr) {
        const std::optional<Regime> regime = agent.regime();
        trace->push_back({.epoch = e + 1, .step = env.steps(), .state = s, .action = a, .event = st.event,
                          .frustration = agent.frustration(), .temperature = temperature,
                          .regime = regime ? static_cast<int>(*regime) : -1});
      }
      if (ctl != nullptr) {
        f_sum += ctl->frustration();
        ++in_regime[static_cast<std::size_t>(ctl->regime())];
      }
      s = st.observation;
      if (st.terminated) {
        reached = true;
        break;
      }
      if (st.truncated) break;
    }
    const auto ei = static_cast<std::size_t>(e);
    out.steps[ei] = reached ? env.steps() : env.cap() + 1;
    if (ctl != nullptr) {
      out.frustration_mean[ei] = f_sum / env.steps();
      out.regime[ei] = static_cast<Regime>(std::max_element(in_regime.begin(), in_regime.end()) - in_regime.begin());
    }
  }
}

}  // namespace

MazeRun run_maze_once(const MazeSchedule& schedule, int cap, const MazeRewards& rewards, int epochs,
                      const NamedAgent& agent, Rng rng, std::vector<MazeTraceStep>* trace) {
  MazeEnv env(schedule, cap, rewards);
  MazeRun out;
  // The concrete (final) type of the agent, from its descriptor, so that the step loop calls it
  // without virtual dispatch; an agent with a frustration controller records its mean and regime.
  std::visit(
      [&](const auto& spec) {
        const auto a = AgentType<std::decay_t<decltype(spec)>>::make(spec, env.states(), env.actions());
        const FrustrationController* ctl = nullptr;
        if constexpr (requires { a->controller(); }) ctl = a->controller();
        run_epochs(env, *a, ctl, epochs, rng, out, trace);
      },
      agent.spec);
  return out;
}

std::optional<int> recovery_epochs(std::span<const int> steps, int switch_after, double shortest, int window,
                                   double factor) {
  const int epochs = static_cast<int>(steps.size());
  const double limit = factor * shortest;
  // Scan back from the last full window: `ok_from` is the first start from which every window passes.
  int ok_from = -1;
  for (int start = epochs - window; start >= switch_after; --start) {  // 0-based start of a window
    double sum = 0.0;
    for (int i = start; i < start + window; ++i) sum += steps[static_cast<std::size_t>(i)];
    if (sum / window > limit) break;
    ok_from = start;
  }
  if (ok_from < 0) return std::nullopt;
  return ok_from + 1 - switch_after;  // epoch number (1-based) minus the switch epoch
}

}  // namespace soc
