#include "controllers/model/linear_simulator.h"

#include <stdexcept>

#include "controllers/model/discretization.h"

namespace elevsim {

Eigen::MatrixXd simulate_foh(const StateSpace& ss, const Eigen::MatrixXd& inputs, double dt) {
  const Eigen::MatrixXd B = ss.B(), D = ss.D();
  if (inputs.cols() != B.cols())
    throw std::invalid_argument("simulate_foh: expected " + std::to_string(B.cols()) + " input columns, got " +
                                std::to_string(inputs.cols()));
  const FohSystem sys = discretize_foh(ss.A, B, dt);
  const long n = inputs.rows();
  Eigen::MatrixXd y(n, ss.C.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.A.rows());
  for (long k = 0; k < n; ++k) {
    const Eigen::VectorXd w = inputs.row(k).transpose();
    y.row(k) = (ss.C * x + D * w).transpose();
    if (k + 1 < n) x = sys.Ad * x + sys.B0 * w + sys.B1 * inputs.row(k + 1).transpose();
  }
  return y;
}

}  // namespace elevsim
