// transmission_zeros against systems whose zeros are known in closed form.
#include "controllers/model/transmission_zeros.h"

#include <gtest/gtest.h>

#include <cmath>

namespace elevsim {
namespace {

// G(z) = (z^2 + b1 z + b0) / (z^3 + a2 z^2 + a1 z + a0) in controllable
// canonical form: its zeros are the numerator's roots
struct Siso {
  Eigen::MatrixXd A, B, C;
};
Siso canonical(double a0, double a1, double a2, double b0, double b1) {
  Siso s;
  s.A.resize(3, 3);
  s.A << 0, 1, 0, 0, 0, 1, -a0, -a1, -a2;
  s.B = Eigen::Vector3d(0, 0, 1);
  s.C.resize(1, 3);
  s.C << b0, b1, 1;
  return s;
}

TEST(TransmissionZeros, ANumeratorsRootPairIsFoundWithItsFrequencyAndDamping) {
  const double dt = 1e-3;
  for (const double radius : {0.99, 1.002}) {  // inside the unit circle (damped) and outside (not)
    const double phi = 2 * M_PI * 11.6 * dt;   // 11.6 Hz
    // (z - r e^{j phi}) (z - r e^{-j phi}) = z^2 - 2 r cos(phi) z + r^2
    const Siso s = canonical(0.1, -0.2, 0.3, radius * radius, -2 * radius * std::cos(phi));
    const auto z = transmission_zeros(s.A, s.B, s.C, dt);
    ASSERT_EQ(z.size(), 1u);  // one of the conjugate pair
    const double sr = std::log(radius) / dt, si = phi / dt;
    EXPECT_NEAR(z[0].frequency_hz, std::hypot(sr, si) / (2 * M_PI), 1e-9);
    EXPECT_NEAR(z[0].damping, -sr / std::hypot(sr, si), 1e-9);
    EXPECT_EQ(z[0].damping<0, radius> 1);
  }
}

TEST(TransmissionZeros, TwoDecoupledChannelsHaveBothChannelsZeros) {
  const double dt = 1e-3;
  const Siso a = canonical(0.1, -0.2, 0.3, 0.98 * 0.98, -2 * 0.98 * std::cos(0.05));
  const Siso b = canonical(-0.05, 0.1, 0.2, 0.9 * 0.9, -2 * 0.9 * std::cos(0.2));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6), B = Eigen::MatrixXd::Zero(6, 2), C = Eigen::MatrixXd::Zero(2, 6);
  A.topLeftCorner(3, 3) = a.A;
  A.bottomRightCorner(3, 3) = b.A;
  B.block(0, 0, 3, 1) = a.B;
  B.block(3, 1, 3, 1) = b.B;
  C.block(0, 0, 1, 3) = a.C;
  C.block(1, 3, 1, 3) = b.C;
  const auto z = transmission_zeros(A, B, C, dt);
  ASSERT_EQ(z.size(), 2u);
  EXPECT_NEAR(z[0].frequency_hz, std::hypot(std::log(0.98), 0.05) / dt / (2 * M_PI), 1e-9);
  EXPECT_NEAR(z[1].frequency_hz, std::hypot(std::log(0.9), 0.2) / dt / (2 * M_PI), 1e-9);
}

TEST(TransmissionZeros, ASystemWithoutRelativeDegreeOneIsRefused) {
  const Siso s = canonical(0.1, -0.2, 0.3, 1, 0);
  Eigen::MatrixXd C(1, 3);
  C << 1, 0, 0;  // C B = 0: relative degree three
  EXPECT_THROW(transmission_zeros(s.A, s.B, C, 1e-3), std::invalid_argument);
  EXPECT_THROW(transmission_zeros(s.A, s.B, s.C, 0), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
