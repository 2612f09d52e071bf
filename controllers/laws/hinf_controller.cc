#include "controllers/laws/hinf_controller.h"

#include <cmath>
#include <functional>
#include <list>
#include <mutex>
#include <stdexcept>
#include <string>

#include "controllers/estimators/sensor_observer.h"

namespace elevsim {

namespace {

// the sensor rows an offset reaches (SensorBias): both accelerometers, the tilt
// sensor, the gyro; each goes through the washout
std::vector<int> washed_rows(const NoiseModel& noise) {
  std::vector<int> rows;
  const SensorBias& b = noise.bias;
  if (b.accel_mps2 > 0) rows.insert(rows.end(), {0, 1});
  if (b.tilt_rad > 0) rows.push_back(2);
  if (b.rate_radps > 0) rows.push_back(3);
  return rows;
}

double washout_decay(const HinfOptions& o, double dt) { return std::exp(-2 * M_PI * o.washout_hz * dt); }

// the plant's matrices and the factor as bytes: the synthesis is a function of them alone
std::string synthesis_key(const GeneralizedPlant& P, double factor) {
  std::string key(reinterpret_cast<const char*>(&factor), sizeof factor);
  for (const Eigen::MatrixXd* M : {&P.A, &P.B1, &P.B2, &P.C1, &P.C2, &P.D11, &P.D12, &P.D21}) {
    const Eigen::Index dims[2] = {M->rows(), M->cols()};
    key.append(reinterpret_cast<const char*>(dims), sizeof dims);
    key.append(reinterpret_cast<const char*>(M->data()), sizeof(double) * M->size());
  }
  return key;
}

// a law's synthesis and what is measured on its loop, computed once per plant
struct HinfDesign {
  HinfSynthesis synthesis;
  double design_rho = 0;        // the loop's spectral radius on the design plant
  double uncertainty_gain = 0;  // the input uncertainty's loop gain (0 without the channel)
};

// the design, remembered: a benchmark builds the same law for every case of a
// load, and the bisection and the loop's norm cost seconds; the same plant
// gives the same bytes either way. The last few plants are kept (a sweep's
// variants, a population's cars differ). `key` holds everything `design`
// depends on.
HinfDesign remembered_design(std::string key, const std::function<HinfDesign()>& design) {
  static std::mutex mutex;
  static std::list<std::pair<std::string, HinfDesign>> kept;  // most recent first
  constexpr size_t kKept = 8;
  {
    std::lock_guard lock(mutex);
    for (auto it = kept.begin(); it != kept.end(); ++it)
      if (it->first == key) {
        kept.splice(kept.begin(), kept, it);
        return kept.front().second;
      }
  }
  HinfDesign d = design();  // outside the lock: two threads may both compute it
  std::lock_guard lock(mutex);
  kept.emplace_front(std::move(key), d);
  if (kept.size() > kKept) kept.pop_back();
  return d;
}

}  // namespace

HinfChannels hinf_channels(const DesignModel& dm, const NoiseModel& noise) {
  const int n =
      delivered_sensor_model(dm, noise.response).states() + kShoes + static_cast<int>(washed_rows(noise).size());
  HinfChannels c;
  c.rail = 0;
  c.noise = 8;
  c.process = 8 + kSensors;
  c.uncertainty = 8 + kSensors + n;
  c.perf = 0;
  c.force = kPerformance;
  c.uncertainty_out = kPerformance + kShoes;
  return c;
}

GeneralizedPlant hinf_generalized_plant(const DesignModel& dm, const NoiseModel& noise, const HinfOptions& o) {
  if (!(o.input_uncertainty >= 0 && std::isfinite(o.input_uncertainty)))
    throw std::invalid_argument("hinf: the input uncertainty must be finite and >= 0");
  if (!(o.washout_hz > 0 && o.washout_hz < 0.5 / dm.dt))
    throw std::invalid_argument("hinf: washout corner out of range");
  if (!(o.weights.r > 0)) throw std::invalid_argument("hinf: the force weight r must be > 0 (D12 of full column rank)");
  const SensorObserverModel m = delivered_sensor_model(dm, noise.response);
  const std::vector<int> washed = washed_rows(noise);
  const int nzeta = m.states(), nb = static_cast<int>(washed.size()), n = nzeta + kShoes + nb;
  const int nd = static_cast<int>(dm.states());  // the design state z, the first of zeta
  const int iu = nzeta, il = nzeta + kShoes;     // where u_{k-1} and l start
  const double a = washout_decay(o, dm.dt);
  const HinfChannels ch = hinf_channels(dm, noise);
  const int m1 = ch.uncertainty + kShoes, p1 = ch.uncertainty_out + kShoes;

  // --- in SI units (w in its own units: rail sd, noise sd, process sd, N)
  Eigen::VectorXd rail_sd(8);
  for (int i = 0; i < 4; ++i) rail_sd(i) = noise.rail_rms_m, rail_sd(4 + i) = noise.rail_rate_rms_mps;
  const Eigen::VectorXd v = sample_noise_sd(noise, dm.dt);
  const Eigen::VectorXd t_zeta = observer_state_scale(m, design_state_scale(dm));
  Eigen::VectorXd t(n);  // the states' scale
  t.head(nzeta) = t_zeta;
  t.segment(iu, kShoes).setConstant(kForceScale);
  for (int j = 0; j < nb; ++j) {
    const double s = m.C.row(washed[j]).cwiseProduct(t_zeta.transpose()).norm();
    t(il + j) = s > 0 ? s : 1.0;
  }

  GeneralizedPlant P;
  P.A = Eigen::MatrixXd::Zero(n, n);
  P.B1 = Eigen::MatrixXd::Zero(n, m1);
  P.B2 = Eigen::MatrixXd::Zero(n, kShoes);
  P.C1 = Eigen::MatrixXd::Zero(p1, n);
  P.D11 = Eigen::MatrixXd::Zero(p1, m1);
  P.D12 = Eigen::MatrixXd::Zero(p1, kShoes);
  P.C2 = Eigen::MatrixXd::Zero(kSensors, n);
  P.D21 = Eigen::MatrixXd::Zero(kSensors, m1);
  // zeta(k+1) = A zeta + Eu u_{k-1} + Bu u + Br r;  u_{k-1}(k+1) = u
  P.A.topLeftCorner(nzeta, nzeta) = m.A;
  P.A.block(0, iu, nzeta, kShoes) = m.Eu;
  P.B2.topRows(nzeta) = m.Bu;
  P.B2.block(iu, 0, kShoes, kShoes).setIdentity();
  P.B1.block(0, ch.rail, nzeta, 8) = m.Br * rail_sd.asDiagonal();
  P.B1.middleCols(ch.process, n) = (o.process_sd * t).asDiagonal();  // on every state, in its own scale
  P.B1.middleCols(ch.uncertainty, kShoes) = P.B2;                    // the force applied: u + w_D
  // the raw sensors x = C zeta + D u_{k-1} + noise; the washed rows y - l, l(k+1) = a l + (1 - a) x
  P.C2.leftCols(nzeta) = m.C;
  P.C2.middleCols(iu, kShoes) = m.D;
  P.D21.middleCols(ch.noise, kSensors) = v.asDiagonal();
  for (int j = 0; j < nb; ++j) {
    const int r = washed[j];
    P.A.row(il + j).head(nzeta) = (1 - a) * m.C.row(r);
    P.A.row(il + j).segment(iu, kShoes) = (1 - a) * m.D.row(r);
    P.A(il + j, il + j) = a;
    P.B1(il + j, ch.noise + r) = (1 - a) * v(r);
    P.C2(r, il + j) = -1;
  }
  // z: LQG's performance outputs perf = Cp z + Dp u (+ Dpr r) per unit, the force, the uncertainty's output
  for (int i = 0; i < kPerformance; ++i) {
    const double wq = std::sqrt(o.weights.q[i]) / kPerfScale[i];
    P.C1.row(ch.perf + i).head(nd) = wq * dm.Cp.row(i);
    P.D12.row(ch.perf + i) = wq * dm.Dp.row(i);
    P.D11.row(ch.perf + i).segment(ch.uncertainty, kShoes) = wq * dm.Dp.row(i);
    if (dm.Dpr.size() > 0)
      P.D11.row(ch.perf + i).segment(ch.rail, 8) = wq * dm.Dpr.row(i).cwiseProduct(rail_sd.transpose());
  }
  P.D12.block(ch.force, 0, kShoes, kShoes) =
      std::sqrt(o.weights.r) / kForceScale * Eigen::MatrixXd::Identity(kShoes, kShoes);
  P.D12.block(ch.uncertainty_out, 0, kShoes, kShoes) =
      o.input_uncertainty * Eigen::MatrixXd::Identity(kShoes, kShoes);  // delta u, in N

  // --- to the scaled units: states per t, commands and w_D per kForceScale,
  // measurements per their noise sd, z_D per kForceScale
  const Eigen::MatrixXd T = t.asDiagonal(), Ti = t.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd Syi = v.cwiseInverse().asDiagonal();
  Eigen::VectorXd wscale = Eigen::VectorXd::Ones(m1);
  wscale.segment(ch.uncertainty, kShoes).setConstant(kForceScale);
  Eigen::VectorXd zscale = Eigen::VectorXd::Ones(p1);
  zscale.segment(ch.uncertainty_out, kShoes).setConstant(1 / kForceScale);
  const Eigen::MatrixXd Sw = wscale.asDiagonal(), Sz = zscale.asDiagonal();
  GeneralizedPlant S;
  S.A = Ti * P.A * T;
  S.B1 = Ti * P.B1 * Sw;
  S.B2 = Ti * P.B2 * kForceScale;
  S.C1 = Sz * P.C1 * T;
  S.D11 = Sz * P.D11 * Sw;
  S.D12 = Sz * P.D12 * kForceScale;
  S.C2 = Syi * P.C2 * T;
  S.D21 = Syi * P.D21 * Sw;
  return S;
}

HinfController::HinfController(const DesignModel& dm, const CarParameters& p, const NoiseModel& noise,
                               const HinfOptions& o, std::string name)
    : plant_(hinf_generalized_plant(dm, noise, o)), name_(std::move(name)), u_max_(p.u_max) {
  if (!(o.gamma_factor >= 1)) throw std::invalid_argument("hinf: gamma factor must be >= 1");
  std::string key = synthesis_key(plant_, o.gamma_factor);
  key.append(reinterpret_cast<const char*>(&o.input_uncertainty), sizeof o.input_uncertainty);
  const HinfDesign d = remembered_design(std::move(key), [&] {
    HinfDesign r;
    r.synthesis = synthesise_hinf(plant_, o.gamma_factor);
    r.design_rho = close_loop(plant_, r.synthesis.controller).A.eigenvalues().cwiseAbs().maxCoeff();
    // the input uncertainty's loop w_D -> z_D: below 1, the loop stays stable
    // for every force error within delta (the small-gain theorem)
    if (o.input_uncertainty > 0) {
      const HinfChannels ch = hinf_channels(dm, noise);
      ClosedLoop T = close_loop(plant_, r.synthesis.controller);
      T.B = T.B.middleCols(ch.uncertainty, kShoes).eval();
      T.C = T.C.middleRows(ch.uncertainty_out, kShoes).eval();
      T.D = T.D.block(ch.uncertainty_out, ch.uncertainty, kShoes, kShoes).eval();
      r.uncertainty_gain = hinf_norm_on_grid(T, dm.dt);
    }
    return r;
  });
  syn_ = d.synthesis;
  design_rho_ = d.design_rho;
  uncertainty_loop_gain_ = d.uncertainty_gain;
  washed_ = washed_rows(noise);
  washout_a_ = washout_decay(o, dm.dt);
  y_scale_inv_ = sample_noise_sd(noise, dm.dt).cwiseInverse();
  const auto nk = syn_.controller.AK.rows();
  x_.setZero(nk);
  x_next_.setZero(nk);
  l_.setZero(static_cast<Eigen::Index>(washed_.size()));
  y_.setZero(kSensors);
  us_.setZero(kShoes);
}

std::string HinfController::sensors_used() const {
  return "accelerometers at the centre of mass and the floor, tilt sensor, rate gyro, four gap sensors";
}

void HinfController::reset() {
  x_.setZero();
  l_.setZero();
}

void HinfController::compute(const Measurement& m, Forces& u) {
  y_ << m.a_com, m.a_floor, m.theta, m.theta_dot, m.gap[0], m.gap[1], m.gap[2], m.gap[3];
  // the washout: y - l, then l(k+1) = a l + (1 - a) y
  for (std::size_t j = 0; j < washed_.size(); ++j) {
    const int r = washed_[j];
    const double raw = y_(r);
    y_(r) = raw - l_(j);
    l_(j) = washout_a_ * l_(j) + (1 - washout_a_) * raw;
  }
  y_ = y_.cwiseProduct(y_scale_inv_);
  const OutputFeedback& K = syn_.controller;
  us_.noalias() = K.CK * x_;
  us_.noalias() += K.DK * y_;
  x_next_.noalias() = K.AK * x_;
  x_next_.noalias() += K.BK * y_;
  x_.swap(x_next_);
  us_ *= kForceScale;
  limit_forces(us_, u_max_);
  for (int i = 0; i < kShoes; ++i) u[i] = us_(i);
}

std::vector<DiagnosticValue> HinfController::diagnostic_values() const {
  return {{"gamma", syn_.gamma},
          {"gamma_least_admissible", syn_.gamma_reached},
          {"input_uncertainty_loop_gain", uncertainty_loop_gain_}};
}

}  // namespace elevsim
