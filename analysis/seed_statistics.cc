#include "analysis/seed_statistics.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace elevsim {

double student_t_quantile(double p, double df) {
  if (!(p > 0 && p < 1))
    throw std::invalid_argument("student_t_quantile: p must be in (0, 1), got " + std::to_string(p));
  if (!(df > 0)) throw std::invalid_argument("student_t_quantile: df must be positive, got " + std::to_string(df));
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

SampleSummary summarize(const std::vector<double>& x, double confidence) {
  if (x.size() < 2)
    throw std::invalid_argument("summarize: a spread needs at least 2 values, got " + std::to_string(x.size()));
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("summarize: confidence must be in (0, 1), got " + std::to_string(confidence));
  const double n = static_cast<double>(x.size());
  double sum = 0;
  for (double v : x) {
    if (!std::isfinite(v)) throw std::invalid_argument("summarize: a value is not finite");
    sum += v;
  }
  SampleSummary s;
  s.n = static_cast<int>(x.size());
  s.mean = sum / n;
  double ss = 0;  // about the mean: no cancellation
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / (n - 1));
  const double h = student_t_quantile(0.5 * (1 + confidence), n - 1) * s.std / std::sqrt(n);
  s.ci_lo = s.mean - h;
  s.ci_hi = s.mean + h;
  return s;
}

namespace {
std::map<uint64_t, double> by_seed(const SeedValues& v, const char* which) {
  std::map<uint64_t, double> m;
  for (const auto& [seed, value] : v)
    if (!m.emplace(seed, value).second)
      throw std::invalid_argument(std::string("paired_difference: seed ") + std::to_string(seed) + " is twice in " +
                                  which);
  return m;
}
}  // namespace

SampleSummary paired_difference(const SeedValues& a, const SeedValues& b, double confidence) {
  const auto ma = by_seed(a, "the first list"), mb = by_seed(b, "the second list");
  std::vector<double> d;  // in seed order
  for (const auto& [seed, va] : ma) {
    const auto it = mb.find(seed);
    if (it == mb.end())
      throw std::invalid_argument("paired_difference: seed " + std::to_string(seed) + " is not in the second list");
    d.push_back(va - it->second);
  }
  for (const auto& [seed, vb] : mb)
    if (!ma.count(seed))
      throw std::invalid_argument("paired_difference: seed " + std::to_string(seed) + " is not in the first list");
  return summarize(d, confidence);
}

}  // namespace elevsim
