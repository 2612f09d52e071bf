// The design model built from an identified model (--design-model identified):
// from the analytic car posing as an identified model it is the analytic design
// model, matrix by matrix, and an LQG designed on it behaves as one designed on
// the analytic model.
#include <gtest/gtest.h>

#include <random>

#include "controllers/identification/model_resampling.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/training_loop.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1e-300, b.norm());
}

class DesignBasisFromSampleTime : public ::testing::TestWithParam<double> {};

TEST_P(DesignBasisFromSampleTime, TheAnalyticCarAsIdentifiedGivesTheAnalyticDesignModel) {
  const CarParameters p = test::table2();
  const double T = GetParam(), dt = 1e-3, lag = 0.005;
  const ContinuousModel cm = to_continuous(test::analytic_as_identified(p, T));
  const DesignModel id = identified_design_model(cm, test::kOutputs, p, dt, lag);
  const DesignModel an = analytic_design_model(p, dt, lag);
  ASSERT_EQ(id.states(), an.states());
  EXPECT_EQ(id.plant_states, 12);
  EXPECT_FALSE(id.analytic_states);  // its coordinates are its own, even at order 12
  EXPECT_TRUE(an.analytic_states);
  // the matrix logarithm's rounding, not more
  EXPECT_LT(relative(id.A, an.A), 1e-8);
  EXPECT_LT(relative(id.Bu, an.Bu), 1e-6);
  EXPECT_LT(relative(id.C, an.C), 1e-6);
  EXPECT_LT(relative(id.Cp, an.Cp), 1e-6);
  EXPECT_LT((id.Du - an.Du).norm(), 1e-6 * (1 + an.C.norm()));
  EXPECT_LT((id.Dp - an.Dp).norm(), 1e-6 * (1 + an.Cp.norm()));
  EXPECT_LT(relative(id.Br.leftCols(4), an.Br.leftCols(4)), 1e-6);
  EXPECT_EQ(id.Br.rightCols(4).norm(), 0.0);  // the identified model takes x_r alone
}

INSTANTIATE_TEST_SUITE_P(OneAndFiveMilliseconds, DesignBasisFromSampleTime, ::testing::Values(0.001, 0.005));

TEST(DesignBasis, AModelWithoutAnOutputTheDesignNeedsIsRefusedNamingIt) {
  const CarParameters p = test::table2();
  const ContinuousModel cm = to_continuous(test::analytic_as_identified(p, 0.005));
  std::vector<std::string> names = test::kOutputs;
  names[5] = "other";  // gap2
  try {
    identified_design_model(cm, names, p, 1e-3, 0.005);
    FAIL() << "accepted a model without gap2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gap2"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(design_basis_name(DesignBasis::Identified), "identified");
}

// LQG designed on each basis, in closed loop with the analytic car: the same
// LQR gain, and the same cost once the Kalman filters assume the same process
// noise (the identified basis has no v_r input, so the rail rate's share of the
// noise model, rail_rate_rms_mps, is set to zero for both)
TEST(DesignBasis, LqgOnTheIdentifiedBasisOfTheAnalyticCarCostsWhatTheAnalyticLqgCosts) {
  const CarParameters p = test::table2();
  const DesignModel an = analytic_design_model(p, 1e-3, 0.005);
  const DesignModel id =
      identified_design_model(to_continuous(test::analytic_as_identified(p, 0.005)), test::kOutputs, p, 1e-3, 0.005);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(4000, 8);
  for (long k = 0; k < R.rows(); ++k)
    for (int i = 0; i < 4; ++i) R(k, i) = 2e-5 * n(rng);
  EXPECT_LT(relative(design_lqr(id, LqrWeights{}), design_lqr(an, LqrWeights{})), 1e-5);
  NoiseModel noise;
  noise.rail_rate_rms_mps = 0;
  LqgController on_an(an, p, LqrWeights{}, noise, false, "lqg"), on_id(id, p, LqrWeights{}, noise, false, "lqg");
  const double c_an = controller_training_cost(an, p.u_max, on_an, noise, R, 5, 1.0);
  const double c_id = controller_training_cost(an, p.u_max, on_id, noise, R, 5, 1.0);
  ASSERT_TRUE(std::isfinite(c_an));
  EXPECT_NEAR(c_id, c_an, 1e-4 * c_an);
}

}  // namespace
}  // namespace elevsim
