#pragma once
// Exact discretisation of x' = A x + B w at sample time dt (paper Eq. 5).

#include <Eigen/Dense>

namespace elevsim {

// zero-order hold: w constant over a sample.  x(k+1) = Ad x(k) + Bd w(k)
struct ZohSystem {
  Eigen::MatrixXd Ad, Bd;
};
ZohSystem discretize_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// first-order (triangle) hold: w linear between samples.
//   x(k+1) = Ad x(k) + B0 w(k) + B1 w(k+1)
// Used to replay a sampled continuous rail signal with O(dt^2) input error.
struct FohSystem {
  Eigen::MatrixXd Ad, B0, B1;
};
FohSystem discretize_foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

}  // namespace elevsim
