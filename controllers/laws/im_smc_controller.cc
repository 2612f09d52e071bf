#include "controllers/laws/im_smc_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "controllers/estimators/load_correction.h"
#include "controllers/estimators/sensor_observer.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/laws/im_smc_parameters.h"
#include "controllers/laws/riccati.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

ImSmcController::ImSmcController(const DiscreteStateSpace& identified, const std::vector<std::string>& output_names,
                                 const CarParameters& p, double dt, double lag_s, const NoiseModel& noise,
                                 const ImSmcOptions& opt)
    : opt_(opt), dt_(dt), u_max_(p.u_max), floor_height_(p.floor_height) {
  if (identified.B.cols() != 8) throw std::invalid_argument("im-smc needs a model with the inputs u1..u4, xr1..xr4");
  const int ix = name_index(output_names, "x_c"), it = name_index(output_names, "theta");
  if (ix < 0 || it < 0) throw std::invalid_argument("im-smc needs a model with the outputs x_c and theta");
  validate_im_smc_options(opt);  // every parameter in its range (controllers/laws/im_smc_parameters.cc)

  // the identified model at the control period, with the actuator lag appended
  ContinuousModel cm = to_continuous(identified);
  if (opt.block_mean_outputs) cm = with_point_sampled_outputs(cm, identified.dt, opt.block_mean_subsample_s);
  // allocation T = G'(G G')^{-1}
  Eigen::Matrix<double, 2, 4> G;
  G << 1, 1, 1, 1, p.h[0], p.h[1], p.h[2], p.h[3];
  T_ = G.transpose() * (G * G.transpose()).inverse();

  tilt_reads_acceleration_ = noise.response.tilt_reads_lateral_acceleration;
  rail_feedthrough_ = noise.rail_feedthrough;
  if (tilt_reads_acceleration_ && name_index(output_names, "a_com") < 0)
    throw std::invalid_argument("im-smc: an inclinometer reads x_c'', and the identified model has no output a_com");
  measured_ = im_smc_measured_sensors(output_names, opt, noise, p.floor_height, dt);
  law_ = design(cm, output_names, lag_s, noise);
  if (opt.adapt) {
    // designs for the loads the car may carry, made now: the control tick only interpolates
    if (!opt.adapt_external) {
      CarBodyEstimatorOptions eo = opt.estimator;
      eo.memory_s = opt.adapt_memory_s;
      estimator_.emplace(p, opt.model_mass_kg, opt.model_inertia_kgm2, dt, eo);
    }
    for (double mass : adaptation_grid())
      for (double inertia : adaptation_grid())
        grid_.push_back(design(correct_for_load(cm, output_names, p.h, {mass, inertia}), output_names, lag_s, noise));
  }
  const int na = static_cast<int>(law_.Ao.rows());
  reads_previous_command_ = !law_.Euo.isZero();  // the sensors' low-pass states see the command of the tick before
  z_.setZero(na);
  zpost_.setZero(na);
  ym_.setZero(law_.Cm.rows());
  e_.setZero(law_.Cm.rows());
  u_.setZero(4);
  u_prev_.setZero(4);
}

std::vector<ImSmcController::MeasuredSensor> im_smc_measured_sensors(const std::vector<std::string>& output_names,
                                                                     const ImSmcOptions& opt, const NoiseModel& noise,
                                                                     double floor_height, double dt) {
  using Sensor = ImSmcController::Sensor;
  const int it = name_index(output_names, "theta"), ia = name_index(output_names, "a_com"),
            itt = name_index(output_names, "theta_ddot");
  const double k = std::sqrt(0.5 / dt);  // density -> std of one sample
  const SensorResponse& f = noise.response;
  const SensorBias& b = noise.bias;
  const double pair = std::sqrt(2.0) / std::abs(floor_height);  // the difference of two accelerometers, over h_floor
  std::vector<ImSmcController::MeasuredSensor> m;
  // the tilt sensor (an inclinometer reads theta - x_c''/g)
  m.push_back({Sensor::Tilt, -1, it, noise.tilt * k, f.tilt_hz, b.tilt_rad});
  // the body-fixed accelerometer at the centre of mass: x_c'' - g theta
  if (ia >= 0) m.push_back({Sensor::AccelCom, -1, ia, noise.accel * k, f.accel_hz, b.accel_mps2});
  // theta'' = (a_floor - a_com) / h_floor, the difference of two accelerometers
  // (their gravity readings cancel; both through the same low-pass)
  if (itt >= 0) m.push_back({Sensor::TiltAccel, -1, itt, noise.accel * k * pair, f.accel_hz, b.accel_mps2 * pair});
  if (opt.rate_gyro) m.push_back({Sensor::TiltRate, -1, -1, noise.rate * k, f.rate_hz, b.rate_radps});
  for (int i = 0; i < 4; ++i) {
    const int ig = name_index(output_names, "gap" + std::to_string(i + 1));
    if (ig >= 0) m.push_back({Sensor::Gap, i, ig, noise.gap * k, f.gap_hz, 0.0});
  }
  return m;
}

