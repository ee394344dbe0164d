#pragma once
// Softmax (Boltzmann) action selection, paper eq. 1:
//
//     P(a) = exp(Q(a)/tau) / sum_b exp(Q(b)/tau)
//
// computed as exp((Q(a) - max_b Q(b)) / tau), so the largest term is exp(0) = 1,
// the denominator is in [1, n] and nothing overflows: the result is finite and
// correct for temperatures from 1e-6 to 1e6 and values from -1e6 to 1e6 (and
// beyond; terms that underflow are exactly the ones whose probability is below
// ~1e-308). Ties at the maximum share its probability equally.
//
// Preconditions, checked: tau > 0 and finite (std::invalid_argument), values
// non-empty and finite (std::invalid_argument from softmax_probabilities; the
// sampler checks only the temperature, it is the hot path).
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

#include "soc/core/random.hpp"

namespace soc {

/// Writes P(a) for every a into `out` (same size as `values`).
void softmax_probabilities(std::span<const double> values, double tau, std::span<double> out);
std::vector<double> softmax_probabilities(std::span<const double> values, double tau);

namespace detail {
[[noreturn]] void bad_temperature(double tau);
std::size_t softmax_sample_large(std::span<const double> values, double tau, Rng& rng);
}  // namespace detail

/// Exponents below this give a weight of 0 in softmax_sample (see there).
inline constexpr double kNegligibleExponent = -38.0;

namespace detail {
// The sampler for a compile-time number of values N <= 16 (the loops unroll).
template <std::size_t N>
inline std::size_t softmax_sample_fixed(const double* values, double tau, Rng& rng) {
  std::size_t arg = 0;
  for (std::size_t i = 1; i < N; ++i) arg = values[i] > values[arg] ? i : arg;
  const double m = values[arg];
  const double inv = 1.0 / tau;
  double w[N];
  double total = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    // exp(0) = 1 at the maximum. Below x = -38 the weight is under 3.2e-17 of
    // the maximum's, finer than the 2^-53 grid of the uniform draw that picks
    // the action: such an action could be drawn with probability 0 or 2^-53
    // depending on where the grid falls. It is given weight 0, which saves the
    // exponential for the near-greedy choices that dominate a run.
    const double x = (values[i] - m) * inv;
    w[i] = i == arg ? 1.0 : x < kNegligibleExponent ? 0.0 : std::exp(x);
    total += w[i];
  }
  // Inverse-CDF draw without data-dependent branches: the index is the number
  // of cumulative weights at or below u (those branches mispredict at high tau).
  const double u = rng.uniform() * total;
  double cumulative = 0.0;
  std::size_t index = 0;
  for (std::size_t i = 0; i + 1 < N; ++i) {
    cumulative += w[i];
    index += cumulative <= u ? 1 : 0;
  }
  // Rounding can put u at or above the sum of all but zero-weight trailing
  // entries; the last index with non-zero weight takes it.
  while (index > 0 && w[index] == 0.0) --index;
  return index;
}
}  // namespace detail

/// Draws an index with probability P(a). Uses one uniform draw.
inline std::size_t softmax_sample(std::span<const double> values, double tau, Rng& rng) {
  if (!(tau > 0.0) || !std::isfinite(tau)) detail::bad_temperature(tau);
  switch (values.size()) {
    case 1: return detail::softmax_sample_fixed<1>(values.data(), tau, rng);
    case 2: return detail::softmax_sample_fixed<2>(values.data(), tau, rng);
    case 3: return detail::softmax_sample_fixed<3>(values.data(), tau, rng);
    case 4: return detail::softmax_sample_fixed<4>(values.data(), tau, rng);
    case 5: return detail::softmax_sample_fixed<5>(values.data(), tau, rng);
    case 6: return detail::softmax_sample_fixed<6>(values.data(), tau, rng);
    case 8: return detail::softmax_sample_fixed<8>(values.data(), tau, rng);
    default: return detail::softmax_sample_large(values, tau, rng);
  }
}

}  // namespace soc
