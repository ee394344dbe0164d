// The oracle of VDBE-Softmax (vdbe.hpp; the lane kernel's definition is in vdbe-inl.hpp): one
// uniform against epsilon(s); below it the softmax draw at tau, else the greedy action; after the
// backup x = e^(-|dQ|/sigma), f = (1-x)/(1+x), epsilon(s) = f/|A| + (1-1/|A|) epsilon(s).
#include <cmath>
#include <memory>
#include <variant>
#include <vector>

#include "soc/engine/exp.hpp"
#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

class VdbeOracle final : public OracleAgent {
 public:
  VdbeOracle(const VdbeSpec& spec, int states)
      : spec_(spec), epsilon_(static_cast<std::size_t>(states), spec.epsilon0) {}
  int act(const double* q, int state, PhiloxStream& rng) override {
    return rng.uniform() < epsilon_[static_cast<std::size_t>(state)] ? softmax_draw(q, spec_.tau, rng)
                                                                      : greedy_draw(q, rng);
  }
  void learn(const OracleStep& s) override {
    const double x = exp_scalar(-std::fabs(s.after - s.before) / spec_.sigma);
    double& eps = epsilon_[static_cast<std::size_t>(s.state)];
    eps = 0.25 * ((1.0 - x) / (1.0 + x)) + 0.75 * eps;
  }
  [[nodiscard]] double alpha() const override { return spec_.q.alpha; }

 private:
  VdbeSpec spec_;
  std::vector<double> epsilon_;
};

const bool kRegistered = register_oracle(AgentType<VdbeSpec>::name, [](const AgentSpec& s, int states) {
  return std::unique_ptr<OracleAgent>(std::make_unique<VdbeOracle>(std::get<VdbeSpec>(s), states));
});

}  // namespace
}  // namespace soc::engine::test
