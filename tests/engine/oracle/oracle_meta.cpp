// The oracle of the meta-learners (meta.hpp; the lane kernel's definition is in meta-inl.hpp):
// a perturbation s = noise * N(0, 1) at the first action and after every `hold` steps, the
// softmax draw at 1 / clamp(beta), then the running averages and b.
#include <algorithm>
#include <memory>
#include <variant>

#include "soc/engine/exp.hpp"
#include "soc/engine/log.hpp"
#include "tests/engine/oracle/oracle.hpp"

namespace soc::engine::test {
namespace {

class MetaOracle final : public OracleAgent {
 public:
  explicit MetaOracle(const MetaSpec& spec) : spec_(spec), b_(log_scalar(spec.beta0)) {}
  int act(const double* q, int /*state*/, PhiloxStream& rng) override {
    if (spec_.perturb && due_) {
      pert_ = spec_.noise * normal_deviate(rng);
      held_ = 0;
      due_ = false;
    }
    const double raw = spec_.perturb ? exp_scalar(b_ + pert_) : spec_.beta_scale * exp_scalar(r_mid_ - r_long_);
    return softmax_draw(q, 1.0 / std::clamp(raw, spec_.beta_min, spec_.beta_max), rng);
  }
  void learn(const OracleStep& s) override {
    r_mid_ += (s.reward - r_mid_) / spec_.tau_mid;
    r_long_ += (s.reward - r_long_) / spec_.tau_long;
    if (!spec_.perturb) return;
    b_ = std::clamp(b_ + spec_.mu * (r_mid_ - r_long_) * pert_, log_scalar(spec_.beta_min), log_scalar(spec_.beta_max));
    if (++held_ >= spec_.hold) due_ = true;
  }
  [[nodiscard]] double alpha() const override { return spec_.q.alpha; }

 private:
  MetaSpec spec_;
  double r_mid_ = 0.0, r_long_ = 0.0, b_ = 0.0, pert_ = 0.0;
  int held_ = 0;
  bool due_ = true;
};

const bool kRegistered = register_oracle(AgentType<MetaSpec>::name, [](const AgentSpec& s, int) {
  return std::unique_ptr<OracleAgent>(std::make_unique<MetaOracle>(std::get<MetaSpec>(s)));
});

}  // namespace
}  // namespace soc::engine::test
