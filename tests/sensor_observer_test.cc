// The observers' model of the sensors as the host delivers them: each sensor's
// low-pass appended to the filter's state (controllers/estimators/sensor_observer.h),
// the inclinometer's coupling and the body-fixed accelerometer's tilt term in
// the rows of LQG and IM-SMC. Checked against the sensors themselves
// (SensorChain, FirstOrderLowPass) and in closed loop on the linear car.
#include "controllers/estimators/sensor_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/laws/riccati.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/sensor_chain.h"
#include "controllers/tuning/training_loop.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

Eigen::MatrixXd mat(int r, int c, std::initializer_list<double> v) {
  Eigen::MatrixXd m(r, c);
  auto it = v.begin();
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = *it++;
  return m;
}

// a damped oscillator sampled at 1 ms, one input, two outputs (position, and
// velocity with a feedthrough of the input)
struct Oscillator {
  Eigen::MatrixXd A = mat(2, 2, {0.9995, 0.001, -0.4, 0.998});
  Eigen::MatrixXd B = mat(2, 1, {0, 0.001});
  Eigen::MatrixXd Br = mat(2, 1, {0, 0.002});
  Eigen::MatrixXd C = mat(2, 2, {1, 0, 0, 1});
  Eigen::MatrixXd D = mat(2, 1, {0, 0.3});
  double dt = 1e-3;
};

TEST(SensorObserverModel, PredictsEachSensorsLowPassExactly) {
  // the model's own recursion, driven by a known input, gives what the sensors
  // (FirstOrderLowPass on C z_k + D u_{k-1}) deliver, sample by sample
  const Oscillator o;
  const SensorObserverModel m = with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, {10.0, 0.0}, o.dt);
  ASSERT_EQ(m.filtered, 1);
  ASSERT_EQ(m.states(), 4);
  FirstOrderLowPass lp(10.0, o.dt);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2), zeta = Eigen::VectorXd::Zero(4), u(1),
                  u_prev = Eigen::VectorXd::Zero(1);
  double worst = 0, size = 0;
  for (int k = 0; k < 3000; ++k) {
    u(0) = std::sin(0.013 * k) + (k % 97 < 40 ? 1.0 : -0.5);
    const Eigen::VectorXd x = o.C * z + o.D * u_prev;  // what the sensors see at tick k
    const double y0 = lp.step(x(0)), y1 = x(1);
    const Eigen::VectorXd y = m.C * zeta + m.D * u_prev;
    worst = std::max({worst, std::abs(y(0) - y0), std::abs(y(1) - y1)});
    size = std::max(size, std::abs(y0));
    z = o.A * z + o.B * u;
    zeta = m.A * zeta + m.Bu * u + m.Eu * u_prev;
    u_prev = u;
  }
  EXPECT_GT(size, 1e-4);
  EXPECT_LT(worst, 1e-12 * std::max(1.0, size));
}

TEST(SensorObserverModel, WithoutALowPassItIsTheModel) {
  const Oscillator o;
  const SensorObserverModel m = with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, {0.0, 0.0}, o.dt);
  EXPECT_EQ(m.filtered, 0);
  EXPECT_EQ(m.A, o.A);
  EXPECT_EQ(m.C, o.C);
  EXPECT_EQ(m.D, o.D);
  EXPECT_TRUE(m.Eu.isZero());
  EXPECT_THROW(with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, {1.0}, o.dt), std::invalid_argument);
}

