// Skyhook damping against closed forms: the leaky integrators' response to a
// held and to a sinusoidal acceleration, the gravity reading cancelled (by the
// gyro-based tilt, also through an inclinometer that reads the lateral
// acceleration), the force and moment split over the shoes, the force limit.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "controllers/controller_registry.h"
#include "controllers/instrumentation.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/laws/skyhook_gains.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/ga_skyhook_tuning.h"
#include "tests/linear_closed_loop.h"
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

// the leaky integrators alone: no washout
SkyhookOptions integrators_alone() {
  SkyhookOptions o;
  o.washout_s = 0;
  return o;
}

TEST(Skyhook, AHeldAccelerationIntegratesToTauTimesItWithTheLeak) {
  const CarParameters p = test::table2();
  const SkyhookOptions o = integrators_alone();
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
  const SkyhookOptions o = integrators_alone();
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
  const SkyhookOptions o = integrators_alone();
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

TEST(Skyhook, AnOffsetFromTheFirstReadingOnNeverReachesTheForceAndALaterOneWashesOut) {
  const CarParameters p = test::table2();
  SkyhookController c(p, kDt);  // washout_s = 10 s
  Measurement y;
  y.a_com = y.a_floor = 9.81e-3;  // 1 mg on both accelerometers from the start
  Forces u{};
  for (int k = 0; k < 5000; ++k) c.compute(y, u);
  EXPECT_EQ(c.velocity_estimate(), 0.0);
  EXPECT_EQ(total_force(u), 0.0);
  // a further 1 mg from 5 s on: the washed acceleration A e^{-t/T_w} integrates
  // through the leak to A tau T_w (e^{-t/T_w} - e^{-t/tau}) / (T_w - tau)
  const SkyhookOptions o;
  y.a_com = y.a_floor = 2 * 9.81e-3;
  const int n = 30000;
  for (int k = 0; k < n; ++k) c.compute(y, u);
  const double A = 9.81e-3, t = n * kDt, Tw = o.washout_s, tau = o.tau_s;
  const double v = A * tau * Tw * (std::exp(-t / Tw) - std::exp(-t / tau)) / (Tw - tau);
  EXPECT_NEAR(c.velocity_estimate(), v, 0.01 * v);
  EXPECT_LT(c.velocity_estimate(), 0.06 * A * tau);  // against A tau without the washout
}

TEST(Skyhook, ForcesStayWithinTheRatingInTheirDirection) {
  const CarParameters p = test::table2();
  SkyhookController c(p, kDt, integrators_alone());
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
  EXPECT_LT(total_force(u), 0);            // still against the motion
  EXPECT_NEAR(moment(u, p), 0, 1e-9);      // and still a pure force: the direction of u kept
  c.reset();
  EXPECT_EQ(c.velocity_estimate(), 0);
}

TEST(Skyhook, IsOneRegistryEntryThatReadsTheAccelerometersTiltAndGyroButNoGaps) {
  const ControllerEntry& e = controller_entry("skyhook");
  EXPECT_FALSE(e.needs_identified_model || e.uses_rail_map || e.reference_only);
  EXPECT_EQ(e.tuned, nullptr);
  auto c = make_controller("skyhook", test::table2());
  EXPECT_EQ(c->name(), "skyhook");
  EXPECT_EQ(c->sensors_used().find("gap"), std::string::npos);
  EXPECT_NE(c->sensors_used().find("rate gyro"), std::string::npos);
  for (const SkyhookGain& k : skyhook_gains()) {
    SkyhookOptions bad;
    bad.*k.member = -1;
    try {
      SkyhookController(test::table2(), kDt, bad);
      ADD_FAILURE() << k.key << " = -1 accepted";
    } catch (const std::invalid_argument& err) {
      EXPECT_NE(std::string(err.what()).find(k.key + " must be"), std::string::npos) << err.what();
      EXPECT_NE(std::string(err.what()).find("(" + k.unit + ")"), std::string::npos) << err.what();
    }
  }
  SkyhookOptions bad;
  bad.tau_s = 0;
  EXPECT_THROW(SkyhookController(test::table2(), kDt, bad), std::invalid_argument);
}

TEST(Skyhook, WithoutTiltDampingATiltAccelerationGivesNoForceAndATranslationSkyhooksForce) {
  const ControllerEntry& e = controller_entry("skyhook-no-tilt");
  EXPECT_TRUE(e.ablation);
  EXPECT_FALSE(e.in_benchmark || e.needs_identified_model || e.tuned);
  const CarParameters p = test::table2();
  ControllerSetup s;
  s.hand.set(integrators_alone());
  // the accelerometer pair's tilt acceleration alone: skyhook pushes a pure moment, this one nothing
  auto c = make_controller("skyhook-no-tilt", p, s), sky = make_controller("skyhook", p, s);
  EXPECT_EQ(c->name(), "skyhook-no-tilt");
  Measurement tilt;
  tilt.a_floor = p.floor_height * 2e-3;
  Forces u{}, us{};
  for (int k = 0; k < 800; ++k) c->compute(tilt, u), sky->compute(tilt, us);
  EXPECT_GT(std::abs(moment(us, p)), 1.0);  // the case moves skyhook
  for (int i = 0; i < kShoes; ++i) EXPECT_EQ(u[i], 0.0) << i;
  // a held lateral acceleration: c_x times the leaky integral, as skyhook's, no moment
  c->reset(), sky->reset();
  Measurement lateral;
  lateral.a_com = lateral.a_floor = 0.01;
  for (int k = 0; k < 800; ++k) c->compute(lateral, u), sky->compute(lateral, us);
  const SkyhookOptions o = integrators_alone();
  const double v = 0.01 * o.tau_s * (1 - std::exp(-800 * kDt / o.tau_s));
  EXPECT_NEAR(total_force(u), -o.c_x * v, 1e-6 * o.c_x * v);
  EXPECT_NEAR(total_force(u), total_force(us), 1e-9);
  EXPECT_NEAR(moment(u, p), 0, 1e-9);
}

TEST(Skyhook, OnTheLinearCarTheTiltDampingReducesTheAccelerationFurther) {
  // an independent computation of what the benchmark measures on the engine
  // (docs/control.md 5b): the analytic car in closed loop, ideal sensors
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, kDt, kDefaultActuatorLag_s);
  auto sky = make_controller("skyhook", p), no_tilt = make_controller("skyhook-no-tilt", p);
  test::ZeroController passive;
  const double a0 = test::linear_closed_loop(passive, dm, 7, 20000).rms;
  const double a = test::linear_closed_loop(*sky, dm, 7, 20000).rms;
  const double b = test::linear_closed_loop(*no_tilt, dm, 7, 20000).rms;
  EXPECT_LT(a, b);   // the moment helps
  EXPECT_LT(b, a0);  // and the translation alone still damps
  RecordProperty("reduction_percent_skyhook", std::to_string(100 * (1 - a / a0)));
  RecordProperty("reduction_percent_no_tilt", std::to_string(100 * (1 - b / a0)));
}

