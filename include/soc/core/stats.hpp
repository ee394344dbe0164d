#pragma once
// Summary statistics over runs: mean, median, and a percentile bootstrap
// confidence interval of the mean (Efron & Tibshirani 1993, ch. 13).
#include <cstddef>
#include <span>

#include "soc/core/random.hpp"

namespace soc {

double mean(std::span<const double> xs);
/// Median (the mean of the two middle values for an even count); copies its input.
double median(std::span<const double> xs);
/// Linear-interpolated quantile q in [0, 1] of a sorted sample.
double quantile_sorted(std::span<const double> sorted, double q);

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// Percentile bootstrap interval of the mean at `level` (e.g. 0.95) from
/// `resamples` resamples drawn with `rng`. One value gives a zero-width interval.
Interval bootstrap_mean_ci(std::span<const double> xs, int resamples, double level, Rng& rng);

/// Spearman's rank correlation of paired samples (ties get their average rank);
/// NaN when fewer than two pairs or when either sample is constant.
double spearman(std::span<const double> x, std::span<const double> y);

}  // namespace soc
