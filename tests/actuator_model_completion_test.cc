// The model IM-SMC takes from a parked or moving experiment: x_c and the rail
// columns added to an identified actuator path. On the analytic car, seen in
// other state coordinates, both must come back as the analytic model's own.
#include "controllers/identification/actuator_model_completion.h"

#include <gtest/gtest.h>

#include <random>

#include "controllers/identification/model_resampling.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

constexpr double kDt = 0.002;  // IM-SMC's identification sample time (s)

// the analytic car with the rail input x_r alone (test::analytic_taking_x_r)
struct Analytic {
  DiscreteStateSpace u_path, full;  // inputs u; inputs [u, x_r]
};
Analytic analytic(const CarParameters& p, const std::vector<Output>& outputs) {
  Analytic a;
  a.full = test::analytic_taking_x_r(p, outputs, kDt);
  a.u_path = {a.full.A, a.full.B.leftCols(4), a.full.C, a.full.D.leftCols(4), kDt};
  return a;
}

DiscreteStateSpace transformed(const DiscreteStateSpace& m, uint64_t seed) {
  return test::in_random_coordinates(m, seed);
}

// the largest Markov-parameter error of `got` against `want` over 2 s, relative to the largest of `want`
double markov_error(const DiscreteStateSpace& got, const DiscreteStateSpace& want, int row_got, int row_want, int col0,
                    int cols) {
  const int count = static_cast<int>(2.0 / kDt);
  const auto hg = got.markov(count), hw = want.markov(count);
  double err = 0, size = 0;
  for (int k = 0; k < count; ++k) {
    err = std::max(err, (hg[k].block(row_got, col0, 1, cols) - hw[k].block(row_want, col0, 1, cols)).norm());
    size = std::max(size, hw[k].block(row_want, col0, 1, cols).norm());
  }
  return err / size;
}

const std::vector<Output> kWithXc = {Output::CarDisplacement, Output::Tilt, Output::CarAcceleration,
                                     Output::TiltAcceleration};
const std::vector<std::string> kMeasured = {"theta", "a_com", "theta_ddot"};

// every output of the completed model has the analytic car's Markov
// parameters, from the forces and from the rail, to 1e-6
void expect_markov_parameters_of(const Analytic& a, const CompletedModel& c) {
  for (int o = 0; o < 4; ++o) {
    EXPECT_LT(markov_error(c.model, a.full, o, o, 0, 4), 1e-6) << "u -> " << c.outputs[o];
    EXPECT_LT(markov_error(c.model, a.full, o, o, 4, 4), 1e-6) << "x_r -> " << c.outputs[o];
  }
}

TEST(ActuatorModelCompletion, AnalyticActuatorPathInOtherCoordinatesGivesTheAnalyticXcAndRailPath) {
  // the car's measured outputs (theta, a_com, theta_ddot) from u alone, all 12
  // states, in coordinates of their own: the completed model's x_c and its rail
  // columns must be the analytic model's. 1e-6: the matrix logarithm and the
  // least squares of T in double precision; a wrong structure (a rail entering
  // where u does, x_c as one integral) is off by order 1.
  const Analytic a = analytic(test::table2(), kWithXc);
  DiscreteStateSpace id = transformed(a.u_path, 7);
  id.C = id.C.bottomRows(3).eval();  // no x_c
  id.D = id.D.bottomRows(3).eval();
  for (const auto from :
       {ModelCompletionOptions::XcFrom::AnalyticStructure, ModelCompletionOptions::XcFrom::AccelerationIntegral}) {
    ModelCompletionOptions o;
    o.x_c_from = from;
    const CompletedModel c = complete_for_im_smc(id, kMeasured, test::table2(), o);
    ASSERT_EQ(c.outputs, (std::vector<std::string>{"x_c", "theta", "a_com", "theta_ddot"}));
    ASSERT_EQ(c.model.B.cols(), 8);
    EXPECT_LT(c.rail_map_residual, 1e-9);
    EXPECT_LT(c.x_c_direct_residual, 1e-6);
    expect_markov_parameters_of(a, c);
  }
}