TEST(SensorObserver, EstimatesTheStateThroughSlowSensors) {
  // a 3 Hz sensor on the position, a 20 Hz one on the velocity: the filter on
  // the appended model finds the state from an unknown start; the same filter
  // that takes the sensors as unfiltered does not
  const Oscillator o;
  const std::vector<double> corner = {3.0, 20.0};
  const SensorObserverModel m = with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, corner, o.dt);
  const Eigen::MatrixXd W = m.Br * m.Br.transpose() + 1e-6 * Eigen::MatrixXd::Identity(m.states(), m.states());
  SensorObserver obs(m, steady_state_kalman(m.A, m.C, W, 1e-4 * Eigen::MatrixXd::Identity(2, 2)).L);
  const SensorObserverModel plain = with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, {0.0, 0.0}, o.dt);
  const Eigen::MatrixXd Wp = o.Br * o.Br.transpose() + 1e-6 * Eigen::MatrixXd::Identity(2, 2);
  SensorObserver wrong(plain, steady_state_kalman(plain.A, plain.C, Wp, 1e-4 * Eigen::MatrixXd::Identity(2, 2)).L);
  FirstOrderLowPass f0(corner[0], o.dt), f1(corner[1], o.dt);
  Eigen::VectorXd z(2), u(1), u_prev = Eigen::VectorXd::Zero(1), y(2);
  z << 0.02, -0.1;  // the filters start at zero
  double err = 0, err_wrong = 0, size = 0;
  const int n = 8000;
  for (int k = 0; k < n; ++k) {
    u(0) = 0.5 * std::sin(0.02 * k);
    const Eigen::VectorXd x = o.C * z + o.D * u_prev;
    y << f0.step(x(0)), f1.step(x(1));
    const Eigen::VectorXd& est = obs.correct(y);
    const Eigen::VectorXd& est_wrong = wrong.correct(y);
    if (k > n / 2) {
      err = std::max(err, (est.head(2) - z).norm());
      err_wrong = std::max(err_wrong, (est_wrong.head(2) - z).norm());
      size = std::max(size, z.norm());
    }
    obs.predict(u);
    wrong.predict(u);
    z = o.A * z + o.B * u;
    u_prev = u;
  }
  ASSERT_GT(size, 1e-3);
  EXPECT_LT(err, 1e-6 * size);       // the estimate is the state
  EXPECT_GT(err_wrong, 0.1 * size);  // lags that are not modelled are an error of 10 % and more
}

// a rail r_k that drives the state and is seen by the sensors at the same tick
// (an identified model's feedthrough Dr): the filter that takes the cross
// covariance S = Br Sr Dr' (and Dr Sr Dr' in the sensor noise) has, over a long
// simulation, the posterior error its Riccati equation says, and less than the
// filter that ignores the feedthrough or takes it as independent sensor noise
TEST(SensorObserver, ARailSeenByTheSensorsIsProcessAndSensorNoiseAtOnce) {
  const Oscillator o;
  const Eigen::MatrixXd Dr = mat(2, 1, {0.0, 0.004});  // the velocity row sees the rail
  const SensorObserverModel m = with_sensor_lowpasses(o.A, o.B, o.Br, o.C, o.D, {0.0, 0.0}, o.dt, Dr);
  ASSERT_EQ(m.Dr.rows(), 2);
  const double sr = 1.0, sv = 1e-3;  // the rail's and each sensor's standard deviation
  const Eigen::MatrixXd W = sr * sr * m.Br * m.Br.transpose() + 1e-12 * Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd Vn = sv * sv * Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd V = Vn + sr * sr * m.Dr * m.Dr.transpose(), S = sr * sr * m.Br * m.Dr.transpose();
  const KalmanFilterGains g = steady_state_kalman(m.A, m.C, W, V, S);
  SensorObserver joint(m, g.L, g.M);
  SensorObserver independent(m, steady_state_kalman(m.A, m.C, W, V).L);
  SensorObserver blind(m, steady_state_kalman(m.A, m.C, W, Vn).L);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2), u = Eigen::VectorXd::Zero(1), y(2), v(2);
  Eigen::MatrixXd err = Eigen::MatrixXd::Zero(2, 2);
  double e_joint = 0, e_independent = 0, e_blind = 0;
  const int n_ticks = 200000, from = 2000;
  for (int k = 0; k < n_ticks; ++k) {
    const double r = sr * n(rng);
    v << sv * n(rng), sv * n(rng);
    y = o.C * z + Dr * r + v;
    const Eigen::VectorXd ej = joint.correct(y) - z;
    const Eigen::VectorXd ei = independent.correct(y) - z, eb = blind.correct(y) - z;
    if (k >= from) {
      err += ej * ej.transpose();
      e_joint += ej.squaredNorm(), e_independent += ei.squaredNorm(), e_blind += eb.squaredNorm();
    }
    joint.predict(u), independent.predict(u), blind.predict(u);
    z = o.A * z + o.B * u + o.Br * r;
  }
  err /= n_ticks - from;
  // the posterior covariance (I - L C) P of the filter with the cross term
  const Eigen::MatrixXd post = (Eigen::MatrixXd::Identity(2, 2) - g.L * m.C) * g.P;
  EXPECT_NEAR(err.trace(), post.trace(), 0.05 * post.trace());  // 200 000 ticks: a 1 % sampling spread or so
  EXPECT_LT(e_joint, 0.9 * e_independent);
  EXPECT_LT(e_joint, 0.9 * e_blind);
}

