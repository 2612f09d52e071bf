#include "controllers/laws/riccati.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace elevsim {
namespace {

double spectral_radius(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

// DARE right-hand side A'XA - (A'XB + S)(R + B'XB)^{-1}(B'XA + S') + Q
Eigen::MatrixXd dare_rhs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const Eigen::MatrixXd& X) {
  const Eigen::MatrixXd H = B.transpose() * X * A + S.transpose();
  return A.transpose() * X * A - H.transpose() * (R + B.transpose() * X * B).ldlt().solve(H) + Q;
}

// three masses in a chain between two walls, forces on masses 1 and 3, stiffness-
// proportional damping (zeta ~ 0.5 % at 10 rad/s), zero-order hold at dt = 10 ms.
// State x = [positions (m); velocities (m/s)], input u = forces (N).
struct Plant {
  Eigen::MatrixXd A, B;
};
Plant mass_spring() {
  const Eigen::Vector3d mass(1.0, 2.0, 1.5);          // kg
  const Eigen::Vector4d k(100.0, 80.0, 120.0, 60.0);  // N/m: wall-m1, m1-m2, m2-m3, m3-wall
  Eigen::Matrix3d K;
  K << k(0) + k(1), -k(1), 0, -k(1), k(1) + k(2), -k(2), 0, -k(2), k(2) + k(3);
  const Eigen::Matrix3d D = 1e-3 * K;  // N s/m
  const Eigen::Matrix3d Minv = mass.cwiseInverse().asDiagonal();
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(3, 2);
  F(0, 0) = 1;
  F(2, 1) = 1;
  // x' = Ac x + Bc u, Ac = [0 I; -M^-1 K  -M^-1 D], Bc = [0; M^-1 F]
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(6, 6), Bc = Eigen::MatrixXd::Zero(6, 2);
  Ac.topRightCorner(3, 3).setIdentity();
  Ac.bottomLeftCorner(3, 3) = -Minv * K;
  Ac.bottomRightCorner(3, 3) = -Minv * D;
  Bc.bottomRows(3) = Minv * F;
  // expm([[Ac, Bc], [0, 0]] dt) = [[A, B], [0, I]]
  const double dt = 0.01;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(8, 8);
  M.topLeftCorner(6, 6) = Ac;
  M.topRightCorner(6, 2) = Bc;
  const Eigen::MatrixXd E = (M * dt).exp();
  return {E.topLeftCorner(6, 6), E.topRightCorner(6, 2)};
}

Eigen::MatrixXd state_weight() {
  Eigen::VectorXd q(6);
  q << 1e3, 1e3, 1e3, 1, 1, 1;  // 1/m^2 and s^2/m^2 (cost in N^2 units with R below)
  return q.asDiagonal();
}

Eigen::MatrixXd mat(int r, int c, std::initializer_list<double> v) {
  Eigen::MatrixXd M(r, c);
  auto it = v.begin();
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) M(i, j) = *it++;
  return M;
}