TEST(Skyhook, GaSkyhookIsAnEntryThatNeedsTunedGainsAndIsBuiltFromThem) {
  const ControllerEntry& e = controller_entry("ga-skyhook");
  EXPECT_EQ(e.tuned, &ga_skyhook_gains_part());
  EXPECT_FALSE(e.tuned->on_design_basis);  // skyhook has no model: its GA runs on the analytic car
  EXPECT_FALSE(e.needs_identified_model);
  EXPECT_THROW(make_controller("ga-skyhook", test::table2()), std::invalid_argument);  // no gains, no controller
  ControllerSetup s;
  SkyhookOptions tuned;
  tuned.c_x = 3e4;
  tuned.tau_s = 2;
  s.tuned.set(tuned);
  auto c = make_controller("ga-skyhook", test::table2(), s);
  EXPECT_EQ(c->name(), "ga-skyhook");
  const auto& sky = dynamic_cast<const SkyhookController&>(*c);
  EXPECT_EQ(sky.options().c_x, 3e4);
  EXPECT_EQ(sky.options().tau_s, 2);
}

// The gravity correction through the sensors of the `typical` set, as the host
// simulates them (plugin/controller_host: the accelerometers read x_c'' - g
// sin(theta), the inclinometer theta - a_lat / g, each through its first-order
// bandwidth), for x_c = X sin(w t) and theta = Th sin(w t + phi), noise-free.
// The estimate's complex amplitude at w, from whole periods, against the
// closed form of the chain in the frequency domain, L(f_c) = 1 / (1 + j w / (2 pi f_c)):
//   theta^ = [tau_c j w L_r Th + L_i (Th - A / g)] / (1 + j w tau_c)   (tau_c = 0: L_i (Th - A / g))
//   a_x = L_a (A - g Th) + g theta^,   v^ = tau / (1 + j w tau) a_x
// with A = -w^2 X the acceleration. The gyro-based tilt gives the velocity
// X w back within 2 % in amplitude, with the phase lead of the two high-passes
// (atan(1 / (w tau)) + atan(1 / (w tau_c)), 12 degrees at 1.5 Hz); the
// inclinometer alone (the earlier correction) gives back 14 % of it.
struct SineResponse {
  std::complex<double> measured, closed_form;
};

