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

LagModel discretize_with_lag(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bu, const Eigen::MatrixXd& Br,
                             const Eigen::MatrixXd& C, const Eigen::MatrixXd& Du, double dt, double lag_s) {
  const int n = static_cast<int>(Ac.rows()), m = static_cast<int>(Bu.cols()), nr = static_cast<int>(Br.cols());
  const int nl = lag_s > 0 ? m : 0;
  // [x; f]' = [Ac Bu; 0 -I/tau] [x; f] + [0; I/tau] u + [Br; 0] r   (lag_s > 0)
  // x' = Ac x + Bu u + Br r                                           (no lag)
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + nl, n + nl), B = Eigen::MatrixXd::Zero(n + nl, m + nr);
  A.topLeftCorner(n, n) = Ac;
  if (nl) {
    A.topRightCorner(n, m) = Bu;
    A.bottomRightCorner(m, m) = -Eigen::MatrixXd::Identity(m, m) / lag_s;
    B.bottomLeftCorner(m, m) = Eigen::MatrixXd::Identity(m, m) / lag_s;
  } else {
    B.topLeftCorner(n, m) = Bu;
  }
  B.topRightCorner(n, nr) = Br;
  const ZohSystem z = discretize_zoh(A, B, dt);
  LagModel out;
  out.A = z.Ad;
  out.Bu = z.Bd.leftCols(m);
  out.Br = z.Bd.rightCols(nr);
  out.C.resize(C.rows(), n + nl);
  out.C.leftCols(n) = C;
  if (nl) out.C.rightCols(m) = Du;  // the outputs see the applied force f, a state
  out.Du = nl ? Eigen::MatrixXd::Zero(C.rows(), m) : Du;
  return out;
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
  // the lag appended in continuous time, then the whole held over a period
  const LagModel y = discretize_with_lag(ss.A, ss.B_u, ss.B_rail, Cy, Dy, dt, lag_s);
  const LagModel perf = discretize_with_lag(ss.A, ss.B_u, ss.B_rail, Cp, Dp, dt, lag_s);
  dm.A = y.A;
  dm.Bu = y.Bu;
  dm.Br = y.Br;
  dm.C = y.C;
  dm.Du = y.Du;
  dm.Cp = perf.C;
  dm.Dp = perf.Du;
  return dm;
}

}  // namespace elevsim
