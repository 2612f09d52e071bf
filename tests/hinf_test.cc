// hinf: the H-infinity synthesis against an independent computation of the
// closed loop's norm (a finer frequency grid than the synthesis' own check),
// against a scalar case with a closed-form optimum, against LQG (the H2
// optimum of the same plant) when gamma is large, and the law on the analytic
// car (stable, better than passive, no force from a sensor offset).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/estimators/sensor_observer.h"
#include "controllers/instrumentation.h"
#include "controllers/laws/hinf_controller.h"
#include "controllers/laws/hinf_synthesis.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"
#include "tests/linear_closed_loop.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

// x(k+1) = a x + w + u, z = [x; r u], y = x + s v: the scalar plant of the
// synthesis tests
GeneralizedPlant scalar_plant(double a, double r, double s) {
  GeneralizedPlant P;
  P.A = Eigen::MatrixXd::Constant(1, 1, a);
  P.B1 = Eigen::MatrixXd(1, 2);
  P.B1 << 1, 0;
  P.B2 = Eigen::MatrixXd::Constant(1, 1, 1);
  P.C1 = Eigen::MatrixXd(2, 1);
  P.C1 << 1, 0;
  P.D11 = Eigen::MatrixXd::Zero(2, 2);
  P.D12 = Eigen::MatrixXd(2, 1);
  P.D12 << 0, r;
  P.C2 = Eigen::MatrixXd::Constant(1, 1, 1);
  P.D21 = Eigen::MatrixXd(1, 2);
  P.D21 << 0, s;
  return P;
}

