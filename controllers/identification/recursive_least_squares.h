#pragma once
// Recursive least squares with a forgetting factor for y = Theta^T phi
// (several outputs sharing one regressor), as used online for the first block
// row of the lifted model (Eq. 11 with p-step windows).
//
//   e = y - Theta^T phi,  K = P phi / (lambda + phi^T P phi)
//   Theta += K e^T,       P = (P - K phi^T P) / lambda
//
// Numerically safe over long runs: P is symmetrised at every step and its
// trace is held below `max_trace` (with forgetting and poor excitation P would
// otherwise grow without bound: "covariance wind-up"). Storage is allocated at
// construction; update() allocates nothing.

#include <Eigen/Dense>

namespace elevsim {

struct RlsOptions {
  double lambda = 0.999;   // forgetting factor (memory ~ 1/(1 - lambda) samples)
  double initial_p = 1e4;  // P(0) = initial_p I
  double max_trace = 1e6;  // bound on trace(P)
};

// the options for samples every sample_time_s with a memory of memory_s:
// lambda = 1 - sample time / memory (the data's weight falls by e over the memory)
RlsOptions forgetting_rls(double sample_time_s, double memory_s, double initial_p, double max_trace = 1e6);

class RecursiveLeastSquares {
 public:
  RecursiveLeastSquares(int regressors, int outputs, RlsOptions opt = {});
  // one sample; returns nothing, the a-priori error is kept in error()
  void update(const Eigen::Ref<const Eigen::VectorXd>& phi, const Eigen::Ref<const Eigen::VectorXd>& y);
  const Eigen::MatrixXd& theta() const { return theta_; }  // regressors x outputs
  const Eigen::VectorXd& error() const { return e_; }      // a-priori prediction error of the last update
  double covariance_trace() const { return P_.trace(); }
  const Eigen::MatrixXd& covariance() const { return P_; }  // P (regressors x regressors)
  void reset();

 private:
  RlsOptions opt_;
  Eigen::MatrixXd theta_, P_;
  Eigen::VectorXd Pphi_, K_, e_;
  Eigen::RowVectorXd phiP_;
};

}  // namespace elevsim