// the analytic car in closed loop with a controller on the linear car whose
// sensors read through `response` (the GA's training loop, with the host's
// sensor chain), nearly noise-free: the RMS of x_c'' after the warm-up
double closed_loop_rms(Controller& c, const SensorResponse& response) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(6000, 8);
  for (long k = 0; k < R.rows(); ++k)
    for (int i = 0; i < 4; ++i) R(k, i) = 2e-5 * n(rng);
  NoiseModel quiet;
  static_cast<SensorDensities&>(quiet) = SensorDensities{}.scaled(1e-3);
  quiet.response = response;
  return controller_training_cost(dm, p.u_max, c, quiet, R, 9, 1.0);
}

// the filter's assumption of the sensors: the `ideal` densities, and `response`
NoiseModel assumed(const SensorResponse& response) {
  NoiseModel m;
  m.response = response;
  return m;
}

SensorResponse inclinometer_only() {
  SensorResponse r;
  r.tilt_reads_lateral_acceleration = true;
  return r;
}

TEST(ImSmcSensors, AnInclinometerModelledCostsTheLawNothingAgainstATiltSensor) {
  // IM-SMC with an inclinometer that reads theta - x_c''/g, modelled, controls
  // the car at least as well as with a true tilt sensor of the same density (it
  // is then a second, quiet accelerometer, and the gyro, the accelerometer pair
  // and the gaps give the tilt); taking its reading for the tilt does not
  const CarParameters p = test::table2();
  const DiscreteStateSpace id = test::analytic_as_identified(p, 1e-3);
  ImSmcOptions opt;
  opt.block_mean_outputs = false;  // point samples, as analytic_as_identified gives
  ImSmcController tilt_sensor(id, test::kOutputs, p, 1e-3, 0.005, assumed({}), opt);
  ImSmcController inclinometer(id, test::kOutputs, p, 1e-3, 0.005, assumed(inclinometer_only()), opt);
  ImSmcController misread(id, test::kOutputs, p, 1e-3, 0.005, assumed({}), opt);
  const double a_tilt = closed_loop_rms(tilt_sensor, {});
  const double a_incl = closed_loop_rms(inclinometer, inclinometer_only());
  const double a_misread = closed_loop_rms(misread, inclinometer_only());
  ASSERT_TRUE(std::isfinite(a_tilt) && a_tilt > 0);
  EXPECT_LT(a_incl, 1.05 * a_tilt);
  EXPECT_GT(a_misread, 10 * a_incl);
}

TEST(ImSmcSensors, SensorBandwidthsModelledCostTheLawLittle) {
  // the typical set's low-passes and inclinometer, modelled by the observer
  const CarParameters p = test::table2();
  const DiscreteStateSpace id = test::analytic_as_identified(p, 1e-3);
  ImSmcOptions opt;
  opt.block_mean_outputs = false;
  const SensorResponse typical = sensor_set("typical").response;
  ImSmcController ideal(id, test::kOutputs, p, 1e-3, 0.005, assumed({}), opt);
  ImSmcController modelled(id, test::kOutputs, p, 1e-3, 0.005, assumed(typical), opt);
  const double a_ideal = closed_loop_rms(ideal, {});
  const double a_modelled = closed_loop_rms(modelled, typical);
  ASSERT_TRUE(std::isfinite(a_ideal) && a_ideal > 0);
  EXPECT_LT(a_modelled, 1.1 * a_ideal);
}

TEST(LqgSensors, TheInclinometerRowIsTheAccelerometerRowOverMinusG) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const SensorObserverModel m = delivered_sensor_model(dm, inclinometer_only());
  EXPECT_EQ(m.filtered, 0);
  EXPECT_TRUE(m.C.row(2).isApprox(-dm.C.row(0) / kGravity, 1e-15));
  for (int r : {0, 1, 3, 4, 5, 6, 7}) EXPECT_EQ(m.C.row(r), dm.C.row(r)) << r;
  // with the typical set every row is filtered: two states each
  EXPECT_EQ(delivered_sensor_model(dm, sensor_set("typical").response).states(), dm.states() + 2 * kSensors);
}

