#pragma once
// Quantiles and bootstrap intervals over a population of cars (elevsim
// benchmark --population). The runs of one car (its seeds) are not
// independent of each other: they share the car. So the bootstrap resamples
// whole cars (clusters) with replacement, keeps each drawn car's runs, and
// takes the statistic of the pooled runs; the 95 % interval is the percentile
// interval of B such statistics (Efron and Tibshirani, An Introduction to the
// Bootstrap, ch. 13). -inf stands for a run with no value that ranks below
// every other (a run the engine stopped); a quantile that falls on or next to
// one is -inf.

#include <cstdint>
#include <functional>
#include <vector>

namespace elevsim {

// the q-quantile (0 <= q <= 1) of values sorted ascending, linear between
// order statistics (position (n - 1) q); -inf when it falls on or next to a
// -inf; NaN for no values
double sorted_quantile(const std::vector<double>& sorted, double q);
// sorted_quantile of the values (sorted here)
double quantile_of(std::vector<double> values, double q);

// the statistic of B resamples: each resample draws clusters.size() clusters
// with replacement (uniformly, from a splitmix64 stream of `seed`: the same on
// every machine) and passes their values, pooled, to `statistic`. Throws
// std::invalid_argument for no clusters or B < 1
std::vector<double> bootstrap_statistics(const std::vector<std::vector<double>>& clusters,
                                         const std::function<double(std::vector<double>&)>& statistic, int resamples,
                                         uint64_t seed);

struct Interval {
  double lo = 0, hi = 0;
};
// the percentile interval of the statistic: its (1 - c)/2 and (1 + c)/2
// quantiles over the resamples; throws std::invalid_argument unless 0 < c < 1
Interval percentile_interval(std::vector<double> statistics, double confidence = 0.95);

// the default of every population interval: B, and the stream's seed
inline constexpr int kBootstrapResamples = 2000;
inline constexpr uint64_t kBootstrapSeed = 20261223;

}  // namespace elevsim
