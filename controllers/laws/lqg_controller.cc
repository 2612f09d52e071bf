#include "controllers/laws/lqg_controller.h"

#include <algorithm>
#include <cmath>

#include "controllers/laws/riccati.h"
#include "controllers/model/car_state_space.h"

namespace elevsim {

Eigen::VectorXd design_state_scale(const DesignModel& dm) {
  Eigen::VectorXd t(dm.states());
  const double typical[kStates] = {1e-4, 1e-2, 1e-5, 1e-3, 1e-4, 1e-2, 1e-4, 1e-2, 1e-4, 1e-2, 1e-4, 1e-2};
  for (int i = 0; i < dm.states(); ++i) t(i) = i < kStates ? typical[i] : kForceScale;
  return t;
}

Eigen::MatrixXd design_lqr(const DesignModel& dm, const LqrWeights& w) {
  const int m = static_cast<int>(dm.Bu.cols());
  const Eigen::VectorXd t = design_state_scale(dm);
  const Eigen::MatrixXd T = t.asDiagonal(), Ti = t.cwiseInverse().asDiagonal();
  // scaled variables z = T zs, u = kForceScale us
  const Eigen::MatrixXd As = Ti * dm.A * T, Bs = Ti * dm.Bu * kForceScale;
  const Eigen::MatrixXd Cps = dm.Cp * T, Dps = dm.Dp * kForceScale;
  // J = sum perf' Wy perf + r |u / u_ref|^2, perf = Cp z + Dp u
  //   =>  Q = Cp'WyCp, S = Cp'WyDp, R = Dp'WyDp + r I (in scaled variables)
  Eigen::VectorXd wy(kPerformance);
  for (int i = 0; i < kPerformance; ++i) wy(i) = w.q[i] / (kPerfScale[i] * kPerfScale[i]);
  const Eigen::MatrixXd Wy = wy.asDiagonal();
  Eigen::MatrixXd Q = Cps.transpose() * Wy * Cps;
  Q = 0.5 * (Q + Q.transpose()).eval();
  const Eigen::MatrixXd S = Cps.transpose() * Wy * Dps;
  Eigen::MatrixXd R = Dps.transpose() * Wy * Dps + w.r * Eigen::MatrixXd::Identity(m, m);
  R = 0.5 * (R + R.transpose()).eval();
  return kForceScale * solve_dare(As, Bs, Q, R, S).K * Ti;  // u = -K z
}

SensorObserverModel delivered_sensor_model(const DesignModel& dm, const SensorResponse& r, bool rail_feedthrough) {
  Eigen::MatrixXd C = dm.C, D = dm.Du, Dr = rail_feedthrough ? dm.Dr : Eigen::MatrixXd();
  if (r.tilt_reads_lateral_acceleration) {  // rows: a_com, a_floor, theta, theta', gaps
    C.row(2) = -dm.C.row(0) / kGravity;
    D.row(2) = -dm.Du.row(0) / kGravity;
    if (Dr.size() > 0) Dr.row(2) = -dm.Dr.row(0) / kGravity;
  }
  const std::vector<double> corner = {r.accel_hz, r.accel_hz, r.tilt_hz, r.rate_hz,
                                      r.gap_hz,   r.gap_hz,   r.gap_hz,  r.gap_hz};
  return with_sensor_lowpasses(dm.A, dm.Bu, dm.Br, C, D, corner, dm.dt, Dr);
}

SensorObserver design_kalman(const DesignModel& dm, const NoiseModel& noise) {
  // the offsets of the accelerometers, the tilt sensor and the gyro as states
  const SensorBias& b = noise.bias;
  SensorObserverModel m = with_sensor_offsets(delivered_sensor_model(dm, noise.response, noise.rail_feedthrough),
                                              {b.accel_mps2, b.accel_mps2, b.tilt_rad, b.rate_radps, 0, 0, 0, 0});
  const int na = m.states();
  const Eigen::VectorXd t = observer_state_scale(m, design_state_scale(dm));
  const Eigen::MatrixXd T = t.asDiagonal(), Ti = t.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd As = Ti * m.A * T;

  // process noise: the rail at the rollers, white at the control rate
  Eigen::VectorXd sr(8);
  for (int i = 0; i < 4; ++i) {
    sr(i) = noise.rail_rms_m * noise.rail_rms_m;
    sr(4 + i) = noise.rail_rate_rms_mps * noise.rail_rate_rms_mps;
  }
  Eigen::MatrixXd W = Ti * m.Br * sr.asDiagonal() * m.Br.transpose() * Ti;
  W += 1e-8 * Eigen::MatrixXd::Identity(na, na);  // keeps every state's filter error bounded
  add_offset_walk(m, dm.dt, W);
  W = 0.5 * (W + W.transpose()).eval();
  // sensor noise, added after each sensor's low-pass: one sample's variance =
  // density^2 fc / 2; outputs scaled by their noise
  const Eigen::VectorXd v = sample_noise_sd(noise, dm.dt);
  const Eigen::MatrixXd Syi = v.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd Cs = Syi * m.C * T;
  Eigen::MatrixXd V = Eigen::MatrixXd::Identity(kSensors, kSensors);
  Eigen::MatrixXd S;  // an identified model's outputs see the rail: the same r_k in w_k and v_k
  if (m.Dr.size() > 0) {
    const Eigen::MatrixXd Drs = Syi * m.Dr;
    V += Drs * sr.asDiagonal() * Drs.transpose();
    V = 0.5 * (V + V.transpose()).eval();
    S = Ti * m.Br * sr.asDiagonal() * Drs.transpose();
  }
  const KalmanFilterGains g = steady_state_kalman(As, Cs, W, V, S);
  Eigen::MatrixXd L = T * g.L * Syi;
  if (m.Dr.size() == 0) return SensorObserver(std::move(m), std::move(L));
  Eigen::MatrixXd M = T * g.M * Syi;
  return SensorObserver(std::move(m), std::move(L), std::move(M));
}

LqgGains design_lqg(const DesignModel& dm, const LqrWeights& w, const NoiseModel& noise) {
  return {design_lqr(dm, w), design_kalman(dm, noise).gain()};
}

double limit_forces(Eigen::Ref<Eigen::VectorXd> u, const std::array<double, kShoes>& u_max) {
  double over = 1;
  for (int i = 0; i < kShoes; ++i) over = std::max(over, std::abs(u(i)) / u_max[i]);
  u /= over;
  return 1 / over;
}

LqgController::LqgController(const DesignModel& dm, const CarParameters& p, const LqrWeights& w,
                             const NoiseModel& noise, bool oracle, std::string name)
    : dm_(dm), oracle_(oracle), name_(std::move(name)), u_max_(p.u_max) {
  observer_ = design_kalman(dm, noise);
  g_ = {design_lqr(dm, w), observer_.gain()};
  lag_a_ = dm.lag_s > 0 ? std::exp(-dm.dt / dm.lag_s) : 0.0;
  const int nz = dm.states();
  zpost_.setZero(nz);
  y_.setZero(kSensors);
  u_.setZero(kShoes);
  f_.setZero(kShoes);
}

double LqgController::design_loop_spectral_radius() const {
  double rho = (dm_.A - dm_.Bu * g_.K).eigenvalues().cwiseAbs().maxCoeff();
  if (!oracle_) {
    const SensorObserverModel& m = observer_.model();
    Eigen::MatrixXd Kp = m.A * g_.L;  // the predictor's gain A L + M
    if (observer_.noise_gain().size() > 0) Kp += observer_.noise_gain();
    rho = std::max(rho, (m.A - Kp * m.C).eigenvalues().cwiseAbs().maxCoeff());
  }
  return rho;
}

std::string LqgController::sensors_used() const {
  return oracle_ ? "none: the engine's true state (reference only)"
                 : "accelerometers at the centre of mass and the floor, tilt sensor, rate gyro, four gap sensors";
}

void LqgController::reset() {
  observer_.reset();
  zpost_.setZero();
  u_.setZero();
  f_.setZero();
}

void LqgController::compute(const Measurement& y, Forces& u) {
  const int np = dm_.plant_states, nz = dm_.states();
  if (oracle_) {
    for (int i = 0; i < np; ++i) zpost_(i) = y.truth_state[i];
    if (nz > np) zpost_.tail(nz - np) = f_;  // the lag states: its own commands through the known lag
    u_.noalias() = -g_.K * zpost_;
  } else {
    y_ << y.a_com, y.a_floor, y.theta, y.theta_dot, y.gap[0], y.gap[1], y.gap[2], y.gap[3];
    // measurement update z_{k|k} = z_{k|k-1} + L (y_k - C z_{k|k-1} - Du u_{k-1})
    u_.noalias() = -g_.K * observer_.correct(y_).head(nz);
  }
  limit_forces(u_, u_max_);
  for (int i = 0; i < kShoes; ++i) u[i] = u_(i);
  // time update z_{k+1|k} = A z_{k|k} + Bu u_k, and the lag model of the commands
  if (!oracle_) observer_.predict(u_);
  f_ = lag_a_ * f_ + (1 - lag_a_) * u_;
}

}  // namespace elevsim