TEST(LqgSensors, AnInclinometerModelledCostsLqgNothingAgainstATiltSensor) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  LqgController tilt_sensor(dm, p, LqrWeights{}, assumed({}), false, "lqg");
  LqgController inclinometer(dm, p, LqrWeights{}, assumed(inclinometer_only()), false, "lqg");
  LqgController misread(dm, p, LqrWeights{}, assumed({}), false, "lqg");
  const double a_tilt = closed_loop_rms(tilt_sensor, {});
  const double a_incl = closed_loop_rms(inclinometer, inclinometer_only());
  const double a_misread = closed_loop_rms(misread, inclinometer_only());
  ASSERT_TRUE(std::isfinite(a_tilt) && a_tilt > 0);
  EXPECT_LT(a_incl, 1.05 * a_tilt);
  EXPECT_GT(a_misread, 1.2 * a_incl);
}

// A controller on the linear car at rest (no rail), its sensors quiet but with
// fixed offsets: 1 mg on both accelerometers, 1e-3 rad on the tilt sensor,
// 5e-5 rad/s on the gyro (the typical set's standard deviations). The mean
// |force| per shoe over the last 10 s of a 40 s record (N).
double mean_force_under_offsets(Controller& c, const SensorResponse& response) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  SensorChain chain(response, dm.dt, kGravity);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(dm.states()), u = Eigen::VectorXd::Zero(kShoes), y(kSensors);
  Measurement m;
  Forces f{};
  c.reset();
  const long n = 40000, from = 30000;
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (long k = 0; k < n; ++k) {
    y = dm.C * z + dm.Du * u;
    m.t = k * dm.dt;
    m.a_com = y(0);
    m.a_floor = y(1);
    m.theta = y(2);
    m.theta_dot = y(3);
    for (int i = 0; i < kShoes; ++i) m.gap[i] = y(4 + i), m.force[i] = z(dm.plant_states + i);
    chain.apply(m);
    m.a_com += 9.81e-3;
    m.a_floor += 9.81e-3;
    m.theta += 1e-3;
    m.theta_dot += 5e-5;
    m.a_com_2 = m.a_com, m.a_floor_2 = m.a_floor;
    c.compute(m, f);
    for (int i = 0; i < kShoes; ++i) u(i) = f[i];
    limit_forces(u, p.u_max);
    if (k >= from) sum += u.cwiseAbs();
    z = dm.A * z + dm.Bu * u;
  }
  return sum.maxCoeff() / (n - from);
}

NoiseModel with_offsets(const SensorResponse& response, bool offsets) {
  NoiseModel m = assumed(response);
  static_cast<SensorDensities&>(m) = sensor_set("typical").density;
  if (offsets) m.bias = sensor_set("typical").bias;
  return m;
}

TEST(SensorOffsets, TheObserversKeepAnOffsetOutOfTheForce) {
  // an offset of 1 mg on every accelerometer (with the tilt sensor's and the
  // gyro's): the laws whose observers have offset states push less than 3 N
  // per shoe on average; the same laws without them push against it
  const CarParameters p = test::table2();
  const SensorResponse typical = sensor_set("typical").response;
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const DiscreteStateSpace id = test::analytic_as_identified(p, 1e-3);
  ImSmcOptions opt;
  opt.block_mean_outputs = false;
  for (bool offsets : {true, false}) {
    LqgController lqg(dm, p, LqrWeights{}, with_offsets(typical, offsets), false, "lqg");
    ImSmcController smc(id, test::kOutputs, p, 1e-3, 0.005, with_offsets(typical, offsets), opt);
    const double f_lqg = mean_force_under_offsets(lqg, typical), f_smc = mean_force_under_offsets(smc, typical);
    if (offsets) {
      EXPECT_LT(f_lqg, 3.0);
      EXPECT_LT(f_smc, 3.0);
    } else {
      EXPECT_GT(std::max(f_lqg, f_smc), 10.0);
    }
  }
}

TEST(SensorOffsets, SkyhooksWashoutKeepsAnOffsetOutOfTheForce) {
  const CarParameters p = test::table2();
  const SensorResponse typical = sensor_set("typical").response;
  SkyhookOptions washout, none;
  none.washout_s = 0;
  SkyhookController with(p, 1e-3, washout, "skyhook"), without(p, 1e-3, none, "skyhook");
  EXPECT_LT(mean_force_under_offsets(with, typical), 3.0);
  // without it: c_x tau (b_a + g b_tilt + g tau_c b_rate) split over four shoes, about 60 N
  EXPECT_GT(mean_force_under_offsets(without, typical), 30.0);
}

}  // namespace
}  // namespace elevsim