ImSmcLaw ImSmcController::design(const ContinuousModel& cm, const std::vector<std::string>& output_names, double lag_s,
                                 const NoiseModel& noise) const {
  const ImSmcOptions& opt = opt_;
  const double dt = dt_;
  const int n = static_cast<int>(cm.Ac.rows());
  const int ix = name_index(output_names, "x_c"), it = name_index(output_names, "theta");
  // the lag-free model at the control period, from the continuous form above
  const DiscreteStateSpace ss = zoh_sampled(cm, dt);
  const LagModel lm =
      discretize_with_lag(cm.Ac, cm.Bc.leftCols(4), cm.Bc.rightCols(4), cm.C, cm.D.leftCols(4), dt, lag_s);
  const Eigen::MatrixXd &A = lm.A, &Bu = lm.Bu, &Br = lm.Br, &C = lm.C, &Du = lm.Du;
  ImSmcLaw law;
  law.A = A;
  law.Bu = Bu;
  law.Br = Br;
  const int nz = static_cast<int>(A.rows());

  // sliding function s = Sigma z (Eqs. 17-18); velocities d/dt (C x) = C Ac x
  law.Sigma = Eigen::MatrixXd::Zero(2, nz);
  law.Sigma.row(0).head(n) = cm.C.row(ix) * cm.Ac + opt.lambda_x * cm.C.row(ix);
  law.Sigma.row(1).head(n) = opt.rho_m * (cm.C.row(it) * cm.Ac + opt.lambda_theta * cm.C.row(it));

  // predictions j = 1..N with v held: s(k+j) = Sigma A^j z + Sigma Gamma_j T v, Gamma_j = sum_{i<j} A^i B_u.
  // The equivalent control fits the whole predicted path to the reaching law in
  // least squares, with a small weight on v (a single N-step target leaves the
  // internal roller dynamics without damping):
  //   v = (Phi'Phi + mu I)^{-1} Phi' (S_des - Psi z)
  // The law predicts with the lag-free model (the lag, 5 ms against a reaching
  // time of 1/q, is left to robustness) unless opt.law_with_lag.
  const int N = opt.horizon;
  const int nl = opt.law_with_lag ? nz : n;
  const Eigen::MatrixXd Al = opt.law_with_lag ? A : ss.A;
  const Eigen::MatrixXd Bl = opt.law_with_lag ? Bu : Eigen::MatrixXd(ss.B.leftCols(4));
  const Eigen::MatrixXd Sl = law.Sigma.leftCols(nl);
  // the rail r, held over the horizon like v, for im-smc-map: Phi_r = Sigma Gamma_r,j
  const Eigen::MatrixXd Blr = opt.law_with_lag ? Br : Eigen::MatrixXd(ss.B.rightCols(4));
  Eigen::MatrixXd Psi = Eigen::MatrixXd::Zero(2 * N, nz), Phi(2 * N, 2), Phir(2 * N, 4);
  Eigen::MatrixXd Aj = Eigen::MatrixXd::Identity(nl, nl), Gamma = Eigen::MatrixXd::Zero(nl, 4),
                  Gammar = Eigen::MatrixXd::Zero(nl, 4);
  for (int j = 1; j <= N; ++j) {
    Gamma += Aj * Bl;
    Gammar += Aj * Blr;
    Aj = Al * Aj;
    Psi.block(2 * (j - 1), 0, 2, nl) = Sl * Aj;
    Phi.middleRows(2 * (j - 1), 2) = Sl * Gamma * T_;
    Phir.middleRows(2 * (j - 1), 2) = Sl * Gammar;
  }
  const Eigen::Matrix2d PtP = Phi.transpose() * Phi;
  const Eigen::Matrix2d reg = opt.mu * PtP.trace() / 2 * Eigen::Matrix2d::Identity();
  if (std::abs(PtP.determinant()) < 1e-12 * PtP.norm() * PtP.norm())
    throw std::runtime_error("im-smc: the identified model's force and moment do not reach the sliding function");
  const Eigen::MatrixXd Wls = (PtP + reg).inverse() * Phi.transpose();  // 2 x 2N
  // the reaching law's path for j = 1..N is a multiple of s: S_des = Rj s - Ej eta s/(|s|+delta)
  Eigen::MatrixXd Rj(2 * N, 2), Ej(2 * N, 2);
  for (int j = 1; j <= N; ++j) {
    Rj.middleRows(2 * (j - 1), 2) = std::max(0.0, 1 - opt.q * j * dt) * Eigen::Matrix2d::Identity();
    Ej.middleRows(2 * (j - 1), 2) = j * dt * Eigen::Matrix2d::Identity();
  }
  law.Gi = Wls * Rj;    // v from s (linear reaching part)
  law.Ge = Wls * Ej;    // v from the switching term eta s / (|s| + delta)
  law.Kz = Wls * Psi;   // v from z (the equivalent control)
  law.Kr = Wls * Phir;  // v from the mapped rail r (im-smc-map)

  // observer from the sensors the car carries (measured_, one row each), as the
  // host delivers them: the identified a_com is the kinematic x_c'', so the
  // body-fixed accelerometer is the row a_com - g theta, and an inclinometer
  // theta - a_com / g (controllers/sensor_chain.h)
  const int nm = static_cast<int>(measured_.size());
  const int ia = name_index(output_names, "a_com");
  // the rail's feedthrough into each row (noise.rail_feedthrough): an identified
  // model's outputs see x_r directly (D_x, its own coordinates fold the rail's
  // rate into the state), the gyro's row C_theta Br x_r + D_x,theta v_r
  const Eigen::MatrixXd Dx = cm.D.rightCols(4);
  Eigen::MatrixXd Cm(nm, nz), Dm(nm, 4), Dr = Eigen::MatrixXd::Zero(nm, 4);
  Eigen::VectorXd v(nm), rail_rate_var = Eigen::VectorXd::Zero(nm);
  std::vector<double> corner(nm), offset(nm);
  for (int r = 0; r < nm; ++r) {
    const MeasuredSensor& ms = measured_[r];
    const int row = ms.model_output;
    if (row >= 0) {
      Cm.row(r) = C.row(row);
      Dm.row(r) = Du.row(row);  // zero when the lag is modelled (y sees f, a state)
      Dr.row(r) = Dx.row(row);
    } else {
      // the rate gyro: theta' = d/dt (C_theta x + D_x,theta x_r) = C_theta (Ac x + Bu f + Br x_r) + D_x,theta v_r,
      // point samples; without noise.rail_feedthrough the rail's direct part is left to the filter's noise
      Cm.row(r).setZero();
      Cm.row(r).head(n) = cm.C.row(it) * cm.Ac;
      const Eigen::RowVectorXd through = cm.C.row(it) * cm.Bc.leftCols(4);
      if (nz > n) {  // the lag modelled: the applied force f is a state
        Cm.row(r).segment(n, 4) = through;
        Dm.row(r).setZero();
      } else {
        Dm.row(r) = through;
      }
      Dr.row(r) = cm.C.row(it) * cm.Bc.rightCols(4);
      // v_r, white and apart from x_r in the filter's model (as LQG's): sensor noise of this row
      rail_rate_var(r) = noise.rail_rate_rms_mps * noise.rail_rate_rms_mps * Dx.row(it).squaredNorm();
    }
    if (ms.sensor == Sensor::AccelCom) {
      Cm.row(r) -= kGravity * C.row(it);
      Dm.row(r) -= kGravity * Du.row(it);
      Dr.row(r) -= kGravity * Dx.row(it);
    } else if (ms.sensor == Sensor::Tilt && tilt_reads_acceleration_) {
      Cm.row(r) -= C.row(ia) / kGravity;
      Dm.row(r) -= Du.row(ia) / kGravity;
      Dr.row(r) -= Dx.row(ia) / kGravity;
    }
    v(r) = ms.noise_sd;
    corner[r] = ms.corner_hz;
    offset[r] = ms.offset_sd;
  }
  const SensorObserverModel om = with_sensor_offsets(
      with_sensor_lowpasses(A, Bu, Br, Cm, Dm, corner, dt, noise.rail_feedthrough ? Dr : Eigen::MatrixXd()), offset);
  law.Ao = om.A;
  law.Buo = om.Bu;
  law.Euo = om.Eu;
  law.Bro = om.Br;
  law.Cm = om.C;
  law.Dm = om.D;
  const int na = om.states();
  // process noise: the rail at the rollers (identified B_r), white at the control rate
  const double sx = noise.rail_rms_m;
  Eigen::MatrixXd W = sx * sx * om.Br * om.Br.transpose();
  // scale the filter's states by their open-loop spread under that noise (the
  // lag states by 1 N, the sensors' states by their rows' size), outputs by their noise
  Eigen::VectorXd tz0 = W.diagonal().head(nz).cwiseSqrt();
  const double floor_t = 1e-6 * tz0.maxCoeff();
  for (int i = 0; i < nz; ++i) tz0(i) = std::max(tz0(i), floor_t);
  if (nz > n) tz0.tail(nz - n).setConstant(1.0);
  const Eigen::VectorXd tz = observer_state_scale(om, tz0);
  const Eigen::MatrixXd Tz = tz.asDiagonal(), Tzi = tz.cwiseInverse().asDiagonal();
  Eigen::MatrixXd Ws = Tzi * W * Tzi + 1e-6 * Eigen::MatrixXd::Identity(na, na);
  add_offset_walk(om, dt, Ws);
  Ws = 0.5 * (Ws + Ws.transpose()).eval();
  const Eigen::MatrixXd Syi = v.cwiseInverse().asDiagonal();
  Eigen::MatrixXd V = Eigen::MatrixXd::Identity(nm, nm), S;
  if (noise.rail_feedthrough) {
    // the same tick's x_r in the process noise and in the rows: V gains D_x Sigma D_x', and S = B_r Sigma D_x'
    const Eigen::MatrixXd Drs = Syi * om.Dr;
    V += sx * sx * Drs * Drs.transpose();
    V.diagonal() += rail_rate_var.cwiseProduct(v.cwiseInverse().cwiseAbs2());
    V = 0.5 * (V + V.transpose()).eval();
    S = sx * sx * Tzi * om.Br * Drs.transpose();
  }
  const KalmanFilterGains kf = steady_state_kalman(Tzi * om.A * Tz, Syi * law.Cm * Tz, Ws, V, S);
  law.L = Tz * kf.L * Syi;
  law.M = noise.rail_feedthrough ? Eigen::MatrixXd(Tz * kf.M * Syi) : Eigen::MatrixXd::Zero(na, nm);
  law.Dro = noise.rail_feedthrough ? om.Dr : Eigen::MatrixXd::Zero(nm, 4);
  return law;
}