TEST(HinfSynthesis, TheClosedLoopMeetsItsGammaAndTheRefusedGammaIsBelowItsNorm) {
  // an unstable scalar plant: the bisection's bracket holds the norm of the
  // closed loop that the controller at the least admissible gamma gives
  const GeneralizedPlant P = scalar_plant(1.2, 0.5, 0.3);
  const HinfSynthesis s = synthesise_hinf(P, 1.0, 1e-4);
  const double norm = hinf_norm_on_grid(close_loop(P, s.controller), 1.0, 1e-4, 4000);
  EXPECT_LT(s.gamma_refused, s.gamma_reached);
  EXPECT_LE(norm, s.gamma * (1 + 1e-6));
  // no controller reaches the refused gamma, so neither does this one
  EXPECT_GE(norm, s.gamma_refused * (1 - 1e-6));
  EXPECT_LT(close_loop(P, s.controller).A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

TEST(HinfSynthesis, AScalarCaseReachesItsClosedFormOptimum) {
  // x(k+1) = w + u, z = [x; r u], y = x + s v: u_k sees x_k but not w_k, so
  // the transfer from w to x is z^-1 (1 + U(z)) with U stable and strictly
  // proper; by the maximum modulus principle |1 + U| reaches |1 + U(inf)| = 1
  // on the unit circle, so no controller does better than u = 0, whose norm
  // is 1: gamma_opt = 1
  const GeneralizedPlant P = scalar_plant(0.0, 0.5, 0.3);
  const HinfSynthesis s = synthesise_hinf(P, 1.0, 1e-4);
  EXPECT_NEAR(s.gamma_reached, 1.0, 2e-3);
  EXPECT_LE(s.gamma_refused, 1.0);
}

TEST(HinfSynthesis, APlantTheMethodCannotTakeIsRefusedNamingWhy) {
  GeneralizedPlant P = scalar_plant(0.5, 0.0, 0.3);  // no weight on the command
  try {
    (void)hinf_controller_at(P, 10);
    FAIL() << "D12 = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("D12"), std::string::npos) << e.what();
  }
}

DesignModel car_model() { return analytic_design_model(test::table2(), 1e-3, 0.005); }

NoiseModel typical_noise() {
  NoiseModel n;
  static_cast<SensorDensities&>(n) = sensor_set("typical").density;
  n.response = sensor_set("typical").response;
  n.bias = sensor_set("typical").bias;
  return n;
}

TEST(Hinf, OnTheCarItMeetsItsGammaOnItsDesignModel) {
  const DesignModel dm = car_model();
  const HinfController c(dm, test::table2(), typical_noise(), HinfOptions{});
  const HinfSynthesis& s = c.synthesis();
  const ClosedLoop T = close_loop(c.plant(), s.controller);
  EXPECT_LT(T.A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  const double norm = hinf_norm_on_grid(T, dm.dt, 0.01, 1500);
  EXPECT_LE(norm, s.gamma * (1 + 1e-6));
  EXPECT_GE(norm, s.gamma_refused * (1 - 1e-3));  // within the bracket: the controller is close to optimal
  EXPECT_NEAR(s.gamma, 1.2 * s.gamma_reached, 1e-12 * s.gamma);
  // the uncertainty's loop is part of the closed loop: its gain is at most the whole's, and above 0
  EXPECT_GT(c.uncertainty_loop_gain(), 0);
  EXPECT_LE(c.uncertainty_loop_gain(), norm * (1 + 1e-9));
}

// the linear car driven by a white rail, the controller on its measurements
// (no noise, no low-pass), with an offset on both accelerometers: over the
// last half of 20 s, the RMS of x_c'' (m/s^2) and the largest |mean force| of
// a shoe (N)
test::LinearRun closed_loop(Controller& c, const DesignModel& pm, uint64_t seed, double offset_mps2 = 0) {
  return test::linear_closed_loop(c, pm, seed, 20000, offset_mps2);
}

using Zero = test::ZeroController;

TEST(Hinf, ReducesTheCarsAcceleration) {
  const DesignModel dm = car_model();
  const CarParameters p = test::table2();
  HinfController hinf(dm, p, NoiseModel{}, HinfOptions{});
  Zero passive;
  const double a0 = closed_loop(passive, dm, 3).rms, a = closed_loop(hinf, dm, 3).rms;
  ASSERT_TRUE(std::isfinite(a));
  EXPECT_LT(a, 0.5 * a0);
}

// the closed loop's H2 norm, sqrt(trace(C W C' + D D')) with W = A W A' + B B'
// (Smith's doubling: W = sum_k A^k B B' A'^k)
double h2_norm(const ClosedLoop& T) {
  Eigen::MatrixXd W = T.B * T.B.transpose(), A = T.A;
  for (int k = 0; k < 40; ++k) {
    W += A * W * A.transpose();
    A = (A * A).eval();
  }
  return std::sqrt((T.C * W * T.C.transpose() + T.D * T.D.transpose()).trace());
}

// LQG (its Kalman filter's predictor-corrector and its LQR) as an output
// feedback on the H-infinity plant's measurements (per their noise sd) and
// commands (per kForceScale): state [zeta_{k|k-1}; u_{k-1}]
OutputFeedback lqg_as_output_feedback(const DesignModel& dm, const NoiseModel& noise) {
  const SensorObserver obs = design_kalman(dm, noise);
  const SensorObserverModel& m = obs.model();
  const int nz = m.states();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(kShoes, nz);
  G.leftCols(dm.states()) = -design_lqr(dm, LqrWeights{});
  const Eigen::MatrixXd Sy = sample_noise_sd(noise, dm.dt).asDiagonal();
  // zeta_{k|k} = Zx zeta_{k|k-1} + Zu u_{k-1} + Zy y_s
  const Eigen::MatrixXd Zx = Eigen::MatrixXd::Identity(nz, nz) - obs.gain() * m.C, Zu = -obs.gain() * m.D,
                        Zy = obs.gain() * Sy, ABG = m.A + m.Bu * G;
  OutputFeedback K;
  K.AK.resize(nz + kShoes, nz + kShoes);
  K.AK << ABG * Zx, ABG * Zu + m.Eu, G * Zx, G * Zu;
  K.BK.resize(nz + kShoes, kSensors);
  K.BK << ABG * Zy, G * Zy;
  K.CK.resize(kShoes, nz + kShoes);
  K.CK << G * Zx / kForceScale, G * Zu / kForceScale;
  K.DK = G * Zy / kForceScale;
  return K;
}

TEST(Hinf, ForALargeGammaItIsLqgsH2DesignAndItsOptimumIsBelowLqgsNorm) {
  // the same weights and noises, no uncertainty channel: the plant's H2
  // optimum is LQG, and the central H-infinity controller tends to it as
  // gamma grows; at the optimum its H-infinity norm is at most LQG's
  const DesignModel dm = car_model();
  const NoiseModel noise;
  HinfOptions o;
  o.input_uncertainty = 0;
  GeneralizedPlant P = hinf_generalized_plant(dm, noise, o);
  const int m1 = hinf_channels(dm, noise).uncertainty;  // without w_D's columns
  P.B1 = P.B1.leftCols(m1).eval();
  P.D11 = P.D11.leftCols(m1).eval();
  P.D21 = P.D21.leftCols(m1).eval();
  const ClosedLoop lqg = close_loop(P, lqg_as_output_feedback(dm, noise));
  ASSERT_LT(lqg.A.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  const HinfSynthesis large = synthesise_hinf(P, 1e3), optimal = synthesise_hinf(P, 1.0);
  const ClosedLoop h2 = close_loop(P, large.controller);
  EXPECT_NEAR(h2_norm(h2), h2_norm(lqg), 5e-3 * h2_norm(lqg));
  EXPECT_GE(h2_norm(h2), h2_norm(lqg) * (1 - 1e-9));  // LQG is the H2 optimum
  const double lqg_inf = hinf_norm_on_grid(lqg, dm.dt, 0.01, 1500);
  EXPECT_LE(optimal.gamma_reached, lqg_inf * (1 + 1e-3));
  EXPECT_LE(hinf_norm_on_grid(close_loop(P, optimal.controller), dm.dt, 0.01, 1500), optimal.gamma * (1 + 1e-6));
}

TEST(DesignLoop, LqgsSpectralRadiusIsThatOfItsWholeLoopOnTheDesignModel) {
  // by the separation principle (Controller::design_loop_spectral_radius),
  // against the whole loop of plant and filter built as one output feedback
  const DesignModel dm = car_model();
  const NoiseModel noise;
  HinfOptions o;
  o.input_uncertainty = 0;
  const GeneralizedPlant P = hinf_generalized_plant(dm, noise, o);
  const ClosedLoop whole = close_loop(P, lqg_as_output_feedback(dm, noise));
  const LqgController lqg(dm, test::table2(), LqrWeights{}, noise, false, "lqg");
  const double rho = whole.A.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_NEAR(lqg.design_loop_spectral_radius(), rho, 1e-9);
  EXPECT_LT(rho, 1.0);
  const HinfController hinf(dm, test::table2(), noise, HinfOptions{});
  EXPECT_LT(hinf.design_loop_spectral_radius(), 1.0);
}

TEST(Hinf, TheWashoutKeepsAnOffsetOutOfTheForce) {
  // with the typical set's offsets in the design, a constant 1 mg on both
  // accelerometers gives no lasting force: the same RMS as without it
  const DesignModel dm = car_model();
  const CarParameters p = test::table2();
  NoiseModel noise;  // the typical offsets, the ideal response (the test's sensors have no low-pass)
  noise.bias = sensor_set("typical").bias;
  HinfController hinf(dm, p, noise, HinfOptions{});
  const test::LinearRun without = closed_loop(hinf, dm, 5), with = closed_loop(hinf, dm, 5, 9.81e-3);
  EXPECT_LT(std::abs(with.mean_force - without.mean_force), 0.5);  // N
  EXPECT_NEAR(with.rms, without.rms, 0.01 * without.rms);
  // without a washout in the design (no offsets in the noise model) the same offset pushes
  HinfController plain(dm, p, NoiseModel{}, HinfOptions{});
  EXPECT_GT(closed_loop(plain, dm, 5, 9.81e-3).mean_force - closed_loop(plain, dm, 5).mean_force, 5.0);
}

}  // namespace
}  // namespace elevsim
