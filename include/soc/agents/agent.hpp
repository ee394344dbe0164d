#pragma once
// The interface every tabular agent offers to an experiment, and the paper's
// agents: Q-learning with softmax action selection whose temperature is either
// annealed (the paper's "Q agents", tau_t = max(infT, 9 * 0.9^t)), constant, or
// set by a frustration controller (the paper's "agent with frustration").
//
//   soc::QSoftmaxAgent agent(spec, states, actions);
//   agent.reset();                                  // a fresh run
//   int a = agent.act(s, rng);
//   agent.observe({s, a, r, s2, terminated, event});
//
// The event index (e.g. soc::MazeEvent) selects the outcome A_o fed to
// frustration: spec.outcomes[event].
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "soc/agents/q_table.hpp"
#include "soc/core/controller.hpp"
#include "soc/core/random.hpp"
#include "soc/core/regime.hpp"
#include "soc/core/softmax.hpp"
#include "soc/core/temperature.hpp"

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

/// Everything that defines a Q-softmax agent; validated by the constructor
/// (std::invalid_argument naming the parameter).
struct QSoftmaxSpec {
  QParams q{};
  /// Temperature of the annealed and constant agents; ignored when `controller` is set.
  TemperatureParams temperature{.kind = TemperatureKind::kAnnealed};
  /// Present for a frustration agent: its temperature and learning rate come from it.
  std::optional<ControllerParams> controller{};
  /// Outcome A_o fed to frustration for each event index.
  std::array<double, kMaxEvents> outcomes{};
};

class QSoftmaxAgent final : public Agent {
 public:
  QSoftmaxAgent(const QSoftmaxSpec& spec, int states, int actions);

  void reset() override;
  void start_epoch() override {
    if (!controller_) temperature_.start_epoch();
  }
  int act(int state, Rng& rng) override {
    return static_cast<int>(softmax_sample(q_.row(state), temperature(), rng));
  }
  void observe(const Transition& t) override {
    const double td = controller_ && controller_->wants_td_error()
                          ? q_.td_error(t.state, t.action, t.reward, t.next_state, t.terminated)
                          : 0.0;
    q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated);
    if (controller_) {
      controller_->observe(outcomes_[static_cast<std::size_t>(t.event)], td);
      if (scale_learning_) q_.set_learning_rate_unchecked(controller_->learning_rate());
    } else {
      temperature_.advance();
    }
  }
  [[nodiscard]] double temperature() const override {
    return controller_ ? controller_->temperature() : temperature_.current();
  }
  [[nodiscard]] double frustration() const override;
  [[nodiscard]] std::optional<Regime> regime() const override;

  [[nodiscard]] const QTable& q() const noexcept override { return q_; }
  [[nodiscard]] const FrustrationController* controller() const noexcept {
    return controller_ ? &*controller_ : nullptr;
  }

 private:
  QTable q_;
  TemperatureSource temperature_;
  std::optional<FrustrationController> controller_;
  std::array<double, kMaxEvents> outcomes_;
  bool scale_learning_ = false;
};

}  // namespace soc
