// The installation's identification reads the car through its sensors: each
// sensor's low-pass undone (FirstOrderLowPassInverse), and theta and x_c''
// derived as rows of the identified model from the rate gyro and the body-fixed
// accelerometer (controllers/identification/sensor_outputs.h). Checked against
// the analytic car in coordinates of its own, where the answer is known.
#include "controllers/identification/sensor_outputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/instrumentation.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/discretization.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

TEST(FirstOrderLowPassInverse, UndoesTheLowPassSampleBySample) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double corner : {5.0, 50.0, 100.0, 300.0, 1000.0, 10000.0}) {
    FirstOrderLowPass f(corner, 1e-3);
    FirstOrderLowPassInverse inv(f);
    double worst = 0;
    for (int k = 0; k < 20000; ++k) {
      const double x = n(rng);
      worst = std::max(worst, std::abs(inv.step(f.step(x)) - x));
    }
    EXPECT_LT(worst, 1e-9) << corner << " Hz";
  }
  // none: the identity
  FirstOrderLowPassInverse none{FirstOrderLowPass(0, 1e-3)};
  EXPECT_EQ(none.step(0.25), 0.25);
}

// the analytic car, forces in, in coordinates z = T x of no physical meaning,
// with the rows the installation records: a_com_sensor = x_c'' - g theta,
// theta_ddot, theta_dot; at 2 ms (zero-order hold)
struct SensorModel {
  DiscreteStateSpace model;
  Eigen::MatrixXd T;
  StateSpace an;
};

SensorModel sensor_model(const CarParameters& p) {
  SensorModel s;
  s.an = make_state_space(p, {Output::CarAcceleration, Output::Tilt, Output::TiltAcceleration, Output::TiltRate});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  s.T = Eigen::MatrixXd::Identity(kStates, kStates);
  for (int i = 0; i < kStates; ++i)
    for (int j = 0; j < kStates; ++j) s.T(i, j) += 0.3 * u(rng);
  const Eigen::MatrixXd Ti = s.T.inverse();
  const Eigen::MatrixXd A = s.T * s.an.A * Ti, B = s.T * s.an.B_u, C = s.an.C * Ti;
  const ZohSystem z = discretize_zoh(A, B, 0.002);
  s.model.A = z.Ad;
  s.model.B = z.Bd;
  s.model.dt = 0.002;
  s.model.C.resize(3, kStates);
  s.model.D = Eigen::MatrixXd::Zero(3, kForceInputs);
  s.model.C.row(0) = C.row(0) - kGravity * C.row(1);
  s.model.D.row(0) = s.an.D_u.row(0);  // the tilt has no feedthrough
  s.model.C.row(1) = C.row(2);
  s.model.D.row(1) = s.an.D_u.row(2);
  s.model.C.row(2) = C.row(3);
  return s;
}

TEST(CarOutputsFromSensors, TheGyroAndTheAccelerometerGiveTheCarsTiltAndAcceleration) {
  const CarParameters p = test::table2();
  const SensorModel s = sensor_model(p);
  const CarOutputs co = car_outputs_from_sensors(s.model, {"a_com_sensor", "theta_ddot", "theta_dot"}, kGravity);
  ASSERT_EQ(co.outputs, (std::vector<std::string>{"theta", "a_com", "theta_ddot"}));
  const Eigen::MatrixXd Ti = s.T.inverse();
  const Eigen::RowVectorXd theta = s.an.C.row(1) * Ti, acc = s.an.C.row(0) * Ti;
  // theta = C_td Ac^-1 z: the analytic tilt in these coordinates (its norm is
  // about 1e-3 of the others': compared on its own scale)
  EXPECT_LT((co.model.C.row(0) - theta).norm(), 1e-8 * theta.norm());
  EXPECT_EQ(co.model.D.row(0).norm(), 0.0);
  // x_c'' = a_com_sensor + g theta, its feedthrough the accelerometer's
  EXPECT_LT((co.model.C.row(1) - acc).norm(), 1e-8 * acc.norm());
  EXPECT_LT((co.model.D.row(1) - s.an.D_u.row(0)).norm(), 1e-12 * s.an.D_u.row(0).norm());
  // the rows the car has are kept, the states and inputs too
  EXPECT_EQ(co.model.C.row(2), s.model.C.row(1));
  EXPECT_EQ(co.model.A, s.model.A);
  EXPECT_EQ(co.model.B, s.model.B);
  // a true rate: the derived tilt has no part that jumps with u
  EXPECT_LT(co.tilt_direct_residual, 1e-8);
}

TEST(CarOutputsFromSensors, AGyroRowThatIsNoRateShowsInTheResidualAndMissingSensorsAreNamed) {
  SensorModel s = sensor_model(test::table2());
  // a gyro row with a part of the acceleration in it: no tilt has it as its rate
  s.model.C.row(2) += 1e-3 * s.model.C.row(1);
  const CarOutputs co = car_outputs_from_sensors(s.model, {"a_com_sensor", "theta_ddot", "theta_dot"}, kGravity);
  EXPECT_GT(co.tilt_direct_residual, 1e-3);
  try {
    car_outputs_from_sensors(s.model, {"a_com_sensor", "theta_ddot", "theta"}, kGravity);
    FAIL() << "took a model without the gyro";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("theta_dot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace elevsim
