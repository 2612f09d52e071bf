#include "controllers/control_design_model.h"

#include <cmath>

#include "controllers/car_state_space.h"
#include "controllers/discretization.h"

namespace elevsim {

const std::vector<std::string>& sensor_names() {
  static const std::vector<std::string> n = {"a_com", "a_floor", "theta", "theta_dot",
                                             "gap1",  "gap2",    "gap3",  "gap4"};
  return n;
}

void append_discrete_lag(Eigen::MatrixXd& A, Eigen::MatrixXd& Bu, Eigen::MatrixXd& Br, Eigen::MatrixXd& C,
                         Eigen::MatrixXd& Du, double dt, double lag_s) {
  if (lag_s <= 0) return;
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(Bu.cols());
  const double a = std::exp(-dt / lag_s);
  Eigen::MatrixXd A2 = Eigen::MatrixXd::Zero(n + m, n + m);
  A2.topLeftCorner(n, n) = A;
  A2.topRightCorner(n, m) = Bu;  // the plant is driven by the applied force f(k)
  A2.bottomRightCorner(m, m) = a * Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd Bu2 = Eigen::MatrixXd::Zero(n + m, m);
  Bu2.bottomRows(m) = (1 - a) * Eigen::MatrixXd::Identity(m, m);
  Eigen::MatrixXd Br2 = Eigen::MatrixXd::Zero(n + m, Br.cols());
  Br2.topRows(n) = Br;
  Eigen::MatrixXd C2(C.rows(), n + m);
  C2 << C, Du;  // y sees f, not the command
  A = A2;
  Bu = Bu2;
  Br = Br2;
  C = C2;
  Du = Eigen::MatrixXd::Zero(C.rows(), m);
}

DesignModel analytic_design_model(const CarParameters& p, double dt, double lag_s) {
  using O = Output;
  // sensors and performance outputs from the analytic model's outputs
  const StateSpace ss = make_state_space(p, {O::CarAcceleration, O::FloorAcceleration, O::Tilt, O::TiltRate, O::Shoe1,
                                             O::Shoe2, O::Shoe3, O::Shoe4, O::CarVelocity, O::CarDisplacement,
                                             O::TiltAcceleration});
  const Eigen::MatrixXd& C = ss.C;
  Eigen::MatrixXd Cy(kSensors, kStates), Dy(kSensors, kForceInputs), Dyr(kSensors, kRailInputs);
  for (int r = 0; r < 4; ++r) {
    Cy.row(r) = C.row(r);
    Dy.row(r) = ss.D_u.row(r);
    Dyr.row(r) = ss.D_rail.row(r);
  }
  // body-fixed accelerometers tilt with the car: they read x'' - g theta
  Cy.row(0) -= kGravity * C.row(2);
  Cy.row(1) -= kGravity * C.row(2);
  for (int i = 0; i < 4; ++i) {  // gap_i = x_i - x_c - h_i theta
    Cy.row(4 + i) = C.row(4 + i) - C.row(9) - p.h[i] * C.row(2);
    Dy.row(4 + i).setZero();
    Dyr.row(4 + i).setZero();
  }
  if (Dyr.norm() > 1e-9 * (1 + C.norm()))  // the rail acts on the rollers only
    throw std::logic_error("analytic_design_model: sensors with rail feedthrough");
  Eigen::MatrixXd Cp(kPerformance, kStates), Dp(kPerformance, kForceInputs);
  const int prow[kPerformance] = {0, 8, 9, 10, 3, 2};  // a_com, v_c, x_c, theta'', theta', theta
  for (int r = 0; r < kPerformance; ++r) {
    Cp.row(r) = C.row(prow[r]);
    Dp.row(r) = ss.D_u.row(prow[r]);
  }

  DesignModel dm;
  dm.dt = dt;
  dm.lag_s = lag_s;
  // discretise [A | B_u B_rail] with inputs held over a period
  Eigen::MatrixXd B(kStates, kForceInputs + kRailInputs);
  B << ss.B_u, ss.B_rail;
  const ZohSystem z = discretize_zoh(ss.A, B, dt);
  dm.A = z.Ad;
  dm.Bu = z.Bd.leftCols(kForceInputs);
  dm.Br = z.Bd.rightCols(kRailInputs);
  dm.C = Cy;
  dm.Du = Dy;
  Eigen::MatrixXd Cp2 = Cp, Dp2 = Dp, A = dm.A, Bu = dm.Bu, Br = dm.Br;
  append_discrete_lag(dm.A, dm.Bu, dm.Br, dm.C, dm.Du, dt, lag_s);
  append_discrete_lag(A, Bu, Br, Cp2, Dp2, dt, lag_s);
  dm.Cp = Cp2;
  dm.Dp = Dp2;
  return dm;
}

}  // namespace elevsim