// expects `f` to throw E with `part` in its message
template <class E, class F>
void expect_throw_with(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one containing \"" << part << "\"";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(RiccatiDare, ScalarMatchesThePositiveRootOfTheQuadratic) {
  // x = a^2 x - a^2 b^2 x^2 / (r + b^2 x) + q  <=>  b^2 x^2 + (r (1 - a^2) - q b^2) x - q r = 0
  const double a = 1.2, b = 0.5, q = 2.0, r = 0.3;  // open loop unstable
  const double c1 = r * (1 - a * a) - q * b * b;
  const double x = (-c1 + std::sqrt(c1 * c1 + 4 * b * b * q * r)) / (2 * b * b);
  const DareSolution s = solve_dare(mat(1, 1, {a}), mat(1, 1, {b}), mat(1, 1, {q}), mat(1, 1, {r}));
  EXPECT_NEAR(s.X(0, 0), x, 1e-12 * x);
  EXPECT_NEAR(s.K(0, 0), a * b * x / (r + b * b * x), 1e-12);  // K = (r + b^2 x)^{-1} b x a
  EXPECT_LT(std::abs(a - b * s.K(0, 0)), 1.0);
  EXPECT_LT(s.residual, 1e-14);
}

TEST(RiccatiDare, LightlyDampedMassSpringMatchesTheRiccatiDifferenceEquation) {
  const Plant p = mass_spring();
  EXPECT_NEAR(spectral_radius(p.A), 1.0, 1e-3);  // lightly damped: poles just inside the unit circle
  const Eigen::MatrixXd Q = state_weight(), R = 1e-2 * Eigen::MatrixXd::Identity(2, 2);
  const DareSolution s = solve_dare(p.A, p.B, Q, R);

  EXPECT_LT(s.residual, 1e-10);
  EXPECT_EQ((s.X - s.X.transpose()).norm(), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(s.X).eigenvalues().minCoeff(), 0.0);
  const double rho = spectral_radius(p.A - p.B * s.K);
  EXPECT_LT(rho, 1.0);
  EXPECT_NEAR(s.closed_loop_poles.cwiseAbs().maxCoeff(), rho, 1e-12);
  EXPECT_GT(s.rcond, 0.0);

  // independent: X_{k+1} = A'X_k A - A'X_k B (R + B'X_k B)^{-1} B'X_k A + Q from X_0 = Q
  Eigen::MatrixXd X = Q;
  const Eigen::MatrixXd S0 = Eigen::MatrixXd::Zero(6, 2);
  int k = 0;
  for (; k < 1000000; ++k) {
    Eigen::MatrixXd Xn = dare_rhs(p.A, p.B, Q, R, S0, X);
    Xn = 0.5 * (Xn + Xn.transpose());
    const double change = (Xn - X).norm() / Xn.norm();
    X = Xn;
    if (change < 1e-15) break;
  }
  ASSERT_LT(k, 1000000) << "Riccati difference equation did not converge";
  EXPECT_LT((s.X - X).norm() / X.norm(), 1e-8) << "after " << k << " iterations";
  // the gain of the converged iteration agrees too
  const Eigen::MatrixXd Kit = (R + p.B.transpose() * X * p.B).ldlt().solve(p.B.transpose() * X * p.A);
  EXPECT_LT((s.K - Kit).norm() / Kit.norm(), 1e-8);
}

TEST(RiccatiDare, CrossWeightEqualsTheTransformedProblemWithoutIt) {
  const Plant p = mass_spring();
  const Eigen::MatrixXd Q = state_weight(), R = mat(2, 2, {2e-2, 5e-3, 5e-3, 1e-2});
  Eigen::MatrixXd S(6, 2);
  S << 0.3, -0.1, 0.2, 0.05, -0.1, 0.25, 0.02, 0.01, -0.03, 0.04, 0.01, -0.02;
  // u'Ru + 2x'Su + x'Qx = (u + R^-1 S'x)'R(u + R^-1 S'x) + x'(Q - S R^-1 S')x
  const Eigen::MatrixXd Rinv_St = R.ldlt().solve(S.transpose());
  const Eigen::MatrixXd Abar = p.A - p.B * Rinv_St, Qbar = Q - S * Rinv_St;
  ASSERT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Qbar).eigenvalues().minCoeff(), 0.0);

  const DareSolution with_s = solve_dare(p.A, p.B, Q, R, S);
  const DareSolution bar = solve_dare(Abar, p.B, 0.5 * (Qbar + Qbar.transpose()), R);
  EXPECT_LT(with_s.residual, 1e-10);
  EXPECT_LT((with_s.X - bar.X).norm() / bar.X.norm(), 1e-8);
  // u = -K x = -(Kbar + R^-1 S') x
  const Eigen::MatrixXd K = bar.K + Rinv_St;
  EXPECT_LT((with_s.K - K).norm() / K.norm(), 1e-8);
  EXPECT_LT(spectral_radius(p.A - p.B * with_s.K), 1.0);
  // and the cross term matters: without it the solution differs
  EXPECT_GT((solve_dare(p.A, p.B, Q, R).X - with_s.X).norm() / with_s.X.norm(), 1e-3);
}

