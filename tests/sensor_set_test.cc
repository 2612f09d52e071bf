// The sensor sets and the sensors' low-pass, without the engine.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "controllers/instrumentation.h"

extern std::atomic<long> g_allocations;  // tests/rls_test.cc

namespace elevsim {
namespace {

TEST(SensorSet, IdealIsTheEarlierDensitiesWithNoBandwidthAndNoCoupling) {
  const SensorSet& s = sensor_set("ideal");
  const SensorDensities before;
  EXPECT_EQ(s.density.accel, before.accel);
  EXPECT_EQ(s.density.tilt, before.tilt);
  EXPECT_EQ(s.density.rate, before.rate);
  EXPECT_EQ(s.density.gap, before.gap);
  EXPECT_EQ(s.density.force, before.force);
  EXPECT_FALSE(s.response.any());
  EXPECT_EQ(before.tilt, 1e-7);  // the numbers of the earlier results
  EXPECT_EQ(before.gap, 1e-7);
}

TEST(SensorSet, RealSetsAreNoQuieterThanIdealAndTheirInclinometerReadsAcceleration) {
  const SensorSet& ideal = sensor_set("ideal");
  for (const char* name : {"typical", "low-cost"}) {
    const SensorSet& s = sensor_set(name);
    EXPECT_GE(s.density.accel, ideal.density.accel) << name;
    EXPECT_GT(s.density.tilt, ideal.density.tilt) << name;
    EXPECT_GT(s.density.rate, ideal.density.rate) << name;
    EXPECT_GT(s.density.gap, ideal.density.gap) << name;
    EXPECT_GT(s.density.force, ideal.density.force) << name;
    for (double f :
         {s.response.accel_hz, s.response.tilt_hz, s.response.rate_hz, s.response.gap_hz, s.response.force_hz})
      EXPECT_GT(f, 0.0) << name;
    EXPECT_TRUE(s.response.tilt_reads_lateral_acceleration) << name;
  }
  // low-cost is noisier and slower than typical, sensor by sensor
  const SensorSet &t = sensor_set("typical"), &l = sensor_set("low-cost");
  EXPECT_GT(l.density.accel, t.density.accel);
  EXPECT_GT(l.density.tilt, t.density.tilt);
  EXPECT_LT(l.response.tilt_hz, t.response.tilt_hz);
  EXPECT_LT(l.response.accel_hz, t.response.accel_hz);
}

TEST(SensorSet, AnUnknownNameThrowsNamingTheSets) {
  try {
    sensor_set("perfect");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'perfect'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ideal, typical or low-cost"), std::string::npos) << e.what();
  }
}

TEST(FirstOrderLowPass, StepResponseIsTheClosedForm) {
  // x = 1 from sample 0 on, at rest before: the input rises linearly over the
  // period before sample 0, so y_k = 1 - c a^k, a = exp(-w T), c = (1 - a)/(w T)
  const double f_c = 10, T = 1e-3, wT = 2 * M_PI * f_c * T;
  const double a = std::exp(-wT), c = (1 - a) / wT;
  FirstOrderLowPass f(f_c, T);
  for (int k = 0; k < 500; ++k) ASSERT_NEAR(f.step(1.0), 1 - c * std::pow(a, k), 1e-12) << k;
}

TEST(FirstOrderLowPass, IsExactForARamp) {
  // x(t) = t from t = 0: y(t) = t - (1 - exp(-w t)) / w, the continuous solution
  const double f_c = 5, T = 1e-3, w = 2 * M_PI * f_c;
  FirstOrderLowPass f(f_c, T);
  for (int k = 0; k < 1000; ++k) {
    const double t = k * T;
    ASSERT_NEAR(f.step(t), t - (1 - std::exp(-w * t)) / w, 1e-13) << k;
  }
}

TEST(FirstOrderLowPass, NoCornerPassesTheSignalAndAResetIsAtRest) {
  FirstOrderLowPass none(0, 1e-3);
  EXPECT_FALSE(none.on());
  EXPECT_EQ(none.step(0.123456789), 0.123456789);
  FirstOrderLowPass wide(1e5, 1e-3);  // far above the sample rate: follows within a sample
  wide.step(2.0);                     // (the first from rest sees the ramp up to it)
  EXPECT_NEAR(wide.step(2.0), 2.0, 1e-9);
  FirstOrderLowPass f(10, 1e-3);
  for (int k = 0; k < 50; ++k) f.step(1.0);
  f.reset();
  FirstOrderLowPass fresh(10, 1e-3);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(f.step(1.0), fresh.step(1.0));
  EXPECT_THROW(FirstOrderLowPass(-1, 1e-3), std::invalid_argument);
  EXPECT_THROW(FirstOrderLowPass(10, 0), std::invalid_argument);
}

TEST(FirstOrderLowPass, StepAllocatesNothing) {
  FirstOrderLowPass f(10, 1e-3);
  const long before = g_allocations.load();
  double y = 0;
  for (int k = 0; k < 1000; ++k) y += f.step(std::sin(0.01 * k));
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(y));
}

}  // namespace
}  // namespace elevsim
