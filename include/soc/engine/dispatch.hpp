#pragma once
// Which Highway target the engine's dynamic dispatch picks on this CPU.
//
// soc_engine compiles its vector code once per x86 target Highway 1.0.3 builds by default
// (SSSE3, SSE4, AVX2, AVX3 = AVX-512, and HWY_SCALAR as the fallback) and picks the best one
// the CPU supports on the first call. Results do not depend on the choice (that is the point of
// the engine's exp and random streams); speed does, so benchmarks and manifests can record it.
namespace soc::engine {

/// The name of the target the dispatched functions (exp_array, fill_uniform) run on, e.g.
/// "AVX3", "AVX2" or "SCALAR" (hwy::TargetName).
const char* dispatch_target_name();

}  // namespace soc::engine
