#include "controllers/model/discretization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/model/car_state_space.h"
#include "controllers/model/linear_simulator.h"
#include "controllers/model/modal_analysis.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

TEST(Discretization, ZeroOrderHoldOfAScalarSystemIsClosedForm) {
  const double a = -3.0, b = 2.0, dt = 0.1;
  Eigen::MatrixXd A(1, 1), B(1, 1);
  A << a;
  B << b;
  const ZohSystem z = discretize_zoh(A, B, dt);
  EXPECT_NEAR(z.Ad(0, 0), std::exp(a * dt), 1e-14);
  EXPECT_NEAR(z.Bd(0, 0), (std::exp(a * dt) - 1) / a * b, 1e-14);
}

TEST(Discretization, FirstOrderHoldIsExactForARampIntoADoubleIntegrator) {
  // x'' = w with w(t) = t: x(t) = t^3 / 6, whatever the sample time
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double dt = 0.25;
  const FohSystem f = discretize_foh(A, B, dt);
  Eigen::Vector2d x(0, 0);
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd w0(1), w1(1);
    w0 << k * dt;
    w1 << (k + 1) * dt;
    x = f.Ad * x + f.B0 * w0 + f.B1 * w1;
  }
  const double t = 8 * dt;
  EXPECT_NEAR(x(0), t * t * t / 6, 1e-12);
  EXPECT_NEAR(x(1), t * t / 2, 1e-12);
}

TEST(Discretization, FohSimulationReachesTheStaticDeflection) {
  // a constant top-rail offset: after the transients the car lies on the rail line
  const CarParameters p = test::table2();
  const StateSpace ss = make_state_space(p, {Output::CarDisplacement, Output::Tilt, Output::CarAcceleration});
  const double dt = 1e-3, delta = 1e-3;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(200000, 12);
  w.col(0).setConstant(delta);
  w.col(2).setConstant(delta);
  const Eigen::MatrixXd y = simulate_foh(ss, w, dt);
  EXPECT_NEAR(y(y.rows() - 1, 0), delta * 1.5 / 3.5, 1e-9);
  EXPECT_NEAR(y(y.rows() - 1, 1), delta / 3.5, 1e-9);
  EXPECT_NEAR(y(y.rows() - 1, 2), 0.0, 1e-9);
}

TEST(Discretization, FreeDecayOscillatesAtThePredictedFrequencyAndDecay) {
  // symmetric car (l1 = l2): a translation released from rest decays in the
  // translation mode alone once the fast roller modes have died out; its zero
  // crossings give the damped frequency f sqrt(1 - zeta^2), its peaks the decay
  CarParameters p = test::table2();
  p.h = {1.75, -1.75, 1.75, -1.75};
  const StateSpace ss = make_state_space(p, {Output::CarDisplacement});
  const auto modes = continuous_modes(ss.A);
  const Mode translation = modes[0];  // 1.6 Hz, below the tilt mode for this car
  const double dt = 1e-3;
  const ZohSystem z = discretize_zoh(ss.A, ss.B(), dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  x(0) = 1e-3;                                                             // x_c
  for (int i = 0; i < 4; ++i) x(4 + 2 * i) = 1e-3 * 3e5 / (3e5 + 6.71e4);  // rollers at their static share
  std::vector<double> crossings, peaks;
  double prev = x(0), prev2 = x(0);
  for (int k = 1; k < 20000; ++k) {
    x = z.Ad * x;
    const double t = k * dt;
    if (t > 1.0 && prev < 0 && x(0) >= 0) crossings.push_back(t - dt * x(0) / (x(0) - prev));
    if (t > 1.0 && prev > prev2 && prev > x(0)) peaks.push_back(prev);
    prev2 = prev;
    prev = x(0);
  }
  ASSERT_GT(crossings.size(), 10u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double fd = translation.frequency_hz * std::sqrt(1 - translation.zeta * translation.zeta);
  EXPECT_NEAR(1 / period, fd, 1e-4 * fd);
  // logarithmic decrement per cycle: 2 pi zeta / sqrt(1 - zeta^2)
  const double delta = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1);
  EXPECT_NEAR(delta, 2 * std::numbers::pi * translation.zeta / std::sqrt(1 - translation.zeta * translation.zeta),
              0.01 * delta);
}

TEST(Discretization, RejectsBadShapes) {
  EXPECT_THROW(discretize_zoh(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 1), 0.1), std::invalid_argument);
  EXPECT_THROW(discretize_zoh(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(3, 1), 0.1), std::invalid_argument);
  EXPECT_THROW(discretize_foh(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
