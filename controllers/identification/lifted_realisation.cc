#include "controllers/identification/lifted_realisation.h"

#include <stdexcept>
#include <string>

namespace elevsim {

LiftedRealisation realise_lifted(const HankelToeplitzModel& lifted, double dt, const Eigen::VectorXd& sf,
                                 const Eigen::VectorXd& sy, const LiftedRealisationOptions& opt) {
  const int nf = lifted.inputs(), ny = lifted.outputs(), r = opt.hankel_blocks, n = opt.order;
  if (sf.size() != nf || sy.size() != ny)
    throw std::invalid_argument("realise_lifted: scales of " + std::to_string(sf.size()) + " inputs and " +
                                std::to_string(sy.size()) + " outputs for a model of " + std::to_string(nf) + " and " +
                                std::to_string(ny));
  if (!(n > 0 && n <= r * std::min(nf, ny))) throw std::invalid_argument("realise_lifted: order out of range");
  // impulse responses h_0 .. h_{2r+1} (scaled), one input at a time from rest
  const int L = 2 * r + 2;
  std::vector<Eigen::MatrixXd> h(L, Eigen::MatrixXd(ny, nf));
  for (int j = 0; j < nf; ++j) {
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(L, nf);
    F(0, j) = sf(j);
    const Eigen::MatrixXd Y = lifted.simulate(F);
    for (int k = 0; k < L; ++k) h[k].col(j) = Y.row(k).transpose().cwiseQuotient(sy);
  }
  Eigen::MatrixXd H0(r * ny, r * nf), H1(r * ny, r * nf);
  for (int i = 0; i < r; ++i)
    for (int c = 0; c < r; ++c) {
      H0.block(i * ny, c * nf, ny, nf) = h[i + c + 1];
      H1.block(i * ny, c * nf, ny, nf) = h[i + c + 2];
    }
  Eigen::BDCSVD<Eigen::MatrixXd> svd(H0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (!(s(n - 1) > 0)) throw std::invalid_argument("realise_lifted: the impulse responses have rank below the order");
  const Eigen::VectorXd sq = s.head(n).cwiseSqrt(), isq = sq.cwiseInverse();
  const Eigen::MatrixXd U = svd.matrixU().leftCols(n), V = svd.matrixV().leftCols(n);
  LiftedRealisation out;
  out.singular_values = s;
  DiscreteStateSpace& m = out.model;
  m.dt = dt;
  m.A = isq.asDiagonal() * (U.transpose() * H1 * V) * isq.asDiagonal();
  m.B = (sq.asDiagonal() * V.transpose()).leftCols(nf);
  m.C = (U * sq.asDiagonal()).topRows(ny);
  m.D = h[0];
  // unstable poles reflected into the unit circle (a free run that diverges has them)
  Eigen::EigenSolver<Eigen::MatrixXd> es(m.A);
  Eigen::VectorXcd l = es.eigenvalues();
  for (int i = 0; i < l.size(); ++i)
    if (std::abs(l(i)) >= 1.0) {
      l(i) = 0.999 / std::conj(l(i));
      ++out.reflected_poles;
    }
  if (out.reflected_poles) {
    const Eigen::MatrixXcd W = es.eigenvectors();
    m.A = (W * l.asDiagonal() * W.inverse()).real();
  }
  // back to the data's units
  m.B = m.B * sf.cwiseInverse().asDiagonal();
  m.C = sy.asDiagonal() * m.C;
  m.D = sy.asDiagonal() * m.D * sf.cwiseInverse().asDiagonal();
  return out;
}

}  // namespace elevsim
