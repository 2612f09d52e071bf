#include "controllers/identification/lifted_regressor.h"

#include <stdexcept>

namespace elevsim {

LiftedRegressor::LiftedRegressor(int inputs, int outputs, int p)
    : nf_(inputs), ny_(outputs), p_(p), f_hist_(inputs, p), y_hist_(outputs, p), phi_(p * (inputs + outputs) + inputs) {
  if (p < 1 || inputs < 1 || outputs < 1) throw std::invalid_argument("lifted regressor: p, inputs and outputs >= 1");
  reset();
}

void LiftedRegressor::reset() {
  samples_ = 0;
  f_hist_.setZero();
  y_hist_.setZero();
  phi_.setZero();
}

const Eigen::VectorXd& LiftedRegressor::regressor(const Eigen::Ref<const Eigen::VectorXd>& f_now) {
  for (int j = 0; j < p_; ++j) {
    phi_.segment(j * nf_, nf_) = f_hist_.col(j);
    phi_.segment(p_ * nf_ + j * ny_, ny_) = y_hist_.col(j);
  }
  phi_.tail(nf_) = f_now;
  return phi_;
}

void LiftedRegressor::push(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& y) {
  // p is small: columns copied in place
  for (int j = 0; j + 1 < p_; ++j) {
    f_hist_.col(j) = f_hist_.col(j + 1);
    y_hist_.col(j) = y_hist_.col(j + 1);
  }
  f_hist_.col(p_ - 1) = f;
  y_hist_.col(p_ - 1) = y;
  ++samples_;
}

}  // namespace elevsim
