#include "controllers/identification/recursive_least_squares.h"

#include <stdexcept>

namespace elevsim {

RlsOptions forgetting_rls(double sample_time_s, double memory_s, double initial_p, double max_trace) {
  RlsOptions r;
  r.lambda = 1 - sample_time_s / memory_s;
  r.initial_p = initial_p;
  r.max_trace = max_trace;
  return r;
}

RecursiveLeastSquares::RecursiveLeastSquares(int regressors, int outputs, RlsOptions opt)
    : opt_(opt),
      theta_(regressors, outputs),
      P_(regressors, regressors),
      Pphi_(regressors),
      K_(regressors),
      e_(outputs),
      phiP_(regressors) {
  if (!(opt.lambda > 0 && opt.lambda <= 1)) throw std::invalid_argument("RLS: forgetting factor must be in (0, 1]");
  if (!(opt.initial_p > 0 && opt.max_trace > 0))
    throw std::invalid_argument("RLS: P(0) and its bound must be positive");
  reset();
}

void RecursiveLeastSquares::reset() {
  theta_.setZero();
  P_.setIdentity();
  P_ *= opt_.initial_p;
  e_.setZero();
}

void RecursiveLeastSquares::update(const Eigen::Ref<const Eigen::VectorXd>& phi,
                                   const Eigen::Ref<const Eigen::VectorXd>& y) {
  e_.noalias() = y - theta_.transpose() * phi;
  Pphi_.noalias() = P_ * phi;
  const double denom = opt_.lambda + phi.dot(Pphi_);
  K_ = Pphi_ / denom;
  theta_.noalias() += K_ * e_.transpose();
  phiP_.noalias() = phi.transpose() * P_;
  P_.noalias() -= K_ * phiP_;
  P_ /= opt_.lambda;
  // keep P symmetric and bounded
  for (Eigen::Index i = 0; i < P_.rows(); ++i)
    for (Eigen::Index j = i + 1; j < P_.cols(); ++j) P_(i, j) = P_(j, i) = 0.5 * (P_(i, j) + P_(j, i));
  const double tr = P_.trace();
  if (tr > opt_.max_trace) P_ *= opt_.max_trace / tr;
}

}  // namespace elevsim
