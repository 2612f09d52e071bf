#include "controllers/model/car_dynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/model/car_state_space.h"
#include "controllers/model/modal_analysis.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

TEST(CarDynamics, MatricesAreSymmetricAndPositiveDefinite) {
  const CarDynamics d = make_car_dynamics(test::table2());
  for (const Matrix6d* X : {&d.M, &d.C, &d.K}) {
    EXPECT_LT((*X - X->transpose()).norm(), 1e-12 * X->norm());
    Eigen::SelfAdjointEigenSolver<Matrix6d> es(*X);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(CarDynamics, StiffnessEntriesMatchHandDerivation) {
  // K of docs/model.md with Table 2: k1 = 3e5, k2 = 6.71e4, l1 = 2, l2 = 1.5
  const CarDynamics d = make_car_dynamics(test::table2());
  const double k1 = 3e5, k2 = 6.71e4, l1 = 2.0, l2 = 1.5;
  EXPECT_DOUBLE_EQ(d.K(0, 0), 4 * k1);
  EXPECT_DOUBLE_EQ(d.K(0, 1), 2 * k1 * (l1 - l2));  // k1 sum h_i
  EXPECT_DOUBLE_EQ(d.K(1, 1), 2 * k1 * (l1 * l1 + l2 * l2));
  EXPECT_DOUBLE_EQ(d.K(0, 2), -k1);
  EXPECT_DOUBLE_EQ(d.K(1, 2), -k1 * l1);  // top shoe
  EXPECT_DOUBLE_EQ(d.K(1, 3), k1 * l2);   // bottom shoe
  EXPECT_DOUBLE_EQ(d.K(2, 2), k1 + k2);   // the paper prints k2 - k1 here
  EXPECT_DOUBLE_EQ(d.K(2, 3), 0.0);
}

TEST(CarDynamics, StaticDeflectionUnderTopRailOffsetFollowsTheRailLine) {
  // top rails offset by delta, bottom rails straight: every spring relaxes when
  // the car lies on the line through the rails, x_c = delta l2/(l1+l2), theta = delta/(l1+l2)
  const CarParameters p = test::table2();
  const CarDynamics d = make_car_dynamics(p);
  const double delta = 1e-3;
  Eigen::Vector4d xr(delta, 0, delta, 0);
  const Eigen::Matrix<double, 6, 1> q = d.K.ldlt().solve(d.K_r * xr);
  EXPECT_NEAR(q(0), delta * 1.5 / 3.5, 1e-12);
  EXPECT_NEAR(q(1), delta / 3.5, 1e-12);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(q(2 + i), xr(i), 1e-12);
}

TEST(CarDynamics, StaticDeflectionUnderOneActuatorForceMatchesHandCalculation) {
  // u_1 = F pushes the car at the top-left shoe. With rho = k1/(k1+k2) each shoe
  // sits at x_i = rho x_si (shoe 1: minus F/(k1+k2)); the rail forces have zero
  // resultant and zero moment:  sum x_i = 0,  sum h_i x_i = 0.
  const CarParameters p = test::table2();
  const CarDynamics d = make_car_dynamics(p);
  const double F = 200, k1 = 3e5, k2 = 6.71e4, l1 = 2.0, l2 = 1.5, rho = k1 / (k1 + k2);
  Eigen::Matrix2d G;
  G << rho * 4, rho * 2 * (l1 - l2), rho * 2 * (l1 - l2), rho * 2 * (l1 * l1 + l2 * l2);
  const Eigen::Vector2d rhs(F / (k1 + k2), l1 * F / (k1 + k2));
  const Eigen::Vector2d expect = G.lu().solve(rhs);
  const Eigen::Matrix<double, 6, 1> q = d.K.ldlt().solve(d.B_u * Eigen::Vector4d(F, 0, 0, 0));
  EXPECT_NEAR(q(0), expect(0), 1e-12);
  EXPECT_NEAR(q(1), expect(1), 1e-12);
  EXPECT_NEAR(q(2), rho * (q(0) + l1 * q(1)) - F / (k1 + k2), 1e-12);
  EXPECT_NEAR(q(3), rho * (q(0) - l2 * q(1)), 1e-12);
}

TEST(CarDynamics, SymmetricUndampedCarHasClosedFormModes) {
  // l1 = l2 = l and light rollers: translation and tilt decouple, each on four
  // series springs k_s = k1 k2/(k1+k2): f = sqrt(4 k_s/m_c)/2pi, sqrt(4 k_s l^2/I_c)/2pi
  CarParameters p = test::table2();
  p.h = {1.8, -1.8, 1.8, -1.8};
  p.m_r.fill(1e-4);
  p.c1.fill(0);
  p.c2.fill(0);
  const double ks = 3e5 * 6.71e4 / (3e5 + 6.71e4);
  const auto modes = continuous_modes(make_state_space(p).A);
  ASSERT_EQ(modes.size(), 6u);
  const double ft = std::sqrt(4 * ks / 2000) / (2 * std::numbers::pi);
  const double fr = std::sqrt(4 * ks * 1.8 * 1.8 / 4048) / (2 * std::numbers::pi);
  EXPECT_NEAR(modes[0].frequency_hz, std::min(ft, fr), 1e-5 * ft);
  EXPECT_NEAR(modes[1].frequency_hz, std::max(ft, fr), 1e-5 * ft);
  EXPECT_NEAR(modes[0].zeta, 0.0, 1e-9);
}

TEST(CarDynamics, CarModesAreLightlyDamped) {
  // the paper's car: two car modes near 1.6 and 2.1 Hz with zeta ~ 1%, four roller modes near 27 Hz
  const auto modes = continuous_modes(make_state_space(test::table2()).A);
  ASSERT_EQ(modes.size(), 6u);
  EXPECT_NEAR(modes[0].frequency_hz, 1.61, 0.01);
  EXPECT_NEAR(modes[1].frequency_hz, 2.08, 0.01);
  EXPECT_NEAR(modes[0].zeta, 0.011, 0.001);
  for (int i = 2; i < 6; ++i) EXPECT_NEAR(modes[i].frequency_hz, 27.0, 0.5);
}

TEST(CarDynamics, InvalidParametersAreRejected) {
  CarParameters p = test::table2();
  p.k1[2] = -1;
  EXPECT_THROW(make_car_dynamics(p), InvalidParameter);
  p = test::table2();
  p.m_c = 0;
  EXPECT_THROW(make_car_dynamics(p), InvalidParameter);
}

TEST(CarStateSpace, OutputsAreConsistentWithTheSecondOrderForm) {
  // random state and inputs: the acceleration outputs equal M^-1 (F - C q' - K q)
  const CarParameters p = test::table2();
  const CarDynamics d = make_car_dynamics(p);
  const StateSpace ss = make_state_space(
      p, {Output::CarAcceleration, Output::TiltAcceleration, Output::FloorAcceleration, Output::Shoe3});
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Random() * 1e-3,
                              qd = Eigen::Matrix<double, 6, 1>::Random() * 1e-2;
  Eigen::Vector4d xr = Eigen::Vector4d::Random() * 1e-4, vr = Eigen::Vector4d::Random() * 1e-3,
                  u = Eigen::Vector4d::Random() * 100;
  const Eigen::Matrix<double, 6, 1> qdd = d.M.inverse() * (d.K_r * xr + d.C_r * vr + d.B_u * u - d.C * qd - d.K * q);
  Eigen::VectorXd X(12), w(12);
  for (int j = 0; j < 6; ++j) {
    X(2 * j) = q(j);
    X(2 * j + 1) = qd(j);
  }
  w << xr, vr, u;
  const Eigen::VectorXd y = ss.C * X + ss.D() * w;
  EXPECT_NEAR(y(0), qdd(0), 1e-12);
  EXPECT_NEAR(y(1), qdd(1), 1e-12);
  EXPECT_NEAR(y(2), qdd(0) + p.floor_height * qdd(1), 1e-12);
  EXPECT_NEAR(y(3), q(4), 1e-15);
  // and the state derivative carries q' and q''
  const Eigen::VectorXd Xd = ss.A * X + ss.B() * w;
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(Xd(2 * j), qd(j), 1e-15);
    EXPECT_NEAR(Xd(2 * j + 1), qdd(j), 1e-9);
  }
}

}  // namespace
}  // namespace elevsim