TEST(RiccatiKalman, SteadyStateGainsSatisfyTheFilterRiccatiEquation) {
  const Plant p = mass_spring();
  // positions of masses 1 and 3 measured (m); force noise on the actuated masses
  // plus a small state noise so that W > 0
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2, 6);
  C(0, 0) = 1;
  C(1, 2) = 1;
  const Eigen::MatrixXd W =
      p.B * (4.0 * Eigen::MatrixXd::Identity(2, 2)) * p.B.transpose() + 1e-10 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd V = mat(2, 2, {1e-8, 0, 0, 2e-8});  // (0.1 mm)^2
  const KalmanFilterGains g = steady_state_kalman(p.A, C, W, V);

  ASSERT_EQ(g.P.rows(), 6);
  ASSERT_EQ(g.L.rows(), 6);
  ASSERT_EQ(g.L.cols(), 2);
  EXPECT_EQ((g.P - g.P.transpose()).norm(), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g.P).eigenvalues().minCoeff(), 0.0);
  // P = A P A' - A P C'(C P C' + V)^{-1} C P A' + W
  const Eigen::MatrixXd Sy = C * g.P * C.transpose() + V;
  const Eigen::MatrixXd rhs =
      p.A * g.P * p.A.transpose() - p.A * g.P * C.transpose() * Sy.inverse() * C * g.P * p.A.transpose() + W;
  EXPECT_LT((g.P - rhs).norm() / g.P.norm(), 1e-10);
  // L = P C'(C P C' + V)^{-1}, Kp = A L
  EXPECT_LT((g.L - g.P * C.transpose() * Sy.inverse()).norm() / g.L.norm(), 1e-10);
  EXPECT_LT((g.Kp - p.A * g.L).norm() / g.Kp.norm(), 1e-14);
  // estimator error e_{k+1} = (A - Kp C) e_k decays
  EXPECT_LT(spectral_radius(p.A - g.Kp * C), 1.0);
  // the posterior covariance (I - L C) P is smaller than the prior
  const Eigen::MatrixXd post = (Eigen::MatrixXd::Identity(6, 6) - g.L * C) * g.P;
  EXPECT_LT(post.trace(), g.P.trace());
}

// scalar x+ = a x + w, y = c x + v with E[w v] = s: the filter Riccati equation
//   P = a^2 P + W - (a P c + s)^2 / (c^2 P + V)
// is the quadratic c^2 P^2 + (V - a^2 V + 2 a c s - c^2 W) P - (W V - s^2) = 0,
// whose positive root is P; L = P c / (c^2 P + V), M = s / (c^2 P + V), Kp = a L + M
TEST(RiccatiKalman, CorrelatedNoiseMatchesTheScalarClosedForm) {
  const double a = 0.95, c = 2.0, W = 0.3, V = 0.5, s = 0.25;
  const double qa = c * c, qb = V - a * a * V + 2 * a * c * s - c * c * W, qc = -(W * V - s * s);
  const double P = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const KalmanFilterGains g =
      steady_state_kalman(mat(1, 1, {a}), mat(1, 1, {c}), mat(1, 1, {W}), mat(1, 1, {V}), mat(1, 1, {s}));
  const double Re = c * c * P + V;
  EXPECT_NEAR(g.P(0, 0), P, 1e-12 * P);
  EXPECT_NEAR(g.L(0, 0), P * c / Re, 1e-12);
  EXPECT_NEAR(g.M(0, 0), s / Re, 1e-12);
  EXPECT_NEAR(g.Kp(0, 0), a * P * c / Re + s / Re, 1e-12);
  // without the cross term the same call is the uncorrelated filter, and M is zero
  const KalmanFilterGains u = steady_state_kalman(mat(1, 1, {a}), mat(1, 1, {c}), mat(1, 1, {W}), mat(1, 1, {V}));
  EXPECT_EQ(u.M.norm(), 0.0);
  EXPECT_GT(std::abs(u.P(0, 0) - P), 1e-3);
}

