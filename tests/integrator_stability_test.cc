// The integrator stability check against closed forms: an undamped oscillator
// x'' = -w^2 x is stable under RK4 exactly while w h <= 2 sqrt(2), and under
// symplectic Euler while w h < 2.
#include "controllers/model/integrator_stability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace elevsim {
namespace {

Eigen::MatrixXd oscillator(double w, double zeta = 0) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -w * w, -2 * zeta * w;
  return A;
}

TEST(IntegratorStability, Rk4AmplificationMatchesItsPolynomial) {
  EXPECT_DOUBLE_EQ(rk4_amplification({0, 0}), 1.0);
  // on the real axis R(-1) = 1 - 1 + 1/2 - 1/6 + 1/24 = 3/8
  EXPECT_NEAR(rk4_amplification({-1, 0}), 0.375, 1e-15);
  // on the imaginary axis |R(i y)|^2 = 1 - y^6/72 + y^8/576: exactly 1 at y = 2 sqrt(2)
  EXPECT_NEAR(rk4_amplification({0, 2 * std::numbers::sqrt2}), 1.0, 1e-12);
  EXPECT_GT(rk4_amplification({0, 2.9}), 1.0);
}

TEST(IntegratorStability, UndampedOscillatorUnderRk4HasTheClosedFormLimit) {
  const double w = 2 * std::numbers::pi * 100;  // 100 Hz
  const double h_limit = 2 * std::numbers::sqrt2 / w;
  const StabilityCheck below = check_integrator_stability(oscillator(w), 0.99 * h_limit, Integrator::Rk4);
  EXPECT_TRUE(below.stable);
  EXPECT_NEAR(below.stiffest_hz, 100.0, 1e-9);
  EXPECT_NEAR(below.largest_stable_h, h_limit, 1e-6 * h_limit);
  const StabilityCheck above = check_integrator_stability(oscillator(w), 1.01 * h_limit, Integrator::Rk4);
  EXPECT_FALSE(above.stable);
  EXPECT_NEAR(above.limit_hz, 2 * std::numbers::sqrt2 / (2 * std::numbers::pi * 1.01 * h_limit), 1e-9);
}

TEST(IntegratorStability, EulerLimitIsTwoOverOmega) {
  const double w = 500;
  EXPECT_TRUE(check_integrator_stability(oscillator(w), 1.9 / w, Integrator::SemiImplicitEuler).stable);
  const StabilityCheck c = check_integrator_stability(oscillator(w), 2.1 / w, Integrator::SemiImplicitEuler);
  EXPECT_FALSE(c.stable);
  EXPECT_NEAR(c.largest_stable_h, 2.0 / w, 1e-9);
}

TEST(IntegratorStability, DampingWidensTheRk4StepBeyondTheUndampedLimit) {
  // a damped mode sits off the imaginary axis, where RK4's region reaches further
  const double w = 1000;
  const double undamped = check_integrator_stability(oscillator(w), 1e-4, Integrator::Rk4).largest_stable_h;
  const double damped = check_integrator_stability(oscillator(w, 0.1), 1e-4, Integrator::Rk4).largest_stable_h;
  EXPECT_NEAR(damped / undamped, 2.95085 / 2.82843, 1e-4);  // |z| on the region's boundary at zeta 0.1
}

TEST(IntegratorStability, RefusesANonSquareMatrixOrAZeroStep) {
  EXPECT_THROW(check_integrator_stability(Eigen::MatrixXd(2, 3), 1e-3, Integrator::Rk4), std::invalid_argument);
  EXPECT_THROW(check_integrator_stability(oscillator(1), 0, Integrator::Rk4), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
