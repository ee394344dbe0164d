#pragma once
// Other ways to adapt exploration, behind the same Agent interface as the paper's
// agents, for `soc compare`. All are tabular, learn with the one-step Q backup of
// q_table.hpp, and break ties between equal greedy values uniformly at random.
//
//   agent           | exploration                                        | source
//   ----------------+----------------------------------------------------+------------------------------
//   epsilon-greedy  | a random action with probability epsilon           | Sutton & Barto (2018), 2.2
//   meta            | softmax at inverse temperature beta = exp(b + s):  | Schweighofer & Doya (2003),
//                   | s a perturbation held for `hold` steps, b moved by  | "Meta-learning in
//                   | mu (r_mid - r_long) s: a perturbation that raised  | reinforcement learning",
//                   | the mid-term reward average above the long-term    | Neural Networks 16
//                   | one is kept                                        |
//   meta-simple     | beta = beta_scale * exp(r_mid - r_long), no noise  | the same paper's deterministic reading
//   vdbe            | per-state epsilon(s) from the value differences of | Tokic & Palm (2011), VDBE-Softmax,
//                   | its updates; when exploring, a softmax action      | KI 2011, LNCS 7006
//   dyna-q+         | epsilon-greedy on Q learned from real steps and    | Sutton & Barto (2018), 8.3
//                   | `planning` simulated ones per real step from a      |
//                   | learned model, reward + kappa sqrt(steps since the  |
//                   | pair was tried)                                    |
//
// Running averages: r_mid <- r_mid + (r - r_mid) / tau_mid, and likewise r_long.
// VDBE: after the backup with TD error delta, x = exp(-|alpha delta| / sigma),
// f = (1 - x) / (1 + x), epsilon(s) <- f / |A| + (1 - 1/|A|) epsilon(s).
// Dyna-Q+: the model of a tried pair is its last (reward, next state, terminal);
// an untried action of a visited state is modelled as "stay, reward 0" (Sutton &
// Barto, exercise 8.4's footnote), so the bonus can draw the agent to it.
#include <cstdint>
#include <optional>
#include <vector>

#include "soc/agents/agent.hpp"
#include "soc/agents/q_table.hpp"

namespace soc {

/// A greedy action: the highest value, ties broken uniformly with one draw.
int greedy_action(std::span<const double> q, Rng& rng);

struct EpsilonGreedySpec {
  QParams q{};
  double epsilon = 0.1;  ///< in [0, 1]
};

class EpsilonGreedyAgent final : public Agent {
 public:
  EpsilonGreedyAgent(const EpsilonGreedySpec& spec, int states, int actions);
  void reset() override { q_.reset(); }
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override { q_.backup(t.state, t.action, t.reward, t.next_state, t.terminated); }
  [[nodiscard]] double temperature() const override { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  QTable q_;
  double epsilon_;
};

struct MetaSpec {
  QParams q{};
  bool perturb = true;      ///< false: the deterministic beta = beta_scale * exp(r_mid - r_long)
  double beta0 = 10.0;      ///< initial inverse temperature, b starts at log(beta0); > 0
  double tau_mid = 100.0;   ///< steps, >= 1
  double tau_long = 1000.0; ///< steps, > tau_mid
  double mu = 0.1;          ///< meta learning rate, >= 0
  double noise = 0.5;       ///< standard deviation of the perturbation s, >= 0
  int hold = 100;           ///< steps a perturbation is held, >= 1
  double beta_scale = 1.0;  ///< deterministic variant: beta = beta_scale * exp(r_mid - r_long); > 0
  double beta_min = 1e-3;   ///< inverse temperature clamped to [beta_min, beta_max]
  double beta_max = 1e3;
};

class MetaAgent final : public Agent {
 public:
  MetaAgent(const MetaSpec& spec, int states, int actions);
  void reset() override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  [[nodiscard]] double temperature() const override { return 1.0 / beta(); }
  [[nodiscard]] double beta() const noexcept;
  [[nodiscard]] double r_mid() const noexcept { return r_mid_; }
  [[nodiscard]] double r_long() const noexcept { return r_long_; }
  [[nodiscard]] double b() const noexcept { return b_; }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  MetaSpec spec_;
  QTable q_;
  double r_mid_ = 0.0;
  double r_long_ = 0.0;
  double b_ = 0.0;
  double s_ = 0.0;       // the current perturbation
  int held_ = 0;         // steps the perturbation has been held
  bool draw_ = true;     // a new perturbation is due at the next act()
};

struct VdbeSpec {
  QParams q{};
  double sigma = 1.0;    ///< inverse sensitivity, > 0
  double tau = 1.0;      ///< softmax temperature of exploratory actions, > 0
  double epsilon0 = 1.0; ///< initial epsilon(s), in [0, 1]
};

class VdbeAgent final : public Agent {
 public:
  VdbeAgent(const VdbeSpec& spec, int states, int actions);
  void reset() override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  [[nodiscard]] double temperature() const override { return spec_.tau; }
  [[nodiscard]] double epsilon(int state) const { return epsilon_[static_cast<std::size_t>(state)]; }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }

 private:
  VdbeSpec spec_;
  QTable q_;
  std::vector<double> epsilon_;
};

struct DynaSpec {
  QParams q{.gamma = 0.99, .alpha = 0.5, .initial = 0.0};
  double epsilon = 0.1;  ///< in [0, 1]
  int planning = 10;     ///< simulated steps per real step, >= 0
  double kappa = 1e-3;   ///< exploration bonus kappa * sqrt(tau), >= 0
};

class DynaQPlusAgent final : public Agent {
 public:
  DynaQPlusAgent(const DynaSpec& spec, int states, int actions);
  void reset() override;
  int act(int state, Rng& rng) override;
  void observe(const Transition& t) override;
  [[nodiscard]] double temperature() const override { return std::numeric_limits<double>::quiet_NaN(); }
  [[nodiscard]] const QTable& q() const noexcept override { return q_; }
  /// Runs the planning steps. observe() calls it with the stream passed to the last act()
  /// (the run's stream: act() and observe() alternate); without an act() since reset() it
  /// does not plan. The stream must outlive that act()-observe() pair.
  void plan(Rng& rng);

 private:
  struct Model {
    double reward = 0.0;
    std::int32_t next = -1;  // -1: never tried
    bool terminal = false;
    std::int64_t last = 0;   // step at which it was last tried (0: never)
  };
  DynaSpec spec_;
  QTable q_;
  int actions_;
  std::vector<Model> model_;           // [state * actions + action]
  std::vector<std::uint8_t> visited_;  // per state
  std::vector<std::int32_t> visited_list_;
  std::int64_t time_ = 0;
  Rng* rng_ = nullptr;  // the stream of the current run (set by act())
};

}  // namespace soc
