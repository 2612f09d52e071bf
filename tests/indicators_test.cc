#include "analysis/indicators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/vibration_metrics.h"

namespace elevsim {
namespace {

std::vector<double> sine(double amp, double f, double fs, size_t n) {
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = amp * std::sin(2 * std::numbers::pi * f * i / fs);
  return x;
}

TEST(Indicators, SineHasClosedFormMaxRmsAndPeakFrequency) {
  const double fs = 1000, f0 = 1000.0 / 4096 * 20;  // on a bin of the 4096-sample segment
  const auto x = sine(0.1, f0, fs, 40960);
  const Indicator ind = compute_indicator(x, fs);
  EXPECT_NEAR(ind.max, 0.1, 1e-6);
  EXPECT_NEAR(ind.rms, 0.1 / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(ind.fp_hz, f0, 1e-9);
  // the Hann window spreads the line over three bins, 1/4, 1/2, 1/4 of the
  // power in amplitude^2 ratio 1 : 4 : 1 ... the peak bin holds 2/3 of it
  const double df = fs / 4096;
  EXPECT_NEAR(ind.fp * df, (0.1 * 0.1 / 2) * (2.0 / 3.0), 1e-6);
  EXPECT_NEAR(ind.band_lo_hz, f0 - df, 1e-9);
  EXPECT_NEAR(ind.band_hi_hz, f0 + df, 1e-9);
}

TEST(Welch, ParsevalHoldsForWhiteNoise) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.3);
  std::vector<double> x(100000);
  for (auto& v : x) v = n(rng);
  const double fs = 500;
  const Spectrum s = welch_psd(x, fs);
  double integral = 0;
  for (double p : s.psd) integral += p * s.df();
  double var = 0;
  for (double v : x) var += v * v;
  var /= x.size();
  EXPECT_NEAR(integral / var, 1.0, 0.02);
  // white: flat at variance / (fs/2)
  EXPECT_NEAR(s.psd[s.psd.size() / 2] / (var / (fs / 2)), 1.0, 0.35);
}

TEST(Welch, ParsevalHoldsForASineExactly) {
  const double fs = 1000, f0 = 1000.0 / 4096 * 37;
  const auto x = sine(2.0, f0, fs, 4096 * 6);
  const Spectrum s = welch_psd(x, fs);
  double integral = 0;
  for (double p : s.psd) integral += p * s.df();
  EXPECT_NEAR(integral, 2.0 * 2.0 / 2, 1e-9);
}

TEST(VibrationMetrics, WindowDropsTheWarmup) {
  Table t;
  std::vector<double> time(20000), a(20000), zero(20000, 0.0);
  for (size_t i = 0; i < time.size(); ++i) {
    time[i] = i * 1e-3;
    a[i] = time[i] < 10 ? 5.0 : 0.01 * std::sin(2 * std::numbers::pi * 2 * time[i]);
  }
  t.add("t", time);
  t.add("a_com", a);
  for (const char* c : {"x_c", "theta", "theta_ddot", "a_floor"}) t.add(c, zero);
  const auto j = vibration_metrics(t);
  EXPECT_NEAR(j["window_s"][0].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(j["acceleration"]["max"].get<double>(), 0.01, 1e-6);
  EXPECT_NEAR(j["acceleration"]["rms"].get<double>(), 0.01 / std::sqrt(2.0), 1e-5);
}

}  // namespace
}  // namespace elevsim