SineResponse sine_response(const SkyhookOptions& o, double f_hz) {
  using C = std::complex<double>;
  const CarParameters p = test::table2();
  const SensorResponse r = sensor_set("typical").response;
  const double w = 2 * std::numbers::pi * f_hz, g = o.g, X = 1e-4, Th = 2e-4, phi = 0.7;
  FirstOrderLowPass acc_com(r.accel_hz, kDt), acc_floor(r.accel_hz, kDt), tilt(r.tilt_hz, kDt), rate(r.rate_hz, kDt);
  SkyhookController c(p, kDt, o);
  Measurement y;
  Forces u{};
  const double periods = 30, settle_s = 60;  // the washout (10 s) settled
  const long first = std::lround(settle_s / kDt), n = std::lround((settle_s + periods / f_hz) / kDt);
  C sum = 0;
  for (long k = 0; k < n; ++k) {
    const double t = k * kDt;
    const double a = -X * w * w * std::sin(w * t), th = Th * std::sin(w * t + phi);
    const double th_dot = Th * w * std::cos(w * t + phi), th_ddot = -Th * w * w * std::sin(w * t + phi);
    const double a_com = a - g * std::sin(th);
    const double a_lat = a_com + g * th;  // the host's inclinometer: theta - a_lat / g
    y.a_com = acc_com.step(a_com);
    y.a_floor = acc_floor.step(a + p.floor_height * th_ddot - g * std::sin(th));
    y.theta = tilt.step(th - a_lat / g);
    y.theta_dot = rate.step(th_dot);
    c.compute(y, u);
    if (k >= first) sum += c.velocity_estimate() * std::exp(C(0, -w * t));
  }
  const auto L = [&](double fc) { return 1.0 / (1.0 + C(0, w / (2 * std::numbers::pi * fc))); };
  const C A = C(0, 1) * X * w * w;                  // a = Re(A e^{jwt}) = -X w^2 sin(w t)
  const C T = C(0, -1) * Th * std::exp(C(0, phi));  // theta = Re(T e^{jwt})
  const C theta_hat = o.tilt_tau_s > 0 ? (o.tilt_tau_s * C(0, w) * L(r.rate_hz) * T + L(r.tilt_hz) * (T - A / g)) /
                                             (1.0 + C(0, w * o.tilt_tau_s))
                                       : L(r.tilt_hz) * (T - A / g);
  // the washout of the offsets, a first-order high-pass at 1/(2 pi T_w)
  const C washout = o.washout_s > 0 ? C(0, w * o.washout_s) / (1.0 + C(0, w * o.washout_s)) : C(1, 0);
  const C a_x = washout * (L(r.accel_hz) * (A - g * T) + g * theta_hat);
  return {2.0 * sum / static_cast<double>(n - first), o.tau_s / (1.0 + C(0, w * o.tau_s)) * a_x / (X * w)};
}

