// dispatch_target_name: a function compiled for every target, asked through the same dispatch
// table mechanism as the engine's other entry points, so it names the target they run on.
#include "soc/engine/dispatch.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/engine/dispatch.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace soc::engine::HWY_NAMESPACE {
const char* target_name() {
  return hwy::TargetName(HWY_TARGET);
}
}  // namespace soc::engine::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace soc::engine {
HWY_EXPORT(target_name);
const char* dispatch_target_name() {
  return HWY_DYNAMIC_DISPATCH(target_name)();
}
}  // namespace soc::engine
#endif
