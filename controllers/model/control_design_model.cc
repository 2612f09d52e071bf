#include "controllers/model/control_design_model.h"

#include <cmath>
#include <stdexcept>

#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"

namespace elevsim {

namespace {

// dm's matrices from the continuous model (A, Bu, Br) with the measured (Cy, Dy)
// and performance (Cp, Dp) outputs: the lag appended, then held over dm.dt
void set_discretized(DesignModel& dm, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Bu, const Eigen::MatrixXd& Br,
                     const Eigen::MatrixXd& Cy, const Eigen::MatrixXd& Dy, const Eigen::MatrixXd& Cp,
                     const Eigen::MatrixXd& Dp) {
  const LagModel y = discretize_with_lag(A, Bu, Br, Cy, Dy, dm.dt, dm.lag_s);
  const LagModel perf = discretize_with_lag(A, Bu, Br, Cp, Dp, dm.dt, dm.lag_s);
  dm.A = y.A;
  dm.Bu = y.Bu;
  dm.Br = y.Br;
  dm.C = y.C;
  dm.Du = y.Du;
  dm.Cp = perf.C;
  dm.Dp = perf.Du;
}

}  // namespace

Eigen::VectorXd sample_noise_sd(const SensorDensities& d, double dt) {
  Eigen::VectorXd v(kSensors);
  v << d.accel, d.accel, d.tilt, d.rate, d.gap, d.gap, d.gap, d.gap;
  return v * std::sqrt(0.5 / dt);
}

const std::vector<std::string>& sensor_names() {
  static const std::vector<std::string> n = {"a_com", "a_floor", "theta", "theta_dot", "gap1", "gap2", "gap3", "gap4"};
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
  const StateSpace ss =
      make_state_space(p, {O::CarAcceleration, O::FloorAcceleration, O::Tilt, O::TiltRate, O::Shoe1, O::Shoe2, O::Shoe3,
                           O::Shoe4, O::CarVelocity, O::CarDisplacement, O::TiltAcceleration});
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
  set_discretized(dm, ss.A, ss.B_u, ss.B_rail, Cy, Dy, Cp, Dp);
  return dm;
}

const char* design_basis_name(DesignBasis b) { return b == DesignBasis::Analytic ? "analytic" : "identified"; }

DesignModel identified_design_model(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                                    const CarParameters& p, double dt, double lag_s) {
  const auto row = [&](const std::string& name) {
    for (size_t i = 0; i < outputs.size(); ++i)
      if (outputs[i] == name) return static_cast<int>(i);
    throw std::invalid_argument("the identified model has no output " + name +
                                " (a design model needs x_c, theta, a_com, theta_ddot and gap1..gap4)");
  };
  const int ix = row("x_c"), it = row("theta"), ia = row("a_com"), itt = row("theta_ddot");
  const int n = static_cast<int>(cm.Ac.rows());
  if (cm.Bc.cols() != kForceInputs + kShoes)
    throw std::invalid_argument("the identified model needs the inputs u1..u4, xr1..xr4");
  const Eigen::MatrixXd Bu = cm.Bc.leftCols(kForceInputs);
  Eigen::MatrixXd Br = Eigen::MatrixXd::Zero(n, kRailInputs);
  Br.leftCols(kShoes) = cm.Bc.rightCols(kShoes);
  const Eigen::MatrixXd Du = cm.D.leftCols(kForceInputs), Dx = cm.D.rightCols(kShoes);
  // a derivative row: d/dt (c x + d u + d_x x_r) = c (Ac x + Bu u + Br x_r) + d_x v_r
  // for an output without force feedthrough
  const auto rate = [&](int r, Eigen::RowVectorXd& c, Eigen::RowVectorXd& d, Eigen::RowVectorXd& dr) {
    c = cm.C.row(r) * cm.Ac;
    d = cm.C.row(r) * Bu;
    dr.resize(kRailInputs);
    dr << cm.C.row(r) * Br.leftCols(kShoes), Dx.row(r);
  };
  // a row's rail feedthrough: x_r as identified, none from v_r
  const auto rail = [&](const Eigen::RowVectorXd& dx) {
    Eigen::RowVectorXd dr = Eigen::RowVectorXd::Zero(kRailInputs);
    dr.head(kShoes) = dx;
    return dr;
  };
  Eigen::MatrixXd Cy(kSensors, n), Dy(kSensors, kForceInputs), Dyr(kSensors, kRailInputs);
  Cy.row(0) = cm.C.row(ia) - kGravity * cm.C.row(it);
  Dy.row(0) = Du.row(ia);
  Dyr.row(0) = rail(Dx.row(ia) - kGravity * Dx.row(it));
  Cy.row(1) = cm.C.row(ia) + p.floor_height * cm.C.row(itt) - kGravity * cm.C.row(it);
  Dy.row(1) = Du.row(ia) + p.floor_height * Du.row(itt);
  Dyr.row(1) = rail(Dx.row(ia) + p.floor_height * Dx.row(itt) - kGravity * Dx.row(it));
  Cy.row(2) = cm.C.row(it);
  Dy.row(2).setZero();
  Dyr.row(2) = rail(Dx.row(it));
  Eigen::RowVectorXd c, d, dr;
  rate(it, c, d, dr);
  Cy.row(3) = c;
  Dy.row(3) = d;
  Dyr.row(3) = dr;
  for (int i = 0; i < kShoes; ++i) {
    const int ig = row("gap" + std::to_string(i + 1));
    Cy.row(4 + i) = cm.C.row(ig);
    Dy.row(4 + i).setZero();
    Dyr.row(4 + i) = rail(Dx.row(ig));
  }
  Eigen::MatrixXd Cp(kPerformance, n), Dp(kPerformance, kForceInputs), Dpr(kPerformance, kRailInputs);
  // performance row k: the identified output r itself (its force feedthrough
  // with `force`), or its rate
  const auto output = [&](int k, int r, bool force) {
    Cp.row(k) = cm.C.row(r);
    Dp.row(k) = force ? Eigen::RowVectorXd(Du.row(r)) : Eigen::RowVectorXd::Zero(kForceInputs);
    Dpr.row(k) = rail(Dx.row(r));
  };
  const auto output_rate = [&](int k, int r) {
    rate(r, c, d, dr);
    Cp.row(k) = c;
    Dp.row(k) = d;
    Dpr.row(k) = dr;
  };
  output(0, ia, true);   // x_c''
  output_rate(1, ix);    // x_c'
  output(2, ix, false);  // x_c
  output(3, itt, true);  // theta''
  output_rate(4, it);    // theta'
  output(5, it, false);  // theta

  DesignModel dm;
  dm.dt = dt;
  dm.lag_s = lag_s;
  dm.plant_states = n;
  dm.analytic_states = false;
  set_discretized(dm, cm.Ac, Bu, Br, Cy, Dy, Cp, Dp);
  dm.Dr = Dyr;  // the rail is not lagged: its feedthrough is the same at every sample
  dm.Dpr = Dpr;
  return dm;
}

}  // namespace elevsim
