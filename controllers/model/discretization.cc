#include "controllers/model/discretization.h"

#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace elevsim {

namespace {
void check(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  if (A.rows() != A.cols()) throw std::invalid_argument("discretize: A is not square");
  if (B.rows() != A.rows()) throw std::invalid_argument("discretize: B has a different row count than A");
  if (!(dt > 0)) throw std::invalid_argument("discretize: sample time must be positive");
}
}  // namespace

ZohSystem discretize_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  check(A, B, dt);
  const int n = A.rows(), m = B.cols();
  // expm([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]]
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A;
  M.topRightCorner(n, m) = B;
  const Eigen::MatrixXd E = (M * dt).exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

FohSystem discretize_foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  check(A, B, dt);
  const int n = A.rows(), m = B.cols();
  // augmented system x' = A x + B w, w' = s / dt, s' = 0 with w(0) = w_k, s = w_{k+1} - w_k
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.block(0, 0, n, n) = A;
  M.block(0, n, n, m) = B;
  M.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m) / dt;
  const Eigen::MatrixXd E = (M * dt).exp();
  const Eigen::MatrixXd E12 = E.block(0, n, n, m), E13 = E.block(0, n + m, n, m);
  return {E.block(0, 0, n, n), E12 - E13, E13};
}

}  // namespace elevsim
