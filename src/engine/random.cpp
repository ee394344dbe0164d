// fill_uniform: one uniform per run of a PhiloxBatch, compiled for every Highway target and
// dispatched at run time. Full vectors of runs first, then the remainder one run at a time with
// a one-lane tag; which runs share a vector does not change any run's numbers.
#include "soc/engine/random.hpp"

#include <cstddef>
#include <span>
#include <stdexcept>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/random.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "soc/engine/random-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class D>
HWY_INLINE void uniform_at(D d, PhiloxBatch& batch, std::size_t i, double* out) {
  const hn::RebindToUnsigned<D> du;
  hn::Vec<decltype(du)> key, position, spare;
  load_streams(du, batch, i, key, position, spare);
  const auto all = hn::FirstN(d, hn::Lanes(d));
  hn::StoreU(uniform_vector(d, key, batch.substream, position, spare, all), d, out + i);
  store_streams(du, batch, i, position, spare);
}

void fill_uniform_target(PhiloxBatch& batch, double* out) {
  const hn::ScalableTag<double> d;
  const std::size_t n = batch.size();
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) uniform_at(d, batch, i, out);
  for (; i < n; ++i) uniform_at(hn::CappedTag<double, 1>(), batch, i, out);
}

}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace soc::engine {

HWY_EXPORT(fill_uniform_target);

void fill_uniform(PhiloxBatch& batch, std::span<double> out) {
  if (out.size() != batch.size())
    throw std::invalid_argument("fill_uniform: output size differs from the batch");
  if (batch.position.size() != batch.size() || batch.spare.size() != batch.size()) {
    throw std::invalid_argument("fill_uniform: the batch's arrays differ in size");
  }
  HWY_DYNAMIC_DISPATCH(fill_uniform_target)(batch, out.data());
}

}  // namespace soc::engine
#endif
