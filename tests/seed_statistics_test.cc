#include "analysis/seed_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace elevsim {
namespace {

TEST(StudentT, QuantileMatchesClosedFormsAndTables) {
  // df 1: Cauchy, t_p = tan(pi (p - 1/2)); df 2: t_p = (2p - 1) / sqrt(2 p (1 - p))
  EXPECT_NEAR(student_t_quantile(0.975, 1), std::tan(M_PI * 0.475), 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 0.95 / std::sqrt(2 * 0.975 * 0.025), 1e-9);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776445, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262157, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 19), 2.093024, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959964, 1e-6);  // the normal's
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.776445, 1e-6);
}

TEST(StudentT, RejectsProbabilitiesOutsideTheOpenUnitIntervalAndNonPositiveDf) {
  EXPECT_THROW(student_t_quantile(0, 4), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(1, 4), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.5, 0), std::invalid_argument);
}

TEST(SeedStatistics, TwoValuesGiveTheCauchyInterval) {
  // {1, 3}: mean 2, s = sqrt(2), half width t_{0.975,1} s / sqrt(2) = tan(0.475 pi)
  const SampleSummary s = summarize({1, 3});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_NEAR(s.std, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.ci_lo, 2 - 12.7062047, 1e-6);
  EXPECT_NEAR(s.ci_hi, 2 + 12.7062047, 1e-6);
  EXPECT_NEAR(s.half_width(), 12.7062047, 1e-6);
}

TEST(SeedStatistics, FiveValuesGiveTheHandWorkedInterval) {
  // {1..5}: mean 3, s^2 = 10 / 4, half width 2.776445 sqrt(2.5) / sqrt(5) = 2.776445 / sqrt(2)
  const SampleSummary s = summarize({4, 2, 5, 1, 3});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_NEAR(s.std, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(s.half_width(), 2.776445 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(s.ci_lo + s.ci_hi, 6, 1e-12);
}

TEST(SeedStatistics, EqualValuesHaveNoSpread) {
  const SampleSummary s = summarize({0.7, 0.7, 0.7});
  EXPECT_NEAR(s.std, 0, 1e-15);
  EXPECT_NEAR(s.ci_lo, 0.7, 1e-15);
  EXPECT_NEAR(s.ci_hi, 0.7, 1e-15);
}

TEST(SeedStatistics, RejectsFewerThanTwoValuesAndNonFiniteOnes) {
  EXPECT_THROW(summarize({}), std::invalid_argument);
  EXPECT_THROW(summarize({1.0}), std::invalid_argument);
  EXPECT_THROW(summarize({1.0, NAN}), std::invalid_argument);
  EXPECT_THROW(summarize({1.0, 2.0}, 1.0), std::invalid_argument);
}

TEST(PairedDifference, DifferencesSeedBySeed) {
  // d = 1, 2, 3: mean 2, s = 1, half width t_{0.975,2} / sqrt(3)
  const SampleSummary d = paired_difference({{1, 10}, {2, 12}, {3, 15}}, {{1, 9}, {2, 10}, {3, 12}});
  EXPECT_EQ(d.n, 3);
  EXPECT_DOUBLE_EQ(d.mean, 2);
  EXPECT_NEAR(d.std, 1, 1e-12);
  EXPECT_NEAR(d.half_width(), 4.302653 / std::sqrt(3.0), 1e-6);
}

TEST(PairedDifference, ShuffledInputGivesTheSameResult) {
  const SeedValues a = {{7, 81.5}, {3, 86.0}, {11, 79.2}, {5, 84.4}};
  const SeedValues b = {{3, 90.1}, {5, 88.0}, {7, 85.5}, {11, 84.0}};
  const SeedValues a_shuffled = {{11, 79.2}, {5, 84.4}, {7, 81.5}, {3, 86.0}};
  const SeedValues b_shuffled = {{7, 85.5}, {11, 84.0}, {3, 90.1}, {5, 88.0}};
  const SampleSummary x = paired_difference(a, b), y = paired_difference(a_shuffled, b_shuffled);
  EXPECT_EQ(x.mean, y.mean);
  EXPECT_EQ(x.std, y.std);
  EXPECT_EQ(x.ci_lo, y.ci_lo);
  EXPECT_EQ(x.ci_hi, y.ci_hi);
  EXPECT_EQ(x.n, 4);
}

TEST(PairedDifference, RemovesTheSpreadBothControllersShare) {
  // a seed's luck moves both alike: the pair differs by 2 on every seed
  const SeedValues a = {{1, 70}, {2, 90}, {3, 75}}, b = {{1, 68}, {2, 88}, {3, 73}};
  const SampleSummary d = paired_difference(a, b);
  EXPECT_NEAR(d.mean, 2, 1e-12);
  EXPECT_NEAR(d.half_width(), 0, 1e-12);
  EXPECT_GT(summarize({70, 90, 75}).half_width(), 10);
}

TEST(PairedDifference, RejectsUnmatchedOrRepeatedSeeds) {
  EXPECT_THROW(paired_difference({{1, 1}, {2, 2}}, {{1, 1}, {3, 2}}), std::invalid_argument);
  EXPECT_THROW(paired_difference({{1, 1}, {2, 2}}, {{1, 1}, {2, 2}, {3, 3}}), std::invalid_argument);
  EXPECT_THROW(paired_difference({{1, 1}, {1, 2}}, {{1, 1}, {2, 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