TEST(Skyhook, TheGyroBasedTiltGivesTheVelocityBackThroughAnInclinometerThatReadsAcceleration) {
  const SkyhookOptions o;  // tau = tau_c = 1 s
  for (const double f : {1.0, 1.5, 2.5}) {
    const SineResponse r = sine_response(o, f);
    const double X = 1e-4, V = X * 2 * std::numbers::pi * f;  // the velocity's amplitude, v = V cos(w t)
    const std::complex<double> measured = r.measured / V;
    // the code against the closed form: 0.5 % in amplitude, 0.5 degree in phase (the
    // integrator's half-sample lead at 1 kHz is 0.45 degree at 2.5 Hz)
    EXPECT_NEAR(std::abs(measured), std::abs(r.closed_form), 0.005 * std::abs(r.closed_form)) << f << " Hz";
    EXPECT_NEAR(std::arg(measured), std::arg(r.closed_form), 0.5 * std::numbers::pi / 180) << f << " Hz";
    // the velocity back: amplitude within 2 %, the phase lead of the two high-passes within 1 degree
    const double w = 2 * std::numbers::pi * f;
    const double lead =
        std::atan(1 / (w * o.tau_s)) + std::atan(1 / (w * o.tilt_tau_s)) + std::atan(1 / (w * o.washout_s));
    EXPECT_NEAR(std::abs(measured), 1.0, 0.02) << f << " Hz";
    EXPECT_NEAR(std::arg(measured), lead, 1.0 * std::numbers::pi / 180) << f << " Hz";
  }
}

TEST(Skyhook, TheInclinometerAloneFailsTheSameTestItCancelsTheAcceleration) {
  SkyhookOptions old;
  old.tilt_tau_s = 0;  // the earlier correction: a_x = a_com + g theta_i
  for (const double f : {1.0, 1.5, 2.5}) {
    const SineResponse r = sine_response(old, f);
    const std::complex<double> measured = r.measured / (1e-4 * 2 * std::numbers::pi * f);
    EXPECT_NEAR(std::abs(measured), std::abs(r.closed_form), 0.005 * std::abs(r.closed_form)) << f << " Hz";
    // what is left is the inclinometer's lag behind the accelerometer, 1 - L_i / L_a: 10 to 23 %
    EXPECT_LT(std::abs(measured), 0.3) << f << " Hz";
  }
}

TEST(Skyhook, TheTiltEstimateFollowsAStaticTiltAndStartsAtTheFirstReading) {
  // a held tilt with no rate: the complementary tilt stays at the inclinometer's reading
  const CarParameters p = test::table2();
  SkyhookController c(p, kDt);
  Measurement y;
  y.theta = 3e-4;
  Forces u{};
  c.compute(y, u);
  EXPECT_EQ(c.tilt_estimate(), 3e-4);
  // the tilt steps to 5e-4 with the gyro silent: the estimate follows with the corner tau_c
  y.theta = 5e-4;
  const int n = 700;
  for (int k = 0; k < n; ++k) c.compute(y, u);
  const double expected = 5e-4 - 2e-4 * std::exp(-n * kDt / c.options().tilt_tau_s);
  EXPECT_NEAR(c.tilt_estimate(), expected, 1e-12);
  c.reset();
  EXPECT_EQ(c.tilt_estimate(), 0);
}

}  // namespace
}  // namespace elevsim
