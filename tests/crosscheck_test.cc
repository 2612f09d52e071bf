#include "plugin/crosscheck.h"

#include <gtest/gtest.h>

#include <cmath>

#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "plugin/engine_linearization.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

class Crosscheck : public test::MujocoTestWithParam<const char*> {};

TEST_P(Crosscheck, EngineModesMatchTheAnalyticModelWithinHalfAPercent) {
  const EngineModel e = EngineModel::load("", {GetParam()});
  const auto a = analytic_modes(e), m = engine_modes(e);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(m.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m[i].frequency_hz / a[i].frequency_hz, 1.0, 0.005) << "mode " << i;
    EXPECT_NEAR(m[i].zeta / a[i].zeta, 1.0, 0.005) << "mode " << i;
  }
}

TEST_P(Crosscheck, CarAccelerationUnderTheSameRailAgreesWithinOnePercent) {
  const EngineModel e = EngineModel::load("", {GetParam()});
  RailContext c;
  c.duration_s = 6;
  c.h = e.parameters().h;
  const auto rail = make_rail("white+joints", c);
  CrosscheckOptions o;
  o.duration_s = 6;
  o.amplitude_scales = {1, 100, 400};
  const CrosscheckResult r = run_crosscheck(e, *rail, o);
  // 2.6e-4 light, 2.5e-4 heavy at the model's 1 ms step; a reference that read
  // the rail at the engine's samples alone would give 1.4e-3
  EXPECT_LT(r.acceleration_nrmse, 1e-3);
  // the linear model departs as the amplitude grows (small-angle approximation)
  EXPECT_GT(r.sweep[2].acceleration_nrmse, 10 * r.sweep[0].acceleration_nrmse);
  EXPECT_GT(r.sweep[2].theta_max_rad, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Loads, Crosscheck, ::testing::Values("light", "heavy"));

ENGINE_TEST(EngineLinearization, Rk4StepJacobianIsTheTaylorPolynomialOfTheAnalyticModelsExponential) {
  // the production integrator's one-step map against the analytic model: one
  // RK4 step of x' = F x is exactly the degree-4 Taylor polynomial of
  // expm(F h), to the finite difference's own error; and it is expm(F h) up to
  // RK4's truncation error (2.3e-6 of the norm at h = 1 ms)
  const EngineModel e = EngineModel::load("");
  const Eigen::MatrixXd J = step_jacobian_fd(e);
  const auto P = paper_state_order();
  const Eigen::MatrixXd F = P.transpose() * make_state_space(e.parameters()).A * P;  // [q; q'] ordering
  const double h = e.timestep();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(12, 12);
  Eigen::MatrixXd T4 = I, term = I;
  for (int k = 1; k <= 4; ++k) {
    term = term * F * h / k;
    T4 += term;
  }
  EXPECT_LT((J - T4).norm() / T4.norm(), 1e-7);
  const Eigen::MatrixXd Ad = discretize_zoh(F, Eigen::MatrixXd::Zero(12, 1), h).Ad;
  EXPECT_LT((J - Ad).norm() / Ad.norm(), 1e-5);
  EXPECT_GT((J - Ad).norm() / Ad.norm(), 10 * (J - T4).norm() / T4.norm());  // the step is RK4's, not exact
}

ENGINE_TEST(EngineLinearization, MjdTransitionFdIsExactUnderEulerButNotUnderRk4) {
  // why linearize_engine() switches to Euler: MuJoCo 2.2.2's mjd_transitionFD
  // equals a central difference of mj_step under Euler, but not under RK4
  const EngineModel euler = EngineModel::load(test::edited_car_model("integrator=\"RK4\"", "integrator=\"Euler\""));
  const EngineLinearization lin = linearize_engine(euler);
  const Eigen::MatrixXd J = step_jacobian_fd(euler);
  EXPECT_LT((lin.A - J).norm() / J.norm(), 1e-8);

  const EngineModel rk4 = EngineModel::load("");
  const Eigen::MatrixXd Jrk4 = step_jacobian_fd(rk4);
  DataPtr d = rk4.make_data();
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor A(12, 12);
  mjd_transitionFD(rk4.model(), d.get(), 1e-6, 1, A.data(), nullptr, nullptr, nullptr);
  EXPECT_GT((A - Jrk4).norm() / Jrk4.norm(), 1e-5);  // if this fails, MuJoCo fixed it: drop the switch
}

}  // namespace
}  // namespace elevsim
