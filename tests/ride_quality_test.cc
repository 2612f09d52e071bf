#include "analysis/ride_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace elevsim {
namespace {

// ISO 2631-1 Table 3 weighting factors (x 1000) at one-third-octave frequencies
struct Factor {
  double f_hz, wk, wd;
};
const Factor kTable[] = {{0.5, 418, 853},  {1.0, 482, 1011}, {2.0, 531, 890},  {4.0, 967, 512},
                         {5.0, 1039, 409}, {8.0, 1036, 253}, {16.0, 768, 125}, {31.5, 405, 63.2}};

TEST(FrequencyWeighting, AnalogueDefinitionMatchesTheStandardsFactors) {
  for (const auto& t : kTable) {
    EXPECT_NEAR(std::abs(weighting_analog(Weighting::Wk, t.f_hz)) * 1000, t.wk, 0.006 * t.wk) << t.f_hz;
    EXPECT_NEAR(std::abs(weighting_analog(Weighting::Wd, t.f_hz)) * 1000, t.wd, 0.006 * t.wd) << t.f_hz;
  }
}

TEST(FrequencyWeighting, DigitalFilterFollowsTheAnalogueWithinHalfADecibel) {
  for (double fs : {1000.0, 2000.0}) {
    for (Weighting w : {Weighting::Wd, Weighting::Wk}) {
      const WeightingFilter filter(w, fs);
      for (double f = 0.5; f <= 80.0; f *= std::pow(2.0, 1.0 / 12)) {
        const double db = 20 * std::log10(std::abs(filter.response(f)) / std::abs(weighting_analog(w, f)));
        EXPECT_LT(std::abs(db), 0.5) << weighting_name(w) << " at " << f << " Hz, fs " << fs;
      }
    }
  }
}

TEST(RideQuality, SineGivesTheWeightedRmsAndPeakToPeak) {
  const double fs = 1000, f = 5.0, amp = 0.2;
  std::vector<double> a(60000);
  for (size_t i = 0; i < a.size(); ++i) a[i] = amp * std::sin(2 * std::numbers::pi * f * i / fs);
  const RideQuality r = ride_quality(a, fs, Weighting::Wd, 20000);  // 20 s to settle the 0.4 Hz high-pass
  const double gain = std::abs(WeightingFilter(Weighting::Wd, fs).response(f));
  EXPECT_NEAR(r.rms, amp * gain / std::sqrt(2.0), 1e-3 * amp * gain);
  EXPECT_NEAR(r.pk.max, 2 * amp * gain, 5e-3 * amp * gain);
  EXPECT_NEAR(r.pk.a95, 2 * amp * gain, 5e-3 * amp * gain);
  EXPECT_NEAR(r.mtvv, r.rms, 1e-3 * r.rms);
}

TEST(RideQuality, A95OfAConstructedSignal) {
  // 101 half-cycles of a 1 Hz sine whose k-th half-cycle has amplitude k:
  // peak-to-peak values (k-1) + k for the 99 complete pairs inside the record
  std::vector<double> x;
  const int per_half = 51;  // odd: the middle sample is the crest
  for (int k = 1; k <= 101; ++k)
    for (int i = 0; i < per_half; ++i)
      x.push_back((k % 2 ? 1 : -1) * k * std::sin(std::numbers::pi * (i + 0.5) / per_half));
  const PeakToPeak p = peak_to_peak(x);
  // complete half-cycles 2..100 (first and last are cut by the record): pairs (2,3) .. (99,100)
  ASSERT_EQ(p.count, 98u);
  EXPECT_NEAR(p.max, 99 + 100, 1e-9);
  // values 5, 7, ..., 199 sorted; nearest rank ceil(0.95 * 98) = 94 -> 5 + 2 * 93
  EXPECT_NEAR(p.a95, 5 + 2 * 93, 1e-9);
}

TEST(RideQuality, VibrationDoseValueOfASine) {
  // mean of sin^4 is 3/8: VDV = (3/8 A^4 T)^(1/4)
  const double fs = 1000, amp = 0.3, T = 16;
  std::vector<double> a(static_cast<size_t>(T * fs));
  for (size_t i = 0; i < a.size(); ++i) a[i] = amp * std::sin(2 * std::numbers::pi * 2.0 * i / fs);
  EXPECT_NEAR(vibration_dose_value(a, fs), std::pow(3.0 / 8 * std::pow(amp, 4) * T, 0.25), 1e-9);
}

TEST(RideQuality, MtvvFindsTheWorstSecond) {
  const double fs = 1000;
  std::vector<double> a(10000, 0.0);
  for (size_t i = 4000; i < 5000; ++i) a[i] = (i % 2 ? 0.5 : -0.5);
  EXPECT_NEAR(mtvv(a, fs), 0.5, 1e-12);
  EXPECT_THROW(mtvv(std::vector<double>(10, 1.0), fs), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
