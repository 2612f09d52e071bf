#include "analysis/bootstrap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "analysis/seed_statistics.h"

namespace elevsim {
namespace {

const double kInf = std::numeric_limits<double>::infinity();

double median(std::vector<double>& v) { return quantile_of(v, 0.5); }
double mean(std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }

// n values (i + 1/2) / n: the uniform distribution on [0, 1], without noise
std::vector<std::vector<double>> uniform_grid(int n) {
  std::vector<std::vector<double>> c;
  for (int i = 0; i < n; ++i) c.push_back({(i + 0.5) / n});
  return c;
}

TEST(Quantile, LinearBetweenOrderStatisticsAndMinusInfinityNextToAnUnstableRun) {
  const std::vector<double> v = {-kInf, 1, 2, 3};
  EXPECT_EQ(sorted_quantile(v, 0.0), -kInf);
  EXPECT_EQ(sorted_quantile(v, 0.2), -kInf);  // position 0.6: between -inf and 1
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 1.0 / 3), 1.0);
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 0.5), 1.5);  // position 1.5
  EXPECT_DOUBLE_EQ(sorted_quantile(v, 1.0), 3.0);
  EXPECT_DOUBLE_EQ(quantile_of({3, 1, 2}, 0.25), 1.5);
  EXPECT_TRUE(std::isnan(sorted_quantile({}, 0.5)));
}

TEST(Bootstrap, MedianOfThreeValuesHasItsExactResamplingDistribution) {
  // resampling {1, 2, 3}: the median is 1 when two or three draws are 1,
  // P = 3 (1/3)^2 (2/3) + (1/3)^3 = 7/27; 3 likewise; 2 otherwise (13/27)
  const int B = 20000;
  const std::vector<double> s = bootstrap_statistics({{1}, {2}, {3}}, median, B, 7);
  ASSERT_EQ(s.size(), static_cast<size_t>(B));
  int c1 = 0, c2 = 0, c3 = 0;
  for (double x : s) ++(x == 1 ? c1 : x == 2 ? c2 : c3);
  const double n1 = static_cast<double>(c1) / B, n2 = static_cast<double>(c2) / B, n3 = static_cast<double>(c3) / B;
  const double sd = std::sqrt(7.0 / 27 * 20.0 / 27 / B);  // of a share near 7/27
  EXPECT_NEAR(n1, 7.0 / 27, 4 * sd);
  EXPECT_NEAR(n3, 7.0 / 27, 4 * sd);
  EXPECT_NEAR(n2, 13.0 / 27, 5 * sd);
  EXPECT_EQ(c1 + c2 + c3, B);
}

TEST(Bootstrap, IntervalOfTheMeanMatchesTheNormalTheory) {
  // 400 values uniform on [0, 1]: the mean's sd is sqrt(1/12) / 20, its 95 %
  // interval half width 1.96 of them
  const auto s = bootstrap_statistics(uniform_grid(400), mean, 4000, 11);
  const Interval i = percentile_interval(s);
  const double half = 1.959964 * std::sqrt(1.0 / 12) / 20;
  EXPECT_NEAR(0.5 * (i.lo + i.hi), 0.5, 0.2 * half);
  EXPECT_NEAR(0.5 * (i.hi - i.lo), half, 0.08 * half);
}

TEST(Bootstrap, IntervalOfTheMedianMatchesItsAsymptoticSpread) {
  // the sample median of n uniform values has sd 1 / (2 f(m) sqrt(n)) = 1 / (2 sqrt(n)), f = 1
  const auto s = bootstrap_statistics(uniform_grid(400), median, 4000, 13);
  const Interval i = percentile_interval(s);
  const double half = 1.959964 / (2 * std::sqrt(400.0));
  EXPECT_NEAR(0.5 * (i.lo + i.hi), 0.5, 0.25 * half);
  EXPECT_NEAR(0.5 * (i.hi - i.lo), half, 0.2 * half);
}

TEST(Bootstrap, ResamplesWholeCarsNotRuns) {
  // 20 cars, 5 identical runs each: the cars are the sample, so the interval
  // of the mean is the 20 cars' (t interval of their means), not sqrt(5)
  // narrower as if the 100 runs were independent
  std::vector<std::vector<double>> cars;
  std::vector<double> car_means;
  for (int k = 0; k < 20; ++k) {
    const double v = (k + 0.5) / 20;
    cars.push_back(std::vector<double>(5, v));
    car_means.push_back(v);
  }
  const Interval i = percentile_interval(bootstrap_statistics(cars, mean, 4000, 17));
  const SampleSummary t = summarize(car_means);
  EXPECT_NEAR(0.5 * (i.hi - i.lo), t.half_width(), 0.2 * t.half_width());
}

TEST(Bootstrap, SameSeedSameResamplesAndMinusInfinityPropagates) {
  const auto c = uniform_grid(30);
  EXPECT_EQ(bootstrap_statistics(c, median, 50, 3), bootstrap_statistics(c, median, 50, 3));
  EXPECT_NE(bootstrap_statistics(c, median, 50, 3), bootstrap_statistics(c, median, 50, 4));
  // half the cars unstable: the 5th percentile is -inf in (nearly) every resample, so the interval's low end is too
  std::vector<std::vector<double>> half_unstable = {{-kInf}, {-kInf}, {1}, {2}};
  const Interval i = percentile_interval(bootstrap_statistics(
      half_unstable, [](auto& v) { return quantile_of(v, 0.05); }, 200, 5));
  EXPECT_EQ(i.lo, -kInf);
}

TEST(Bootstrap, RefusesNoClustersNoResamplesAndABadConfidence) {
  EXPECT_THROW(bootstrap_statistics({}, median, 10, 1), std::invalid_argument);
  EXPECT_THROW(bootstrap_statistics({{1}}, median, 0, 1), std::invalid_argument);
  EXPECT_THROW(percentile_interval({1, 2}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
