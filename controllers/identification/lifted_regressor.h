#pragma once
// The regressor of the lifted model's first block row (Eq. 11) over a sliding
// window of p samples, as the online identifications use it:
//
//   phi(k) = [f(k-p) .. f(k-1); y(k-p) .. y(k-1); f(k)]
//
// Storage is allocated at construction; regressor() and push() allocate nothing.

#include <Eigen/Dense>

namespace elevsim {

class LiftedRegressor {
 public:
  LiftedRegressor(int inputs, int outputs, int p);
  void reset();
  int size() const { return p_ * (nf_ + ny_) + nf_; }
  // a full window of the past: p samples pushed
  bool full() const { return samples_ >= p_; }
  // phi(k) for this sample's input f(k), from the window
  const Eigen::VectorXd& regressor(const Eigen::Ref<const Eigen::VectorXd>& f_now);
  // this sample into the window, the oldest out
  void push(const Eigen::Ref<const Eigen::VectorXd>& f, const Eigen::Ref<const Eigen::VectorXd>& y);

 private:
  int nf_, ny_, p_;
  long samples_ = 0;
  Eigen::MatrixXd f_hist_, y_hist_;  // nf x p, ny x p, newest last
  Eigen::VectorXd phi_;
};

}  // namespace elevsim
