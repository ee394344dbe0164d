#pragma once
// Which Highway target the engine's dynamic dispatch picks on this CPU.
//
// soc_core compiles the engine's vector code once per x86 target Highway 1.0.3 builds by default
// (SSSE3, SSE4, AVX2, AVX3 = AVX-512, and HWY_SCALAR as the fallback) and picks the best one
// the CPU supports on the first call. Results do not depend on the choice (that is the point of
// the engine's exp and random streams); speed does, so benchmarks and manifests can record it.
//
// What Highway 1.0.3 with Debian 12's GCC 12.2 does, and the engine has to live with:
//   - The fallback is HWY_SCALAR (one lane), not HWY_EMU128: Highway disables EMU128 for GCC
//     before 12.3 (GCC bug 106322). Code must compile for one-lane vectors, where some
//     reinterpretations (a 64-bit lane as two 32-bit lanes) are not available.
//   - With the default flags (x86-64 baseline) the static target is HWY_SCALAR: code that is not
//     compiled through hwy/foreach_target.h and called through HWY_DYNAMIC_DISPATCH gets no SIMD.
//     -march=x86-64-v3 does not help (its static target is SSSE3: Highway's SSE4 and AVX2 also
//     want AES and PCLMUL).
//   - AVX3_DL (Ice Lake, Zen 4) is only compiled with HWY_WANT_AVX3_DL; without it such CPUs
//     run AVX3, which makes no difference for double arithmetic. And with -march=native on such
//     a CPU the 1.0.3 headers stop with "#error Logic error: best baseline should be included in
//     dynamic targets" unless HWY_WANT_AVX3_DL is defined (detect_targets.h tests an undefined
//     HWY_BASELINE instead of HWY_BASELINE_TARGETS).
//   - hn::MulAdd is fused on AVX2/AVX3 but a multiply and an add on SSSE3/SSE4/SCALAR, and GCC's
//     default -ffp-contract=fast fuses plain multiplies and adds on the AVX2/AVX3 targets only:
//     the engine uses neither fusion (exp.hpp) and compiles with -ffp-contract=off.
namespace soc::engine {

/// The name of the target the dispatched functions (exp_array, fill_uniform) run on, e.g.
/// "AVX3", "AVX2" or "SCALAR" (hwy::TargetName).
const char* dispatch_target_name();

}  // namespace soc::engine
