// The state-space realisation of a lifted (Eq. 15) model, which IM-SMC takes
// with --smc-model eq15: on the exact lifted model of a known state-space
// model, it must give back that model's impulse response.
#include "controllers/identification/lifted_realisation.h"

#include <gtest/gtest.h>

#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

TEST(LiftedRealisation, ExactLiftedModelOfTheCarGivesBackItsMarkovParameters) {
  // the analytic car (forces and rail in, x_c, theta, a_com, theta_ddot and the
  // gaps out; order 12) at 2 ms, lifted exactly at p = 2 (Eqs. 6-9): realised at
  // order 12 its Markov parameters over 1 s are the car's within 1e-6 of their
  // largest (the SVD of exact data; a wrong shift or scale is off by order 1)
  const DiscreteStateSpace car = test::analytic_as_identified(test::table2(), 0.002);
  const HankelToeplitzModel lifted = HankelToeplitzModel::from_state_space(car, 2);
  Eigen::VectorXd sf(8), sy(8);
  sf << 100, 100, 100, 100, 1e-4, 1e-4, 1e-4, 1e-4;  // N, m
  sy << 1e-5, 1e-5, 0.05, 0.05, 1e-5, 1e-5, 1e-5, 1e-5;
  LiftedRealisationOptions o;
  o.hankel_blocks = 100;  // 0.4 s of impulse response
  const LiftedRealisation r = realise_lifted(lifted, 0.002, sf, sy, o);
  EXPECT_EQ(r.reflected_poles, 0);
  ASSERT_EQ(r.model.A.rows(), 12);
  const auto hg = r.model.markov(500), hw = car.markov(500);
  for (int j = 0; j < 8; ++j)
    for (int o = 0; o < 8; ++o) {
      double err = 0, size = 0;
      for (int k = 0; k < 500; ++k) {
        err = std::max(err, std::abs(hg[k](o, j) - hw[k](o, j)));
        size = std::max(size, std::abs(hw[k](o, j)));
      }
      if (size > 0) EXPECT_LT(err / size, 1e-6) << "input " << j << " -> output " << o;
    }
  // the 13th singular value is zero to rounding: the order is 12
  EXPECT_LT(r.singular_values(12), 1e-9 * r.singular_values(0));
}

}  // namespace
}  // namespace elevsim
