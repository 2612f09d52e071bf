#include "analysis/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace elevsim {

namespace {

uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

double sorted_quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = (v.size() - 1) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(v.size() - 1, lo + 1);
  const double f = h - lo;
  if (!std::isfinite(v[lo]) || (f > 0 && !std::isfinite(v[hi]))) return -std::numeric_limits<double>::infinity();
  return f > 0 ? v[lo] + f * (v[hi] - v[lo]) : v[lo];
}

double quantile_of(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return sorted_quantile(values, q);
}

std::vector<double> bootstrap_statistics(const std::vector<std::vector<double>>& clusters,
                                         const std::function<double(std::vector<double>&)>& statistic, int resamples,
                                         uint64_t seed) {
  if (clusters.empty()) throw std::invalid_argument("bootstrap: no clusters to resample");
  if (resamples < 1) throw std::invalid_argument("bootstrap: at least one resample");
  const uint64_t n = clusters.size();
  uint64_t state = seed;
  std::vector<double> out, pooled;
  out.reserve(resamples);
  for (int b = 0; b < resamples; ++b) {
    pooled.clear();
    for (uint64_t k = 0; k < n; ++k) {
      const auto& c = clusters[splitmix64(state) % n];  // the modulo's bias is below n / 2^64
      pooled.insert(pooled.end(), c.begin(), c.end());
    }
    out.push_back(statistic(pooled));
  }
  return out;
}

Interval percentile_interval(std::vector<double> statistics, double confidence) {
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("bootstrap: confidence must lie in (0, 1)");
  std::sort(statistics.begin(), statistics.end());
  return {sorted_quantile(statistics, 0.5 * (1 - confidence)), sorted_quantile(statistics, 0.5 * (1 + confidence))};
}

}  // namespace elevsim
