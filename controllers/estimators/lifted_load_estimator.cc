#include "controllers/estimators/lifted_load_estimator.h"

#include <cmath>
#include <stdexcept>

namespace elevsim {

namespace {
RlsOptions rls_options(const LiftedLoadOptions& o, double dt) {
  if (o.p < 1 || o.decimation < 1) throw std::invalid_argument("im-smc-adaptive: p and decimation must be >= 1");
  if (!(o.memory_s > 10 * dt)) throw std::invalid_argument("im-smc-adaptive: the memory must exceed 10 blocks");
  return forgetting_rls(dt, o.memory_s, o.initial_p);
}
}  // namespace

LiftedLoadEstimator::LiftedLoadEstimator(const CarParameters& p, double m0, double I0, double control_period_s,
                                         const LiftedLoadOptions& opt)
    : opt_(opt),
      h_(p.h),
      floor_height_(p.floor_height),
      m0_(m0),
      I0_(I0),
      dt_(control_period_s * opt.decimation),
      rls_(regressors(), kOutputs, rls_options(opt, dt_)),
      window_(kInputs, kOutputs, opt.p) {
  if (!(m0 > 0 && I0 > 0)) throw std::invalid_argument("im-smc-adaptive needs the model car's mass and inertia");
  if (!(floor_height_ != 0)) throw std::invalid_argument("im-smc-adaptive: the floor accelerometer's height is 0");
  reset();
}

void LiftedLoadEstimator::reset() {
  rls_.reset();
  f_sum_.setZero();
  y_sum_.setZero();
  in_block_ = 0;
  window_.reset();
}

void LiftedLoadEstimator::update(const Measurement& y) {
  double F = 0, M = 0, GF = 0, GM = 0;
  for (int i = 0; i < kShoes; ++i) {
    F += y.force[i];
    M += h_[i] * y.force[i];
    GF += y.gap[i];
    GM += h_[i] * y.gap[i];
  }
  f_sum_.head<4>() += Eigen::Vector4d(F / kForceScale, M / kForceScale, GF / kGapScale, GM / kGapScale);
  y_sum_ += Eigen::Vector2d(y.a_com_2 / kAccelScale, (y.a_floor_2 - y.a_com_2) / floor_height_ / kAccelScale);
  if (++in_block_ < opt_.decimation) return;
  const double w = 1.0 / opt_.decimation;
  const Eigen::Vector2d y_now = y_sum_ * w;
  // the gaps at the block's end, point samples: with the last block's, their
  // difference is the block's mean gap rate exactly (the dampers' term)
  f_sum_(4) = GF / kGapScale / w;
  f_sum_(5) = GM / kGapScale / w;
  const Eigen::Matrix<double, kInputs, 1> f_now = f_sum_ * w;
  const Eigen::VectorXd& phi = window_.regressor(f_now);
  if (window_.full()) rls_.update(phi, y_now);  // a full window of the past
  window_.push(f_now, y_now);
  f_sum_.setZero();
  y_sum_.setZero();
  in_block_ = 0;
}

LoadOverModel LiftedLoadEstimator::load_over_model() const {
  // D's force columns in SI: the scaled entry times accel scale / force scale
  const int d = regressors() - kInputs;  // the first row of f(k)
  const double unit = kAccelScale / kForceScale;
  const double inv_m = rls_.theta()(d, 0) * unit, inv_i = rls_.theta()(d + 1, 1) * unit;
  if (!(inv_m > 0 && inv_i > 0)) return {0, 0};
  return {1 / (m0_ * inv_m), 1 / (I0_ * inv_i)};
}

std::array<double, 2> LiftedLoadEstimator::excitation() const {
  const int d = regressors() - kInputs;
  const Eigen::MatrixXd& P = rls_.covariance();
  const double one_minus_lambda = 1 - forgetting_factor();
  return {kForceScale / m0_ * std::sqrt(one_minus_lambda / P(d, d)),
          kForceScale / I0_ * std::sqrt(one_minus_lambda / P(d + 1, d + 1))};
}

}  // namespace elevsim