TEST(ActuatorModelCompletion, BlockMeansGetTheirXcRowAndRailFeedthroughAsBlockMeans) {
  // the identification's inputs and outputs are block means of 1 ms samples
  // (model_resampling.h): the analytic car read so has rows C M and
  // feedthrough D + C S. Completed from its force path in such a model, x_c's
  // row and the rail's feedthrough must come in the same form, so the whole
  // model is the analytic car's block-mean model; taken in point form, they are
  // half a record step and the within-block response off.
  const StateSpace c = make_state_space(test::table2(), kWithXc);
  const Eigen::MatrixXd Gv = c.B_rail.rightCols(4);
  ContinuousModel point;
  point.Ac = c.A;
  point.Bc.resize(kStates, 8);
  point.Bc << c.B_u, c.A * Gv + c.B_rail.leftCols(4);
  point.C = c.C;
  point.D.resize(4, 8);
  point.D << c.D_u, c.C * Gv + c.D_rail.leftCols(4);
  const BlockMeanReading b = block_mean_reading(point, kDt, 1e-3);
  const ZohSystem z = discretize_zoh(point.Ac, point.Bc, kDt);
  const DiscreteStateSpace full{z.Ad, z.Bd, point.C * b.M, point.D + point.C * b.S, kDt};
  DiscreteStateSpace id = transformed({full.A, full.B.leftCols(4), full.C, full.D.leftCols(4), kDt}, 7);
  id.C = id.C.bottomRows(3).eval();
  id.D = id.D.bottomRows(3).eval();
  ModelCompletionOptions o;
  o.block_mean_subsample_s = 1e-3;
  const CompletedModel done = complete_for_im_smc(id, kMeasured, test::table2(), o);
  o.block_mean_subsample_s = 0;
  const CompletedModel as_points = complete_for_im_smc(id, kMeasured, test::table2(), o);
  for (int r = 0; r < 4; ++r) {
    EXPECT_LT(markov_error(done.model, full, r, r, 0, 4), 1e-6) << "u -> " << done.outputs[r];
    EXPECT_LT(markov_error(done.model, full, r, r, 4, 4), 1e-6) << "x_r -> " << done.outputs[r];
  }
  EXPECT_GT(markov_error(as_points.model, full, 0, 0, 0, 4), 1e-3);  // x_c's row half a record step off
  EXPECT_GT(markov_error(as_points.model, full, 2, 2, 4, 4), 1e-3);  // a_com's rail feedthrough
}

TEST(ActuatorModelCompletion, ObservablePartOfOrderEightGivesTheAnalyticRailPath) {
  // what the subspace step finds from body outputs: the observable part, order
  // 8 (two roller modes put no force on the car). T is then 8 x 12, exact.
  const Analytic a = analytic(test::table2(), kWithXc);
  DiscreteStateSpace body = a.u_path;
  body.C = body.C.bottomRows(3).eval();
  body.D = body.D.bottomRows(3).eval();
  const DiscreteStateSpace id = transformed(body.observable_part(), 11);
  ASSERT_EQ(id.A.rows(), 8);
  const CompletedModel c = complete_for_im_smc(id, kMeasured, test::table2());
  EXPECT_LT(c.rail_map_residual, 1e-9);
  expect_markov_parameters_of(a, c);
}

TEST(ActuatorModelCompletion, AnotherCarsStructureLeavesAResidual) {
  // T from the analytic structure of a car that is not the identified one
  // (twice the contact stiffness): the fit cannot be exact, and says so
  const Analytic a = analytic(test::table2(), kWithXc);
  DiscreteStateSpace id = a.u_path;
  id.C = id.C.bottomRows(3).eval();
  id.D = id.D.bottomRows(3).eval();
  CarParameters other = test::table2();
  other.k2.fill(2 * 6.71e4);
  EXPECT_GT(complete_for_im_smc(id, kMeasured, other).rail_map_residual, 1e-3);
}

TEST(ActuatorModelCompletion, RefusesAModelWithTheRailOrWithoutTheAcceleration) {
  const Analytic a = analytic(test::table2(), kWithXc);
  DiscreteStateSpace id = a.full;
  id.C = id.C.bottomRows(3).eval();
  id.D = id.D.bottomRows(3).eval();
  EXPECT_THROW(complete_for_im_smc(id, kMeasured, test::table2()), std::invalid_argument);  // 8 inputs
  DiscreteStateSpace u = a.u_path;
  EXPECT_THROW(complete_for_im_smc(u, {"x_c", "theta", "a_com", "theta_ddot"}, test::table2()),
               std::invalid_argument);  // x_c already there
  u.C = u.C.bottomRows(3).eval();
  u.D = u.D.bottomRows(3).eval();
  EXPECT_THROW(complete_for_im_smc(u, {"theta", "a_floor", "theta_ddot"}, test::table2()), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
