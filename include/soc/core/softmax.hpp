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

/// Shannon entropy (nats) of the softmax distribution: 0 for a certain choice,
/// log(n) for a uniform one. Same preconditions as softmax_probabilities.
double softmax_entropy(std::span<const double> values, double tau);

/// Exponents below this give a weight of 0 in softmax_sample (see softmax_weights).
inline constexpr double kNegligibleExponent = -38.0;

namespace detail {
[[noreturn]] void bad_temperature(double tau);
[[noreturn]] void bad_values();

// The sampling weights w[i] = exp((v[i] - max v) / tau), with two shortcuts that
// change nothing measurable: a value equal to the maximum gets exactly 1 (also
// when 1/tau overflows), and an exponent below -38 gets 0. Below e^-38 = 3.1e-17
// of the maximum's weight an action is finer than the 2^-53 grid of the uniform
// draw that picks it: it could be drawn with probability 0 or 2^-53 depending on
// where the grid falls. Skipping its exponential saves the call in the
// near-greedy steps that dominate a run. Returns the total; throws
// std::invalid_argument when a value is NaN or +inf.
inline double softmax_weights(const double* values, std::size_t n, double tau, double* w) {
  double m = values[0];
  for (std::size_t i = 1; i < n; ++i) m = values[i] > m ? values[i] : m;
  const double inv = 1.0 / tau;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double diff = values[i] - m;
    const double x = diff * inv;
    w[i] = diff == 0.0 ? 1.0 : x < kNegligibleExponent ? 0.0 : std::exp(x);
    total += w[i];
  }
  if (!(total >= 1.0) || !std::isfinite(total)) bad_values();  // NaN, or inf - inf at an infinite maximum
  return total;
}

// Inverse-CDF draw without data-dependent branches: the index is the number of
// cumulative weights at or below u (those branches mispredict at high tau).
inline std::size_t draw_index(const double* w, std::size_t n, double total, Rng& rng) {
  const double u = rng.uniform() * total;
  double cumulative = 0.0;
  std::size_t index = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    cumulative += w[i];
    index += cumulative <= u ? 1 : 0;
  }
  // Rounding can put u at or above the sum of all but zero-weight trailing
  // entries; the last index with non-zero weight takes it.
  while (index > 0 && w[index] == 0.0) --index;
  return index;
}

// The sampler for a compile-time number of values (the loops unroll).
template <std::size_t N>
inline std::size_t softmax_sample_fixed(const double* values, double tau, Rng& rng) {
  double w[N];
  const double total = softmax_weights(values, N, tau, w);
  return draw_index(w, N, total, rng);
}

std::size_t softmax_sample_large(std::span<const double> values, double tau, Rng& rng);
}  // namespace detail

/// Draws an index with probability P(a). Uses one uniform draw.
inline std::size_t softmax_sample(std::span<const double> values, double tau, Rng& rng) {
  if (!(tau > 0.0) || !std::isfinite(tau)) detail::bad_temperature(tau);
  switch (values.size()) {
    case 0: detail::bad_values();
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

/// A greedy action: the highest value, ties broken uniformly with one draw (rng.below(ties)),
/// none when the maximum is unique.
int greedy_action(std::span<const double> q, Rng& rng);

}  // namespace soc