TEST(RiccatiErrors, MismatchedDimensionsAreNamed) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2) * 0.5, B = mat(2, 1, {0, 1});
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2), R = mat(1, 1, {1});
  expect_throw_with<std::invalid_argument>(
      [&] {
        solve_dare(A, mat(3, 1, {0, 1, 0}), Q, R);
      },
      "B is 3x1, expected 2x1");
  expect_throw_with<std::invalid_argument>([&] { solve_dare(mat(2, 3, {1, 0, 0, 0, 1, 0}), B, Q, R); }, "A is 2x3");
  expect_throw_with<std::invalid_argument>([&] { solve_dare(A, B, Eigen::MatrixXd::Identity(3, 3), R); },
                                           "Q is 3x3, expected 2x2");
  expect_throw_with<std::invalid_argument>([&] { solve_dare(A, B, Q, Eigen::MatrixXd::Identity(2, 2)); },
                                           "R is 2x2, expected 1x1");
  expect_throw_with<std::invalid_argument>(
      [&] {
        solve_dare(A, B, Q, R, mat(1, 2, {0, 0}));
      },
      "S is 1x2, expected 2x1");
  expect_throw_with<std::invalid_argument>([&] { solve_dare(Eigen::MatrixXd(), B, Q, R); }, "A is empty");
  expect_throw_with<std::invalid_argument>(
      [&] {
        steady_state_kalman(A, mat(1, 3, {1, 0, 0}), Q, R);
      },
      "C is 1x3, expected 1x2");
  expect_throw_with<std::invalid_argument>(
      [&] {
        steady_state_kalman(A, mat(1, 2, {1, 0}), Q, Eigen::MatrixXd::Identity(2, 2));
      },
      "V is 2x2, expected 1x1");
}

TEST(RiccatiErrors, WeightsMustBeSymmetricAndRPositiveDefinite) {
  const Eigen::MatrixXd A = mat(2, 2, {0.9, 0.1, 0, 0.8}), B = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  expect_throw_with<std::invalid_argument>(
      [&] {
        solve_dare(A, B, Q, mat(2, 2, {1, 0, 0, -1}));
      },
      "R is not positive definite");
  expect_throw_with<std::invalid_argument>([&] { solve_dare(A, B, Q, Eigen::MatrixXd::Zero(2, 2)); },
                                           "R is not positive definite");
  expect_throw_with<std::invalid_argument>(
      [&] {
        solve_dare(A, B, mat(2, 2, {1, 0.5, 0, 1}), Q);
      },
      "Q is not symmetric");
  expect_throw_with<std::invalid_argument>(
      [&] {
        solve_dare(A, B, Q, mat(2, 2, {1, NAN, NAN, 1}));
      },
      "R has non-finite entries");
  expect_throw_with<std::invalid_argument>(
      [&] {
        steady_state_kalman(A, Eigen::MatrixXd::Identity(2, 2), Q, mat(2, 2, {1, 2, 2, 1}));
      },
      "V is not positive definite");
}

TEST(RiccatiErrors, UnstabilisablePairThrows) {
  // the mode at 2 is not reached by the input
  const Eigen::MatrixXd A = mat(2, 2, {2, 0, 0, 0.5}), B = mat(2, 1, {0, 1});
  expect_throw_with<std::runtime_error>([&] { solve_dare(A, B, Eigen::MatrixXd::Identity(2, 2), mat(1, 1, {1})); },
                                        "not stabilisable");
  // dual: the mode at 2 is not seen by the measurement
  expect_throw_with<std::runtime_error>(
      [&] {
        steady_state_kalman(A, mat(1, 2, {0, 1}), Eigen::MatrixXd::Identity(2, 2), mat(1, 1, {1}));
      },
      "(A,C) not detectable");
}

TEST(RiccatiErrors, UndetectableModeOnTheUnitCircleThrows) {
  // x_{k+1} = x_k + u_k with no state weight: the pencil has a double eigenvalue at z = 1,
  // the only solution X = 0 gives K = 0 and a closed-loop pole at 1
  expect_throw_with<std::runtime_error>(
      [&] { solve_dare(mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {0}), mat(1, 1, {1})); }, "not detectable");
}

}  // namespace
}  // namespace elevsim
