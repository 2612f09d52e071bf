// The trip report's pieces on signals with known answers: ride values per
// region, the joint-line search, the spectrogram's ridge.
#include "analysis/trip_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/band_rms.h"
#include "analysis/ride_regions.h"
#include "analysis/spectrogram.h"

namespace elevsim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(RideRegions, EachRegionMeasuresOnlyItsOwnStretchOfTheWeightedRecord) {
  // quiet for 10 s, then a 5 Hz sine of 0.1 m/s^2: the region after 12 s has
  // max pk-pk 2 x 0.1 x |Wd(5 Hz)|, the quiet region none
  const double fs = 1000, f = 5, a = 0.1;
  std::vector<double> x(static_cast<size_t>(20 * fs));
  for (size_t k = 0; k < x.size(); ++k) x[k] = k >= 10 * fs ? a * std::sin(2 * kPi * f * k / fs) : 0.0;
  const auto r = ride_over_regions(x, fs, Weighting::Wd, 0, {{"quiet", 1, 9}, {"sine", 12, 20}, {"short", 3, 3.5}});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].measured);
  EXPECT_EQ(r[0].ride.pk.max, 0);
  const double gain = std::abs(WeightingFilter(Weighting::Wd, fs).response(f));
  EXPECT_NEAR(r[1].ride.pk.max, 2 * a * gain, 0.01 * 2 * a * gain);
  EXPECT_NEAR(r[1].ride.pk.a95, 2 * a * gain, 0.01 * 2 * a * gain);
  EXPECT_NEAR(r[1].ride.rms, a * gain / std::sqrt(2.0), 0.01 * a * gain);
  EXPECT_FALSE(r[2].measured);  // shorter than the 1 s MTVV window
  const auto j = to_json(r[1], Weighting::Wd, gb10058_horizontal());
  EXPECT_DOUBLE_EQ(j["from_s"].get<double>(), 12);
  EXPECT_EQ(j["assessment"]["max_pk_pk_ok"].get<bool>(), r[1].ride.pk.max <= 0.20);
}

TEST(JointLines, FindTheLinesOfAPeriodicSignalAtKTimesVOverL) {
  // lines at 2 and 4 Hz (V = 10 m/s, L = 5 m) on a small broadband background
  const double fs = 1000;
  std::vector<double> x(static_cast<size_t>(40 * fs));
  uint64_t state = 12345;
  for (size_t k = 0; k < x.size(); ++k) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double noise = (static_cast<double>(state >> 11) * 0x1.0p-53 - 0.5) * 0.01;
    x[k] = 0.1 * std::sin(2 * kPi * 2 * k / fs) + 0.02 * std::sin(2 * kPi * 4 * k / fs) + noise;
  }
  const auto lines = joint_lines(x, fs, 5, 35, 10, 5, 3);
  ASSERT_EQ(lines.size(), 3u);
  const double df = fs / 8192;
  EXPECT_NEAR(lines[0].peak_hz, 2, df);
  EXPECT_NEAR(lines[1].peak_hz, 4, df);
  EXPECT_GT(lines[0].peak_psd, 1000 * lines[0].background_psd);
  EXPECT_GT(lines[1].peak_psd, 100 * lines[1].background_psd);
  EXPECT_LT(lines[2].peak_psd, 10 * lines[2].background_psd);  // nothing at 6 Hz
  EXPECT_TRUE(joint_lines(x, fs, 5, 35, 10, 0, 3).empty());    // no joints, no lines
}

TEST(Spectrogram, RidgeFollowsALinearChirp) {
  // f(t) = 1 + 0.5 t Hz: each frame's maximum at the frame centre's frequency
  const double fs = 500;
  std::vector<double> x(static_cast<size_t>(20 * fs));
  for (size_t k = 0; k < x.size(); ++k) {
    const double t = k / fs;
    x[k] = std::sin(2 * kPi * (t + 0.25 * t * t));
  }
  const Spectrogram s = spectrogram(x, fs, 1024, 256);
  ASSERT_GT(s.t_s.size(), 20u);
  const double df = s.f_hz[1] - s.f_hz[0];
  for (size_t i = 0; i < s.t_s.size(); ++i) {
    size_t best = 0;
    for (size_t k = 1; k < s.f_hz.size(); ++k)
      if (s.psd[i][k] > s.psd[i][best]) best = k;
    EXPECT_NEAR(s.f_hz[best], 1 + 0.5 * s.t_s[i], 1.5 * df) << "frame at " << s.t_s[i] << " s";
  }
  EXPECT_THROW(spectrogram(std::vector<double>(100, 0.0), fs, 1024, 256), std::invalid_argument);
}

TEST(BandRms, SineOfOneWavelengthFallsInItsBandAlone) {
  // 2e-4 m at a 2.5 m wavelength plus 5e-5 m at 0.5 m, 100 m at 1 cm: RMS a / sqrt(2) in each band
  const double ds = 0.01;
  std::vector<double> x(10000);
  for (size_t k = 0; k < x.size(); ++k)
    x[k] = 2e-4 * std::sin(2 * kPi * k * ds / 2.5) + 5e-5 * std::cos(2 * kPi * k * ds / 0.5) + 1e-3;
  const auto r = band_rms(x, ds, {{1, 5}, {0.2, 1}, {5, 20}, {0.2, 20}});
  EXPECT_NEAR(r[0], 2e-4 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r[1], 5e-5 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r[2], 0, 1e-9);  // the mean is removed
  EXPECT_NEAR(r[3], std::hypot(2e-4, 5e-5) / std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace elevsim
