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

/// Draws an index with probability P(a). Uses one uniform draw.
inline std::size_t softmax_sample(std::span<const double> values, double tau, Rng& rng) {
  if (!(tau > 0.0) || !std::isfinite(tau)) detail::bad_temperature(tau);
  constexpr std::size_t kStack = 16;
  const std::size_t n = values.size();
  if (n > kStack) return detail::softmax_sample_large(values, tau, rng);
  double m = values[0];
  for (std::size_t i = 1; i < n; ++i) m = values[i] > m ? values[i] : m;
  const double inv = 1.0 / tau;
  double w[kStack];
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    w[i] = std::exp((values[i] - m) * inv);
    total += w[i];
  }
  double u = rng.uniform() * total;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    u -= w[i];
    if (u < 0.0) return i;
  }
  // Rounding can leave u a hair above 0 after the last subtraction; the last
  // index with non-zero weight takes it.
  std::size_t last = n - 1;
  while (last > 0 && w[last] == 0.0) --last;
  return last;
}

}  // namespace soc
