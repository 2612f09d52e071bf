#include "controllers/model/modal_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

namespace elevsim {
namespace {

Eigen::MatrixXd oscillator(double f, double zeta) {
  const double w = 2 * std::numbers::pi * f;
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -w * w, -2 * zeta * w;
  return A;
}

TEST(ModalAnalysis, RecoversFrequencyAndDampingOfOscillators) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, 4);
  A.topLeftCorner(2, 2) = oscillator(7.0, 0.05);
  A.bottomRightCorner(2, 2) = oscillator(1.5, 0.01);
  const auto m = continuous_modes(A);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].frequency_hz, 1.5, 1e-12);
  EXPECT_NEAR(m[0].zeta, 0.01, 1e-12);
  EXPECT_NEAR(m[1].frequency_hz, 7.0, 1e-12);
  EXPECT_NEAR(m[1].zeta, 0.05, 1e-12);
}

TEST(ModalAnalysis, OverdampedModeIsPairedFromRealRoots) {
  const auto m = continuous_modes(oscillator(3.0, 2.0));
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].frequency_hz, 3.0, 1e-9);
  EXPECT_NEAR(m[0].zeta, 2.0, 1e-9);
}

TEST(ModalAnalysis, DiscreteModesUndoTheExponentialMap) {
  const double dt = 0.002;
  const Eigen::MatrixXd Ad = (oscillator(4.0, 0.2) * dt).exp();
  const auto m = discrete_modes(Ad, dt);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].frequency_hz, 4.0, 1e-9);
  EXPECT_NEAR(m[0].zeta, 0.2, 1e-9);
}

}  // namespace
}  // namespace elevsim
