#include "soc/core/softmax.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace soc {

namespace detail {
void bad_temperature(double tau) {
  throw std::invalid_argument(fmt::format("softmax temperature must be finite and > 0, got {}", tau));
}

std::size_t softmax_sample_large(std::span<const double> values, double tau, Rng& rng) {
  std::vector<double> w(values.size());
  const double total = softmax_weights(values.data(), values.size(), tau, w.data());
  return draw_index(w.data(), w.size(), total, rng);
}

void bad_values() {
  throw std::invalid_argument("softmax values must be finite (a value is NaN or +inf)");
}
}  // namespace detail

void softmax_probabilities(std::span<const double> values, double tau, std::span<double> out) {
  if (!(tau > 0.0) || !std::isfinite(tau)) detail::bad_temperature(tau);
  if (values.empty()) throw std::invalid_argument("softmax needs at least one value");
  if (out.size() != values.size()) throw std::invalid_argument("softmax output size differs from input");
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("softmax value must be finite, got {}", v));
  }
  const double m = *std::max_element(values.begin(), values.end());
  double total = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[i] = std::exp((values[i] - m) / tau);
    total += out[i];
  }
  for (double& p : out) p /= total;
}

std::vector<double> softmax_probabilities(std::span<const double> values, double tau) {
  std::vector<double> out(values.size());
  softmax_probabilities(values, tau, out);
  return out;
}

double softmax_entropy(std::span<const double> values, double tau) {
  std::vector<double> p(values.size());
  softmax_probabilities(values, tau, p);
  double h = 0.0;
  for (double x : p) {
    if (x > 0.0) h -= x * std::log(x);
  }
  return h;
}

int greedy_action(std::span<const double> q, Rng& rng) {
  double best = q[0];
  int ties = 1;
  for (std::size_t i = 1; i < q.size(); ++i) {
    if (q[i] > best) {
      best = q[i];
      ties = 1;
    } else if (q[i] == best) {
      ++ties;
    }
  }
  if (ties == 1) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      if (q[i] == best) return static_cast<int>(i);
    }
  }
  auto pick = static_cast<int>(rng.below(static_cast<std::uint64_t>(ties)));
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q[i] == best && pick-- == 0) return static_cast<int>(i);
  }
  return 0;
}

}  // namespace soc
