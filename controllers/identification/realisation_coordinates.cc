#include "controllers/identification/realisation_coordinates.h"

#include <algorithm>
#include <stdexcept>

namespace elevsim {

RealisationComparison compare_realisations(const Eigen::MatrixXd& A_ref, const Eigen::MatrixXd& B_ref,
                                           const Eigen::MatrixXd& C_ref, const Eigen::MatrixXd& A,
                                           const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double frequency_rad_s) {
  const Eigen::Index n = A_ref.rows(), ny = C_ref.rows();
  if (A_ref.cols() != n || A.rows() != n || A.cols() != n || B_ref.rows() != n || B.rows() != n ||
      B.cols() != B_ref.cols() || C_ref.cols() != n || C.cols() != n || C.rows() != ny)
    throw std::invalid_argument("compare_realisations: the two models differ in states, inputs or outputs");
  if (!(frequency_rad_s > 0)) throw std::invalid_argument("compare_realisations: the frequency must be positive");
  // enough blocks to reach every state: ny * blocks >= n
  const Eigen::Index blocks = (n + ny - 1) / ny + 1;
  Eigen::MatrixXd O_ref(ny * blocks, n), O(ny * blocks, n);
  Eigen::MatrixXd P_ref = Eigen::MatrixXd::Identity(n, n), P = P_ref;
  for (Eigen::Index k = 0; k < blocks; ++k) {
    for (Eigen::Index r = 0; r < ny; ++r) {
      const double scale = 1 / C_ref.row(r).norm();
      O_ref.row(ny * k + r) = scale * C_ref.row(r) * P_ref;
      O.row(ny * k + r) = scale * C.row(r) * P;
    }
    P_ref = P_ref * A_ref / frequency_rad_s;
    P = P * A / frequency_rad_s;
  }
  RealisationComparison out;
  out.T = O_ref.completeOrthogonalDecomposition().solve(O);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(out.T);
  if (!lu.isInvertible()) throw std::invalid_argument("compare_realisations: the outputs do not observe every state");
  const Eigen::MatrixXd Ti = lu.inverse();
  out.observability_fit = (O_ref * out.T - O).norm() / O.norm();
  out.dynamics = (out.T * A * Ti - A_ref).norm() / A_ref.norm();
  for (Eigen::Index r = 0; r < ny; ++r)
    out.outputs = std::max(out.outputs, (C.row(r) * Ti - C_ref.row(r)).norm() / C_ref.row(r).norm());
  out.input_columns.resize(B.cols());
  for (Eigen::Index j = 0; j < B.cols(); ++j)
    out.input_columns(j) = (out.T * B.col(j) - B_ref.col(j)).norm() / B_ref.col(j).norm();
  return out;
}

}  // namespace elevsim
