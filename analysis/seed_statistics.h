#pragma once
// Statistics over the seeds of a benchmark: each seed is one independent
// rail and sensor-noise draw, so a number over seeds is a sample mean with a
// spread. The 95 % confidence interval is Student's t over the seeds:
//   mean ± t_{(1+c)/2, n-1} · s / √n,
// with s the sample standard deviation (divisor n - 1). Paired differences
// (two controllers on the same seeds) take the difference seed by seed first,
// which removes the part of the spread the two share (the rail's luck).

#include <cstdint>
#include <utility>
#include <vector>

namespace elevsim {

// the p-quantile of Student's t with df degrees of freedom (Boost.Math);
// throws std::invalid_argument unless 0 < p < 1 and df > 0
double student_t_quantile(double p, double df);

struct SampleSummary {
  double mean = 0;
  double std = 0;               // sample standard deviation (divisor n - 1)
  double ci_lo = 0, ci_hi = 0;  // confidence interval of the mean
  int n = 0;
  double half_width() const { return 0.5 * (ci_hi - ci_lo); }
};

// mean, sample std and the t interval of the mean; throws std::invalid_argument
// for fewer than two values (no spread), a non-finite value, or a confidence
// outside (0, 1)
SampleSummary summarize(const std::vector<double>& values, double confidence = 0.95);

// one value per seed
using SeedValues = std::vector<std::pair<uint64_t, double>>;

// summarize(a[seed] - b[seed]) over the seeds, matched by seed whatever the
// order of either list; throws std::invalid_argument naming the seed when a
// seed is in one list and not the other, or twice in one list
SampleSummary paired_difference(const SeedValues& a, const SeedValues& b, double confidence = 0.95);

}  // namespace elevsim
