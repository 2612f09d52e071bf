#include <gtest/gtest.h>

#include <random>

#include "controllers/identification/lifted_identification.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "plugin/rail_profile.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

// the analytic car sampled at dt: PRBS forces (+-100 N, 20 ms holds, zero-order
// hold) and the default white rail (first-order hold); outputs Y = [x_c, theta,
// a_com, theta_ddot] with the documented sensor noise times `noise`
struct Record {
  Eigen::MatrixXd F, Y, Y_clean;
};
Record analytic_record(double dt, double T, uint64_t seed, double noise) {
  const StateSpace ss = make_state_space(test::table2());
  RailContext c;
  c.duration_s = T + 1;
  c.seed = seed;
  const auto rail = make_rail("white", c);
  const FohSystem foh = discretize_foh(ss.A, ss.B_rail, dt);
  const ZohSystem zoh = discretize_zoh(ss.A, ss.B_u, dt);
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd(0, 1);
  const double rms[4] = {1e-6, 1e-6, 3e-3, 3e-3};
  const long N = std::lround(T / dt);
  Record r{Eigen::MatrixXd(N, 8), Eigen::MatrixXd(N, 4), Eigen::MatrixXd(N, 4)};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12), u = Eigen::VectorXd::Zero(4), w0(8), w1(8);
  RailSample r0, r1;
  for (long k = 0; k < N; ++k) {
    rail->at(k * dt, r0);
    rail->at((k + 1) * dt, r1);
    if (k % std::lround(0.02 / dt) == 0)
      for (int i = 0; i < 4; ++i) u(i) = (g() & 1) ? 100 : -100;
    w0 << Eigen::Map<Eigen::Vector4d>(r0.x.data()), Eigen::Map<Eigen::Vector4d>(r0.v.data());
    w1 << Eigen::Map<Eigen::Vector4d>(r1.x.data()), Eigen::Map<Eigen::Vector4d>(r1.v.data());
    const Eigen::VectorXd y = ss.C * x + ss.D_rail * w0 + ss.D_u * u;
    r.Y_clean.row(k) = y.transpose();
    for (int o = 0; o < 4; ++o) r.Y(k, o) = y(o) + noise * rms[o] * nd(g);
    r.F.row(k) << u.transpose(), w0.head(4).transpose();
    x = foh.Ad * x + foh.B0 * w0 + foh.B1 * w1 + zoh.Bd * u;
  }
  return r;
}

const std::vector<std::string> kNames = {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"};

TEST(HankelToeplitzModel, LiftedStateSpaceIsExact) {
  // the analytic car, forces in, paper outputs: the lifted model of Eqs. 6-9
  // reproduces the state-space free run, for any p with p ny >= n
  const StateSpace ss = make_state_space(test::table2());
  const ZohSystem z = discretize_zoh(ss.A, ss.B_u, 0.005);
  const DiscreteStateSpace d{z.Ad, z.Bd, ss.C, ss.D_u, 0.005};
  std::mt19937_64 g(3);
  Eigen::MatrixXd F(3000, 4);
  for (long k = 0; k < F.rows(); ++k)
    for (int i = 0; i < 4; ++i) F(k, i) = (g() & 1) ? 50.0 : -50.0;
  const Eigen::MatrixXd y = d.simulate(F);
  for (int p : {2, 5, 8}) {
    const HankelToeplitzModel m = HankelToeplitzModel::from_state_space(d, p);
    EXPECT_LT((m.simulate(F) - y).norm() / y.norm(), 1e-9) << p;
    EXPECT_LT(m.free_run_radius(), 1.0);
    const auto h = m.markov(), h_ss = d.markov(p);
    for (int k = 0; k < p; ++k) EXPECT_LT((h[k] - h_ss[k]).norm(), 1e-9 * (1 + h_ss[k].norm())) << k;
    // one block ahead from measured outputs is exact as well
    EXPECT_LT((m.predict_ahead(F, y, 1) - y).norm() / y.norm(), 1e-9);
  }
  // its observable part has 8 states (the two antisymmetric roller modes are unseen): p = 1 is too short
  EXPECT_EQ(d.observable_part().A.rows(), 8);
  EXPECT_THROW(HankelToeplitzModel::from_state_space(d, 1), std::invalid_argument);
}

TEST(Identification, SubspaceModelRunsFreeOnNoisyData) {
  const double dt = 0.005;
  const Record train = analytic_record(dt, 40, 1, 1.0), valid = analytic_record(dt, 20, 2, 1.0);
  const Realisation r = identify_realisation(train.F, train.Y, dt, kNames, {});
  EXPECT_EQ(r.model.A.rows(), 8);  // two antisymmetric roller modes are unseen by the car outputs
  const Eigen::VectorXd fit = fit_percent(valid.Y_clean, r.model.simulate(valid.F));
  for (int o = 0; o < 4; ++o) EXPECT_GT(fit(o), 97.0) << o;

  // Markov parameters of the force channels against the analytic model at the same dt
  const StateSpace ss = make_state_space(test::table2());
  const ZohSystem z = discretize_zoh(ss.A, ss.B_u, dt);
  const auto h_true = DiscreteStateSpace{z.Ad, z.Bd, ss.C, ss.D_u, dt}.markov(200);
  const auto h_id = r.model.markov(200);
  double err = 0, ref = 0;
  for (int k = 0; k < 200; ++k) {
    err += (h_id[k].leftCols(4) - h_true[k]).squaredNorm();
    ref += h_true[k].squaredNorm();
  }
  EXPECT_LT(std::sqrt(err / ref), 0.05);  // stated tolerance: 5% of the first 1 s of impulse response
}

TEST(Identification, PaperLeastSquaresIsExactWithoutNoiseAndDegradesWithIt) {
  const double dt = 0.005;
  const Record train = analytic_record(dt, 40, 1, 0.0), valid = analytic_record(dt, 20, 2, 0.0);
  // p = 2: p ny = 8 is the car's observable order, so the deadbeat M is unique
  const HankelToeplitzModel m = identify_lifted_ls(train.F, train.Y, kNames, {2, 0.0});
  const Eigen::VectorXd clean = fit_percent(valid.Y_clean, m.simulate(valid.F));
  for (int o = 0; o < 4; ++o) EXPECT_GT(clean(o), 99.0) << o;
  const Record noisy = analytic_record(dt, 40, 1, 1.0);
  const Eigen::VectorXd fit =
      fit_percent(valid.Y_clean, identify_lifted_ls(noisy.F, noisy.Y, kNames, {2, 0.0}).simulate(valid.F));
  EXPECT_LT(fit.minCoeff(), clean.minCoeff());  // the equation-error bias
}

TEST(Identification, ErrorsNameTheProblem) {
  const Record r = analytic_record(0.005, 10, 1, 1.0);
  Eigen::MatrixXd F = r.F;
  F.col(5).setConstant(1e-4);
  try {
    identify_lifted_ls(F, r.Y, kNames, {3, 0.0});
    FAIL();
  } catch (const IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find("xr2"), std::string::npos) << e.what();
  }
  F = r.F;
  F.col(3) = 2 * F.col(0) - F.col(1);
  try {
    identify_realisation(F, r.Y, 0.005, kNames, {});
    FAIL();
  } catch (const IdentificationError& e) {
    EXPECT_NE(std::string(e.what()).find("linear combinations"), std::string::npos) << e.what();
  }
  EXPECT_THROW(identify_lifted_ls(r.F.topRows(50), r.Y.topRows(50), kNames, {6, 0.0}), IdentificationError);
}

}  // namespace
}  // namespace elevsim
