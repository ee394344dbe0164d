#pragma once
// A tabular action-value function with the one-step Q-learning backup.
//
//     target   = r                          if the transition ended the epoch
//              = r + gamma * max_b Q(s', b)  otherwise
//     Q(s, a) <- Q(s, a) + alpha * (target - Q(s, a))
//
// With alpha = 1 this is the paper's backup, Q(s, a) = r + gamma * V(s'),
// (paper, "Frustration and exploration": gamma = 0.99, r = -0.5 for a bump,
// 0 for a move, and Q = 10 for the move into the goal). Q starts at `initial`.
//
//   parameter | range    | paper
//   ----------+----------+------
//   gamma     | [0, 1]   | 0.99
//   alpha     | (0, 1]   | 1
//   initial   | finite   | 0
//
// The learning rate can be changed between backups (set_learning_rate), which
// is how a frustration controller scales learning from errors.
#include <span>
#include <vector>

namespace soc {

struct QParams {
  double gamma = 0.99;
  double alpha = 1.0;
  double initial = 0.0;
};

class StateReader;  // agent.hpp

class QTable {
 public:
  QTable(int states, int actions, const QParams& params = {});

  [[nodiscard]] std::span<const double> row(int state) const noexcept {
    return {values_.data() + static_cast<std::size_t>(state) * actions_, actions_};
  }
  [[nodiscard]] double value(int state, int action) const noexcept {
    return values_[index(state, action)];
  }
  [[nodiscard]] double max(int state) const noexcept {
    const std::span<const double> q = row(state);
    double m = q[0];
    for (std::size_t i = 1; i < q.size(); ++i) m = q[i] > m ? q[i] : m;
    return m;
  }
  /// The TD error of a transition before its backup: target - Q(s, a).
  [[nodiscard]] double td_error(int state, int action, double reward, int next_state, bool terminal) const noexcept {
    const double target = terminal ? reward : reward + params_.gamma * max(next_state);
    return target - values_[index(state, action)];
  }
  /// One backup; returns the new Q(s, a).
  double backup(int state, int action, double reward, int next_state, bool terminal) noexcept {
    const double target = terminal ? reward : reward + params_.gamma * max(next_state);
    double& q = values_[index(state, action)];
    q += alpha_ * (target - q);
    return q;
  }
  /// alpha in (0, 1]; throws std::invalid_argument.
  void set_learning_rate(double alpha);
  /// Sets alpha without the check, for controllers whose rate is in [0, 1] by construction.
  void set_learning_rate_unchecked(double alpha) noexcept { alpha_ = alpha; }
  [[nodiscard]] double learning_rate() const noexcept { return alpha_; }
  void reset();

  /// Every value, state after state, then the learning rate: the table's part of a checkpoint.
  void save(std::vector<double>& out) const;
  void load(StateReader& in);

  [[nodiscard]] int states() const noexcept { return states_; }
  [[nodiscard]] int actions() const noexcept { return static_cast<int>(actions_); }
  [[nodiscard]] const QParams& params() const noexcept { return params_; }

 private:
  [[nodiscard]] std::size_t index(int s, int a) const noexcept {
    return static_cast<std::size_t>(s) * actions_ + static_cast<std::size_t>(a);
  }
  int states_;
  std::size_t actions_;
  QParams params_;
  double alpha_;
  std::vector<double> values_;
};

}  // namespace soc