const std::vector<double>& ImSmcController::adaptation_grid() {
  // m_c/m0 (and I_c/I0): from half the model car to twice it, evenly in log
  static const std::vector<double> g = {0.5, 0.5 * std::sqrt(2.0), 1.0, std::sqrt(2.0), 2.0};
  return g;
}

void ImSmcController::interpolate(const LoadOverModel& load) {
  const std::vector<double>& g = adaptation_grid();
  const int m = static_cast<int>(g.size());
  auto locate = [&](double r, int& i, double& w) {  // r in [g_i, g_i+1], weight w on g_i+1
    r = std::clamp(r, g.front(), g.back());
    i = 0;
    while (i < m - 2 && r > g[i + 1]) ++i;
    w = std::log(r / g[i]) / std::log(g[i + 1] / g[i]);
  };
  int a = 0, b = 0;  // the cell: mass ratios g_a..g_a+1, inertia ratios g_b..g_b+1
  double wa = 0, wb = 0;
  locate(load.mass, a, wa);
  locate(load.inertia, b, wb);
  const ImSmcLaw &l00 = grid_[a * m + b], &l01 = grid_[a * m + b + 1], &l10 = grid_[(a + 1) * m + b],
                 &l11 = grid_[(a + 1) * m + b + 1];
  const double w00 = (1 - wa) * (1 - wb), w01 = (1 - wa) * wb, w10 = wa * (1 - wb), w11 = wa * wb;
  // same sizes: Eigen assigns in place, nothing is allocated
  auto blend = [&](auto ImSmcLaw::*matrix) {
    law_.*matrix = w00 * (l00.*matrix) + w01 * (l01.*matrix) + w10 * (l10.*matrix) + w11 * (l11.*matrix);
  };
  blend(&ImSmcLaw::A);
  blend(&ImSmcLaw::Bu);
  blend(&ImSmcLaw::Br);
  blend(&ImSmcLaw::Ao);
  blend(&ImSmcLaw::Buo);
  blend(&ImSmcLaw::Euo);
  blend(&ImSmcLaw::Bro);
  blend(&ImSmcLaw::Cm);
  blend(&ImSmcLaw::Dm);
  blend(&ImSmcLaw::Sigma);
  blend(&ImSmcLaw::L);
  blend(&ImSmcLaw::M);
  blend(&ImSmcLaw::Dro);
  blend(&ImSmcLaw::Kz);
  blend(&ImSmcLaw::Kr);
  blend(&ImSmcLaw::Gi);
  blend(&ImSmcLaw::Ge);
  design_load_ = {std::exp((1 - wa) * std::log(g[a]) + wa * std::log(g[a + 1])),
                  std::exp((1 - wb) * std::log(g[b]) + wb * std::log(g[b + 1]))};
}

