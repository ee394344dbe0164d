// The oracle of epsilon-greedy Q-learning (epsilon_greedy.hpp; the lane kernel's definition is in
// epsilon_greedy-inl.hpp): one uniform; below epsilon, below(4), else the greedy action.
#include <memory>
#include <variant>

#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

class EpsilonGreedyOracle final : public OracleAgent {
 public:
  explicit EpsilonGreedyOracle(const EpsilonGreedySpec& spec) : spec_(spec) {}
  int act(const double* q, int /*state*/, PhiloxStream& rng) override {
    return rng.uniform() < spec_.epsilon ? static_cast<int>(rng.below(4)) : greedy_draw(q, rng);
  }
  [[nodiscard]] double alpha() const override { return spec_.q.alpha; }

 private:
  EpsilonGreedySpec spec_;
};

const bool kRegistered = register_oracle(AgentType<EpsilonGreedySpec>::name, [](const AgentSpec& s, int) {
  return std::unique_ptr<OracleAgent>(std::make_unique<EpsilonGreedyOracle>(std::get<EpsilonGreedySpec>(s)));
});

}  // namespace
}  // namespace soc::engine::test
