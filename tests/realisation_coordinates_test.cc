// compare_realisations: a model in other state coordinates is the same model
// (T found, nothing differs), and an error put into one entry shows in that
// entry's figure alone.
#include "controllers/identification/realisation_coordinates.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/model/car_state_space.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

using O = Output;

struct Car {
  Eigen::MatrixXd A, B, C;  // B: the forces u1..u4
};

Car table2_car() {
  const StateSpace s =
      make_state_space(test::table2(), {O::CarDisplacement, O::Tilt, O::Shoe1, O::Shoe2, O::Shoe3, O::Shoe4});
  return {s.A, s.B_u, s.C};
}

// x = S^-1 x_ref: the same car in coordinates S mixes (a fixed, well-conditioned S)
Car in_other_coordinates(const Car& c, const Eigen::MatrixXd& S) {
  const Eigen::MatrixXd Si = S.inverse();
  return {Si * c.A * S, Si * c.B, c.C * S};
}

Eigen::MatrixXd mixing(int n) {
  Eigen::MatrixXd S(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) S(i, j) = (i == j ? 2.0 : 0.0) + 0.3 * std::sin(1.0 + 3 * i + 7 * j);
  return S;
}

TEST(RealisationComparison, TheCarInOtherCoordinatesIsFoundToBeTheSameCar) {
  const Car car = table2_car();
  const Eigen::MatrixXd S = mixing(12);
  const Car other = in_other_coordinates(car, S);
  const RealisationComparison r = compare_realisations(car.A, car.B, car.C, other.A, other.B, other.C, 2 * M_PI * 20);
  // x_ref = S x_other: T is S
  EXPECT_LT((r.T - S).norm() / S.norm(), 1e-8);
  EXPECT_LT(r.observability_fit, 1e-10);
  EXPECT_LT(r.dynamics, 1e-8);
  EXPECT_LT(r.outputs, 1e-8);
  ASSERT_EQ(r.input_columns.size(), 4);
  EXPECT_LT(r.input_columns.maxCoeff(), 1e-8);
}

TEST(RealisationComparison, AnErrorInOneForceColumnShowsInThatColumnAlone) {
  const Car car = table2_car();
  Car other = in_other_coordinates(car, mixing(12));
  // 5 % more of force 3 on every state it reaches, in the other coordinates
  other.B.col(2) *= 1.05;
  const RealisationComparison r = compare_realisations(car.A, car.B, car.C, other.A, other.B, other.C, 2 * M_PI * 20);
  EXPECT_NEAR(r.input_columns(2), 0.05, 1e-8);
  for (int j : {0, 1, 3}) EXPECT_LT(r.input_columns(j), 1e-8);
  EXPECT_LT(r.dynamics, 1e-8);  // A and C are untouched: T is still found from them
  EXPECT_LT(r.outputs, 1e-8);
}

TEST(RealisationComparison, OutputsThatMissAStateOrSizesThatDifferAreRefused) {
  const Car car = table2_car();
  // the other model's outputs see none of its states: no T maps it onto the car
  EXPECT_THROW(compare_realisations(car.A, car.B, car.C, car.A, car.B, Eigen::MatrixXd::Zero(6, 12), 1.0),
               std::invalid_argument);
  EXPECT_THROW(compare_realisations(car.A, car.B, car.C, car.A, car.B.leftCols(3), car.C, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
