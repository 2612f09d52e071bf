// The design model built from an identified model (--design-model identified):
// from the analytic car posing as an identified model it is the analytic design
// model, matrix by matrix, and an LQG designed on it behaves as one designed on
// the analytic model.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/identification/model_resampling.h"
#include "controllers/instrumentation.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/car_state_space.h"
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

// The car in the coordinates an identified model has: the state x - B_v x_r,
// which folds the rail's rate into the x_r columns (B_x + A B_v) and gives the
// outputs a feedthrough of x_r (D_x + C B_v). The design model built from it
// keeps that feedthrough (Dr, Dpr), and the training loop closed around it costs
// a law what the loop around the analytic car costs; without the feedthrough
// the loop sees the rail's direct share of the acceleration go missing.
TEST(DesignBasis, TheRailsFeedthroughInAnIdentifiedModelsCoordinatesKeepsTheLoopsCost) {
  const CarParameters p = test::table2();
  const ContinuousModel cm = test::analytic_in_identified_coordinates(p);
  ASSERT_GT(cm.D.rightCols(4).norm(), 0);  // a_com and theta'' see x_r directly in these coordinates
  const DesignModel an = analytic_design_model(p, 1e-3, 0.005);
  const DesignModel id = identified_design_model(cm, test::kOutputs, p, 1e-3, 0.005);
  EXPECT_EQ(an.Dr.size(), 0);
  // a rail (white noise through two first-order 30 Hz filters) and its rate
  const Eigen::MatrixXd R = test::filtered_rail(6000, 1e-3, 7);
  const NoiseModel quiet;  // the same noise draws in every loop (seed 5)
  LqgController on_an(an, p, LqrWeights{}, quiet, false, "lqg");
  LqgController on_an_again(an, p, LqrWeights{}, quiet, false, "lqg");
  const double c_an = controller_training_cost(an, p.u_max, on_an, quiet, R, 5, 1.0);
  const double c_id = controller_training_cost(id, p.u_max, on_an_again, quiet, R, 5, 1.0);
  ASSERT_TRUE(std::isfinite(c_an));
  EXPECT_NEAR(c_id, c_an, 0.01 * c_an);  // measured 0.7 %: the rail's rate held, or its position

  DesignModel without = id;
  without.Dr.resize(0, 0);
  without.Dpr.resize(0, 0);
  LqgController third(an, p, LqrWeights{}, quiet, false, "lqg");
  const double c_without = controller_training_cost(without, p.u_max, third, quiet, R, 5, 1.0);
  EXPECT_GT(std::abs(c_without - c_an), 5 * std::abs(c_id - c_an));  // measured 9.4 % low
}

// LQG designed on the car itself in an identified model's coordinates, in the
// loop around the car (typical densities): the filter that takes the rail the
// sensors see directly as correlated process and sensor noise
// (--observer-rail feedthrough, the default) comes closer to the LQG designed on
// the analytic car than the filter that takes the rail as process noise alone
// (--observer-rail white, the earlier releases'). What is
// left is the coordinates' own cost: the white rail each filter assumes is not
// the same noise in both (measured 2.8 % and 4.3 % above the analytic LQG)
TEST(DesignBasis, TheFilterThatTakesTheRailsFeedthroughComesCloserToTheAnalyticLqg) {
  const CarParameters p = test::table2();
  const DesignModel an = analytic_design_model(p, 1e-3, 0.005);
  const DesignModel id =
      identified_design_model(test::analytic_in_identified_coordinates(p), test::kOutputs, p, 1e-3, 0.005);
  ASSERT_GT(id.Dr.norm(), 0);
  const Eigen::MatrixXd R = test::filtered_rail(6000, 1e-3, 7);
  NoiseModel typical;
  static_cast<SensorDensities&>(typical) = sensor_set("typical").density;
  NoiseModel correlated = typical;
  correlated.rail_feedthrough = true;
  LqgController an_lqg(an, p, LqrWeights{}, typical, false, "lqg");
  LqgController id_lqg(id, p, LqrWeights{}, typical, false, "lqg");
  LqgController id_correlated(id, p, LqrWeights{}, correlated, false, "lqg");
  const double k_an = controller_training_cost(an, p.u_max, an_lqg, typical, R, 5, 1.0);
  const double k_id = controller_training_cost(an, p.u_max, id_lqg, typical, R, 5, 1.0);
  const double k_correlated = controller_training_cost(an, p.u_max, id_correlated, typical, R, 5, 1.0);
  ASSERT_TRUE(std::isfinite(k_an));
  EXPECT_LT(k_correlated - k_an, 0.75 * (k_id - k_an));
  EXPECT_GT(k_correlated, k_an);  // the coordinates' own cost
  EXPECT_LT(k_correlated, 1.04 * k_an);
  // on the analytic car, which has no rail feedthrough, the two filters are one
  LqgController an_correlated(an, p, LqrWeights{}, correlated, false, "lqg");
  EXPECT_EQ(controller_training_cost(an, p.u_max, an_correlated, typical, R, 5, 1.0), k_an);
}

// IM-SMC's observer likewise: designed on the car itself in an identified
// model's coordinates (where its sensors see x_r directly), in the loop around
// the car with the typical densities, the filter that takes that feedthrough
// as the cross covariance of the rail's process and sensor noise leaves less
// acceleration than the filter that takes the rail as process noise alone
// (9.4 % less)
TEST(DesignBasis, ImSmcsObserverThatTakesTheRailsFeedthroughLeavesLessAcceleration) {
  const CarParameters p = test::table2();
  const DesignModel an = analytic_design_model(p, 1e-3, 0.005);
  const DiscreteStateSpace id = zoh_sampled(test::analytic_in_identified_coordinates(p), 1e-3);
  ASSERT_GT(id.D.rightCols(4).norm(), 0);
  const Eigen::MatrixXd R = test::filtered_rail(6000, 1e-3, 7);
  NoiseModel white;
  static_cast<SensorDensities&>(white) = sensor_set("typical").density;
  NoiseModel correlated = white;
  correlated.rail_feedthrough = true;
  ImSmcOptions opt;
  opt.block_mean_outputs = false;  // point samples
  ImSmcController c_white(id, test::kOutputs, p, 1e-3, 0.005, white, opt);
  ImSmcController c_correlated(id, test::kOutputs, p, 1e-3, 0.005, correlated, opt);
  const double k_white = controller_training_cost(an, p.u_max, c_white, white, R, 5, 1.0);
  const double k_correlated = controller_training_cost(an, p.u_max, c_correlated, white, R, 5, 1.0);
  ASSERT_TRUE(std::isfinite(k_white) && k_white > 0);
  EXPECT_LT(k_correlated, 0.95 * k_white);  // measured 0.906
}

}  // namespace
}  // namespace elevsim
