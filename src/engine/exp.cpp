// exp_array: exp_vector over an array, compiled for every Highway target and dispatched at run
// time. Full vectors first, then the remainder one lane at a time with a one-lane tag of the
// same target; either way each element gets exp_scalar's bits.
#include "soc/engine/exp.hpp"

#include <cstddef>
#include <span>
#include <stdexcept>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/exp.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/exp-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void exp_array_target(const double* x, double* out, std::size_t n) {
  const hn::ScalableTag<double> d;
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) hn::StoreU(exp_vector(d, hn::LoadU(d, x + i)), d, out + i);
  const hn::CappedTag<double, 1> d1;
  for (; i < n; ++i) hn::StoreU(exp_vector(d1, hn::LoadU(d1, x + i)), d1, out + i);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace soc::engine {

HWY_EXPORT(exp_array_target);

void exp_array(std::span<const double> x, std::span<double> out) {
  if (out.size() != x.size())
    throw std::invalid_argument("exp_array: output size differs from input");
  HWY_DYNAMIC_DISPATCH(exp_array_target)(x.data(), out.data(), x.size());
}

}  // namespace soc::engine
#endif