std::string ImSmcController::sensors_used() const {
  return std::string("tilt sensor, accelerometers at the centre of mass and the floor") +
         (opt_.rate_gyro ? ", rate gyro" : "") +
         ", gap sensors (when the model has them); the identified model gives x_c" +
         (estimator_ ? "; adaptation: actuator force sensors and the second accelerometer pair" : "") +
         (opt_.rail_map ? "; the rail at the rollers from a rail map (a known input, recorded on an earlier run)" : "");
}

void ImSmcController::reset() {
  z_.setZero();
  zpost_.setZero();
  u_.setZero();
  u_prev_.setZero();
  tick_ = 0;
  r_.setZero();
  if (estimator_) estimator_->reset();
  if (!grid_.empty()) interpolate({1, 1});
}

void ImSmcController::use_load(const LoadOverModel& load) {
  if (grid_.empty()) throw std::logic_error("im-smc: use_load needs the grid of designs (adapt)");
  interpolate(load);
}

// Eq. 19 along the horizon: s(k+j) = (1 - q j dt) s - eta j dt s / (|s| + delta),
// in least squares: v = Gi s - eta Ge s / (|s| + delta) - Kz z (allocates nothing)
Eigen::Vector2d ImSmcController::virtual_input(const Eigen::Vector2d& s, Eigen::Ref<const Eigen::VectorXd> z) const {
  Eigen::Vector2d v;
  v.noalias() = law_.Gi * s;
  v.noalias() -= (opt_.eta / (s.norm() + opt_.delta)) * (law_.Ge * s);
  v.noalias() -= law_.Kz * z;
  return v;
}

