// Commissioning's fit of the drawing to the identified actuator path
// (controllers/identification/datasheet_fit.h): the analytic car of a car
// built off its drawing, in coordinates of its own, plays the identified
// model; the fit must find the built car's numbers from the drawing, and the
// model it completes must carry that car's rail path, not the drawing's.
#include "controllers/identification/datasheet_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

constexpr double kDt = 0.002;  // IM-SMC's identification sample time (s)
const std::vector<Output> kWithXc = {Output::CarDisplacement, Output::Tilt, Output::CarAcceleration,
                                     Output::TiltAcceleration};
const std::vector<std::string> kMeasured = {"theta", "a_com", "theta_ddot"};

// the car's model with the rail as x_r alone (inputs u, x_r; outputs kWithXc), discrete
DiscreteStateSpace full_model(const CarParameters& p) { return test::analytic_taking_x_r(p, kWithXc, kDt); }

// what an installation identifies of that car: u -> theta, a_com, theta_ddot, in coordinates of its own
DiscreteStateSpace identified_of(const CarParameters& p, uint64_t seed) {
  const DiscreteStateSpace m = full_model(p);
  return test::in_random_coordinates({m.A, m.B.leftCols(4), m.C.bottomRows(3), m.D.bottomRows(3).leftCols(4), kDt},
                                     seed);
}

// the largest error of the x_r -> (x_c, theta, a_com, theta_ddot) Markov parameters over 2 s, relative to the truth's
double rail_path_error(const DiscreteStateSpace& got, const DiscreteStateSpace& truth) {
  const int count = static_cast<int>(2.0 / kDt);
  const auto hg = got.markov(count), hw = truth.markov(count);
  double err = 0, size = 0;
  for (int k = 0; k < count; ++k) {
    err = std::max(err, (hg[k].rightCols(4) - hw[k].rightCols(4)).norm());
    size = std::max(size, hw[k].rightCols(4).norm());
  }
  return err / size;
}

const std::array<double, kFittedParameters> kBuilt = {1.12, 0.9, 1.1, 0.85, 1.2, 0.8};  // mass .. c2

TEST(DatasheetFit, FindsTheBuiltCarFromItsDrawingAndCompletesItsRailPath) {
  const CarParameters drawing = test::table2();
  const CarParameters built = scaled_car(drawing, kBuilt);
  const DiscreteStateSpace id = identified_of(built, 3);
  const DatasheetFit fit = fit_datasheet(id, kMeasured, drawing);
  EXPECT_GT(fit.residual_datasheet, 1e-2);  // the drawing does not map onto the built car
  EXPECT_LT(fit.residual_fitted, 0.02 * fit.residual_datasheet);
  // the body's numbers, which set the car's response to the force, to a fraction of a per cent
  EXPECT_NEAR(fit.factor[0], kBuilt[0], 0.005 * kBuilt[0]) << "mass";
  EXPECT_NEAR(fit.factor[1], kBuilt[1], 0.005 * kBuilt[1]) << "inertia";
  for (int j = 2; j < kFittedParameters; ++j)
    EXPECT_NEAR(fit.factor[j], kBuilt[j], 0.05 * kBuilt[j]) << kFittedParameterKeys[j];
  EXPECT_DOUBLE_EQ(fit.fitted.m_c, drawing.m_c * fit.factor[0]);
  EXPECT_DOUBLE_EQ(fit.fitted.k2[3], drawing.k2[3] * fit.factor[3]);
  EXPECT_EQ(fit.fitted.h, drawing.h);  // the geometry stays the drawing's
  // the rail path the completion gives with the fit is the built car's; the drawing's is not
  const DiscreteStateSpace truth = full_model(built);
  const double with_fit = rail_path_error(complete_for_im_smc(id, kMeasured, fit.fitted).model, truth);
  const double with_drawing = rail_path_error(complete_for_im_smc(id, kMeasured, drawing).model, truth);
  EXPECT_LT(with_fit, 0.1 * with_drawing) << with_fit << " against " << with_drawing;
  EXPECT_LT(with_fit, 0.01);
}

TEST(DatasheetFit, LeavesACarBuiltToItsDrawingAsItIs) {
  const CarParameters drawing = test::table2();
  const DatasheetFit fit = fit_datasheet(identified_of(drawing, 5), kMeasured, drawing);
  EXPECT_LT(fit.residual_datasheet, 1e-6);
  for (int j = 0; j < kFittedParameters; ++j) EXPECT_NEAR(fit.factor[j], 1.0, 1e-3) << kFittedParameterKeys[j];
  EXPECT_LE(fit.residual_fitted, fit.residual_datasheet);
}

}  // namespace
}  // namespace elevsim
