// Skyhook damping against closed forms: the leaky integrators' response to a
// held and to a sinusoidal acceleration, the gravity reading cancelled, the
// force and moment split over the shoes, the force limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/controller_registry.h"
#include "controllers/skyhook_controller.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

constexpr double kDt = 1e-3;

double total_force(const Forces& u) { return u[0] + u[1] + u[2] + u[3]; }
double moment(const Forces& u, const CarParameters& p) {
  double m = 0;
  for (int i = 0; i < kShoes; ++i) m += p.h[i] * u[i];
  return m;
}

TEST(Skyhook, AHeldAccelerationIntegratesToTauTimesItWithTheLeak) {
  const CarParameters p = test::table2();
  SkyhookOptions o;
  SkyhookController c(p, kDt, o);
  Measurement y;
  y.a_com = y.a_floor = 1e-3;  // a translation, no tilt
  Forces u{};
  const int n = 1500;
  for (int k = 0; k < n; ++k) c.compute(y, u);
  const double v = 1e-3 * o.tau_s * (1 - std::exp(-n * kDt / o.tau_s));  // exact for a held input
  EXPECT_NEAR(c.velocity_estimate(), v, 1e-12);
  EXPECT_NEAR(c.tilt_rate_estimate(), 0, 1e-15);
  EXPECT_NEAR(total_force(u), -o.c_x * v, 1e-9);
  EXPECT_NEAR(moment(u, p), 0, 1e-9);
}

TEST(Skyhook, ATiltedCarAtRestReadsNoVelocity) {
  const CarParameters p = test::table2();
  SkyhookController c(p, kDt);
  Measurement y;
  y.theta = 2e-4;
  y.a_com = y.a_floor = -9.81 * std::sin(y.theta);  // what body-fixed accelerometers read at rest
  Forces u{};
  for (int k = 0; k < 2000; ++k) c.compute(y, u);
  EXPECT_NEAR(c.velocity_estimate(), 0, 1e-10);  // small-angle correction: g (theta - sin theta) tau
  EXPECT_NEAR(c.tilt_rate_estimate(), 0, 1e-15);
}

TEST(Skyhook, TheAccelerometerPairGivesTheTiltRateAndAPureMoment) {
  const CarParameters p = test::table2();
  SkyhookOptions o;
  SkyhookController c(p, kDt, o);
  Measurement y;
  const double alpha = 2e-3;  // rad/s^2
  y.a_com = 0;
  y.a_floor = p.floor_height * alpha;
  Forces u{};
  const int n = 800;
  for (int k = 0; k < n; ++k) c.compute(y, u);
  const double w = alpha * o.tau_s * (1 - std::exp(-n * kDt / o.tau_s));
  EXPECT_NEAR(c.tilt_rate_estimate(), w, 1e-12);
  EXPECT_NEAR(total_force(u), 0, 1e-9);
  EXPECT_NEAR(moment(u, p), -o.c_theta * w, 1e-7);
}

TEST(Skyhook, ASinusoidIsEstimatedWithTheLeakyIntegratorsGain) {
  // steady state of v' = a - v / tau for a = A sin(w t): |v| = A tau / sqrt(1 + (w tau)^2)
  const CarParameters p = test::table2();
  SkyhookOptions o;
  SkyhookController c(p, kDt, o);
  const double A = 0.02, w = 2 * std::numbers::pi * 1.5;
  Measurement y;
  Forces u{};
  double peak = 0;
  for (int k = 0; k < 20000; ++k) {
    y.a_com = y.a_floor = A * std::sin(w * k * kDt);
    c.compute(y, u);
    if (k * kDt > 15) peak = std::max(peak, std::abs(c.velocity_estimate()));
  }
  const double expected = A * o.tau_s / std::sqrt(1 + std::pow(w * o.tau_s, 2));
  EXPECT_NEAR(peak, expected, 0.005 * expected);
}

TEST(Skyhook, ForcesStayWithinTheRatingInTheirDirection) {
  const CarParameters p = test::table2();
  SkyhookController c(p, kDt);
  Measurement y;
  y.a_com = y.a_floor = 50;  // far beyond what 300 N per shoe can answer
  Forces u{};
  for (int k = 0; k < 100; ++k) c.compute(y, u);
  double largest = 0;
  for (int i = 0; i < kShoes; ++i) {
    EXPECT_LE(std::abs(u[i]), p.u_max[i] + 1e-9);
    largest = std::max(largest, std::abs(u[i]));
  }
  EXPECT_NEAR(largest, p.u_max[0], 1e-9);  // scaled until one shoe is at its rating
  EXPECT_LT(total_force(u), 0);             // still against the motion
  EXPECT_NEAR(moment(u, p), 0, 1e-9);       // and still a pure force: the direction of u kept
  c.reset();
  EXPECT_EQ(c.velocity_estimate(), 0);
}

TEST(Skyhook, IsOneRegistryEntryThatReadsOnlyTheAccelerometersAndTilt) {
  const ControllerEntry& e = controller_entry("skyhook");
  EXPECT_FALSE(e.needs_identified_model || e.needs_tuned_lqr_weights || e.uses_rail_map || e.reference_only);
  auto c = make_controller("skyhook", test::table2());
  EXPECT_EQ(c->name(), "skyhook");
  EXPECT_EQ(c->sensors_used().find("gap"), std::string::npos);
  SkyhookOptions bad;
  bad.tau_s = 0;
  EXPECT_THROW(SkyhookController(test::table2(), kDt, bad), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