Eigen::Vector4d ImSmcController::law(const Eigen::VectorXd& z) const {
  const Eigen::Vector2d s = law_.Sigma * z;
  return T_ * virtual_input(s, z);
}

void ImSmcController::compute(const Measurement& y, Forces& u) {
  if (estimator_) estimator_->update(y);
  // the sensors as they read (the observer's rows model each one as the host delivers it)
  for (int r = 0; r < static_cast<int>(measured_.size()); ++r) {
    switch (measured_[r].sensor) {
      case Sensor::Tilt: ym_(r) = y.theta; break;
      case Sensor::AccelCom: ym_(r) = y.a_com; break;
      case Sensor::TiltAccel: ym_(r) = (y.a_floor - y.a_com) / floor_height_; break;
      case Sensor::TiltRate: ym_(r) = y.theta_dot; break;
      case Sensor::Gap: ym_(r) = y.gap[measured_[r].shoe]; break;
    }
  }
  if (opt_.rail_map)  // the mapped rail, a known input
    for (int i = 0; i < 4; ++i) r_(i) = y.rail_map[i];
  // zeta_{k|k} = zeta_{k|k-1} + L (y_k - C_m zeta_{k|k-1} - D_m u_{k-1} (- D_r r_k, the mapped rail's feedthrough))
  e_.noalias() = ym_ - law_.Cm * z_;
  e_.noalias() -= law_.Dm * u_;
  if (opt_.rail_map && rail_feedthrough_) e_.noalias() -= law_.Dro * r_;
  zpost_ = z_;
  zpost_.noalias() += law_.L * e_;
  const int nz = static_cast<int>(law_.A.rows());
  const auto zk = zpost_.head(nz);  // the design model's state; the sensors' states follow
  s_.noalias() = law_.Sigma * zk;
  v_ = virtual_input(s_, zk);
  // the mapped rail, held over the horizon: a part of its predicted effect on s is cancelled
  if (opt_.rail_map) v_.noalias() -= opt_.map_feedforward * (law_.Kr * r_);
  if (reads_previous_command_) u_prev_ = u_;
  u_.noalias() = T_ * v_;
  limit_forces(u_, u_max_);
  for (int i = 0; i < kShoes; ++i) u[i] = u_(i);
  // zeta_{k+1|k} = Ao zeta_{k|k} + Buo u_k + Euo u_{k-1} (+ M e_k: the rail estimated from the innovation) (+ Bro r_k)
  z_.noalias() = law_.Ao * zpost_;
  z_.noalias() += law_.Buo * u_;
  if (rail_feedthrough_) z_.noalias() += law_.M * e_;
  if (reads_previous_command_) z_.noalias() += law_.Euo * u_prev_;
  if (opt_.rail_map) z_.noalias() += law_.Bro * r_;  // the rail as a known input (ZOH of the map's sample)
  if (estimator_) {
    // adaptation: estimate the load from this tick, and now and then move the law
    // (and the observer's model, for the next tick) to the estimated load
    ++tick_;
    const long every = std::max(1L, std::lround(opt_.adapt_update_s / dt_));
    // an estimate that is not a positive number (no excitation yet) keeps the law in use
    if (tick_ * dt_ >= opt_.adapt_warmup_s && tick_ % every == 0 && estimator_->has_usable_estimate())
      interpolate(estimator_->load_over_model());
  }
}

std::vector<DiagnosticColumn> ImSmcController::diagnostic_columns() const {
  if (!estimator_) return {};
  const CarBodyEstimator* e = &*estimator_;
  return {{"m_c_estimate", [e] { return e->mass_kg(); }}, {"I_c_estimate", [e] { return e->inertia_kgm2(); }}};
}

std::vector<DiagnosticValue> ImSmcController::diagnostic_values() const {
  if (!estimator_) return {};
  return {{"model_car_mass_kg", opt_.model_mass_kg},
          {"model_car_inertia_kgm2", opt_.model_inertia_kgm2},
          {"final_mass_estimate_kg", estimator_->mass_kg()},
          {"final_inertia_estimate_kgm2", estimator_->inertia_kgm2()},
          // the load the law was designed for at the end, held in [0.5, 2] x the model car's
          {"final_design_mass_ratio", design_load_.mass},
          {"final_design_inertia_ratio", design_load_.inertia}};
}

}  // namespace elevsim
