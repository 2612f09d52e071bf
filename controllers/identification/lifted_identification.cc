#include "controllers/identification/lifted_identification.h"

#include <cmath>
#include <complex>

namespace elevsim {

namespace {

Eigen::VectorXd rms_scale(const Eigen::MatrixXd& M) {
  Eigen::VectorXd s(M.cols());
  for (long j = 0; j < M.cols(); ++j) {
    const double r = std::sqrt(M.col(j).squaredNorm() / M.rows());
    s(j) = r > 0 ? r : 1.0;
  }
  return s;
}

// least squares X = argmin |A X - B| by column-pivoting QR, with an optional ridge
Eigen::MatrixXd solve_ls(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double ridge) {
  if (ridge > 0) {
    Eigen::MatrixXd Aa(A.rows() + A.cols(), A.cols()), Ba = Eigen::MatrixXd::Zero(A.rows() + A.cols(), B.cols());
    Aa << A, std::sqrt(ridge) * Eigen::MatrixXd::Identity(A.cols(), A.cols());
    Ba.topRows(A.rows()) = B;
    return Aa.colPivHouseholderQr().solve(Ba);
  }
  // the lifted regressor is rank-deficient by construction when p ny > n (the
  // past outputs Y_p(k-p) are tied by the n states: M is not unique), so the
  // minimum-norm solution of a complete orthogonal decomposition is used.
  // A tall regressor (N rows, n << N columns) is first reduced by a blocked
  // Householder QR, A = Q R: min |A X - B| and min |R X - Q^T B| have the same
  // minimisers (Q's columns are orthonormal), and R has A's singular values,
  // so the minimum-norm solution is the n x n triangle's; the unblocked,
  // column-pivoting decomposition then works on n rows instead of N.
  if (A.rows() > 2 * A.cols()) {
    const long n = A.cols();
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
    const Eigen::MatrixXd R = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd QtB = (qr.householderQ().adjoint() * B).topRows(n);
    return R.completeOrthogonalDecomposition().solve(QtB);
  }
  return A.completeOrthogonalDecomposition().solve(B);
}

}  // namespace

void check_excitation(const Eigen::MatrixXd& F, const std::vector<std::string>& names) {
  std::string constant, dependent;
  for (long j = 0; j < F.cols(); ++j) {
    const double mean = F.col(j).mean();
    const double var = (F.col(j).array() - mean).square().mean();
    if (!(var > 1e-24 * (1 + mean * mean))) constant += (constant.empty() ? "" : ", ") + names[j];
  }
  if (!constant.empty()) throw IdentificationError("inputs without excitation (constant): " + constant);
  const Eigen::MatrixXd S = F * rms_scale(F).cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(S);
  qr.setThreshold(1e-8);
  if (qr.rank() < F.cols()) {
    for (long k = qr.rank(); k < F.cols(); ++k)
      dependent += (dependent.empty() ? "" : ", ") + names[qr.colsPermutation().indices()(k)];
    throw IdentificationError("inputs without excitation of their own (linear combinations of others): " + dependent);
  }
}

HankelToeplitzModel identify_lifted_ls(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y,
                                       const std::vector<std::string>& names, const LiftedLsOptions& opt) {
  const int p = opt.p, nf = F.cols(), ny = Y.cols();
  const long N = F.rows();
  if (p < 1) throw IdentificationError("LiftedLsOptions::p must be at least 1");
  if (Y.rows() != N) throw IdentificationError("inputs and outputs have different sample counts");
  const long samples = N - 2 * p + 1;  // windows k = p .. N - p
  const int max_reg = p * (nf + ny) + p * nf;
  if (samples < 2 * max_reg)
    throw IdentificationError("too few samples: " + std::to_string(N) + " for p = " + std::to_string(p) + " (need " +
                              std::to_string(2 * max_reg + 2 * p) + ")");
  check_excitation(F, names);
  const Eigen::VectorXd sf = rms_scale(F), sy = rms_scale(Y);
  const Eigen::MatrixXd Fs = F * sf.cwiseInverse().asDiagonal(), Ys = Y * sy.cwiseInverse().asDiagonal();

  Eigen::MatrixXd Theta = Eigen::MatrixXd::Zero(p * ny, p * nf), Xi = Eigen::MatrixXd::Zero(p * ny, p * ny),
                  Dp = Eigen::MatrixXd::Zero(p * ny, p * nf);
  for (int j = 0; j < p; ++j) {
    // block row j: Y(k+j) from f(k-p..k-1), Y(k-p..k-1), f(k..k+j)  (Eqs. 10-11)
    const int nr = p * nf + p * ny + (j + 1) * nf;
    Eigen::MatrixXd U(samples, nr), T(samples, ny);
    for (long s = 0; s < samples; ++s) {
      const long k = p + s;
      int c = 0;
      for (int i = 0; i < p; ++i, c += nf) U.block(s, c, 1, nf) = Fs.row(k - p + i);
      for (int i = 0; i < p; ++i, c += ny) U.block(s, c, 1, ny) = Ys.row(k - p + i);
      for (int i = 0; i <= j; ++i, c += nf) U.block(s, c, 1, nf) = Fs.row(k + i);
      T.row(s) = Ys.row(k + j);
    }
    const Eigen::MatrixXd th = solve_ls(U, T, opt.ridge).transpose();  // ny x nr
    Theta.block(j * ny, 0, ny, p * nf) = th.leftCols(p * nf);
    Xi.block(j * ny, 0, ny, p * ny) = th.middleCols(p * nf, p * ny);
    Dp.block(j * ny, 0, ny, (j + 1) * nf) = th.rightCols((j + 1) * nf);
  }
  // back to the data's units
  Eigen::VectorXd sfp(p * nf), syp(p * ny);
  for (int i = 0; i < p; ++i) {
    sfp.segment(i * nf, nf) = sf;
    syp.segment(i * ny, ny) = sy;
  }
  Theta = syp.asDiagonal() * Theta * sfp.cwiseInverse().asDiagonal();
  Xi = syp.asDiagonal() * Xi * syp.cwiseInverse().asDiagonal();
  Dp = syp.asDiagonal() * Dp * sfp.cwiseInverse().asDiagonal();
  return HankelToeplitzModel(p, nf, ny, Theta, Xi, Dp);
}

namespace {

// block Hankel matrix of rows start .. start + rows - 1 (blocks), j columns
Eigen::MatrixXd block_hankel(const Eigen::MatrixXd& S, long start, int rows, long j) {
  const int m = S.cols();
  Eigen::MatrixXd H(rows * m, j);
  for (int r = 0; r < rows; ++r)
    for (long c = 0; c < j; ++c) H.block(r * m, c, m, 1) = S.row(start + r + c).transpose();
  return H;
}

int reflect_unstable(Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  Eigen::VectorXcd l = es.eigenvalues();
  int moved = 0;
  for (int i = 0; i < l.size(); ++i)
    if (std::abs(l(i)) >= 1.0) {
      l(i) = 1.0 / std::conj(l(i)) * 0.999;
      ++moved;
    }
  if (moved) {
    const Eigen::MatrixXcd V = es.eigenvectors();
    A = (V * l.asDiagonal() * V.inverse()).real();
  }
  return moved;
}

}  // namespace

Realisation identify_realisation(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y, double dt,
                                 const std::vector<std::string>& names, const RealisationOptions& opt) {
  const int nf = F.cols(), ny = Y.cols(), a = opt.hankel_blocks;
  if (F.rows() != Y.rows()) throw IdentificationError("inputs and outputs have different sample counts");
  if (a * ny <= std::max(opt.order, 2)) throw IdentificationError("too few block rows for the model order");
  check_excitation(F, names);
  const Eigen::VectorXd sf = rms_scale(F), sy = rms_scale(Y);
  const Eigen::MatrixXd Fs = F * sf.cwiseInverse().asDiagonal(), Ys = Y * sy.cwiseInverse().asDiagonal();

  // PO-MOESP (Verhaegen): LQ factorisation of [U_f; U_p; Y_p; Y_f], the part of
  // the future outputs explained by past data (instruments uncorrelated with
  // output noise) has the column space of the extended observability matrix
  const int i = a;  // block rows of past and future
  const long j = Fs.rows() - 2 * i + 1;
  if (j < 4 * i * (nf + ny)) throw IdentificationError("too few samples for " + std::to_string(i) + " block rows");
  Eigen::MatrixXd W(2 * i * (nf + ny), j);
  W << block_hankel(Fs, i, i, j), block_hankel(Fs, 0, i, j), block_hankel(Ys, 0, i, j), block_hankel(Ys, i, i, j);
  // L from the QR factorisation of W^T (W = L Q with L = R^T)
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(W.transpose());
  const Eigen::MatrixXd L = qr.matrixQR().topRows(W.rows()).triangularView<Eigen::Upper>().toDenseMatrix().transpose();
  const int uf = i * nf, past = i * (nf + ny), yf = i * ny;
  const Eigen::MatrixXd L32 = L.block(uf + past, uf, yf, past);
  Eigen::BDCSVD<Eigen::MatrixXd> svd(L32, Eigen::ComputeThinU);
  const Eigen::VectorXd s = svd.singularValues();
  int n = opt.order;
  if (n <= 0) {  // the order at the largest drop of the singular values
    double best = 0;
    for (int k = 2; k < std::min<int>(s.size(), 40); ++k)
      if (s(k) > 0 && s(k - 1) / s(k) > best) {
        best = s(k - 1) / s(k);
        n = k;
      }
  }
  const Eigen::MatrixXd Gamma = svd.matrixU().leftCols(n) * s.head(n).cwiseSqrt().asDiagonal();
  Realisation r;
  r.singular_values = s;
  DiscreteStateSpace& m = r.model;
  m.dt = dt;
  m.C = Gamma.topRows(ny);
  // shift invariance: Gamma(upper) A = Gamma(lower)
  m.A = Gamma.topRows((i - 1) * ny).completeOrthogonalDecomposition().solve(Gamma.bottomRows((i - 1) * ny));
  r.reflected_poles = reflect_unstable(m.A);

  // output-error refit of B, D and the initial state x0 (linear given A, C):
  //   y(k) = C A^k x0 + sum_i C A^{k-1-i} B f(i) + D f(k)
  const long N = Fs.rows();
  const int nu = n * nf + ny * nf + n;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(N * ny, nu);
  Eigen::VectorXd t(N * ny);
  std::vector<Eigen::MatrixXd> X(nf, Eigen::MatrixXd::Zero(n, n));  // state response to e_r f_j
  Eigen::MatrixXd Ak = Eigen::MatrixXd::Identity(n, n);
  for (long k = 0; k < N; ++k) {
    for (int j = 0; j < nf; ++j) {
      const Eigen::MatrixXd CX = m.C * X[j];  // ny x n: d y / d B(:, j)
      for (int o = 0; o < ny; ++o) R.block(k * ny + o, j * n, 1, n) = CX.row(o);
    }
    for (int o = 0; o < ny; ++o) {
      R.block(k * ny + o, n * nf + o * nf, 1, nf) = Fs.row(k);          // D(o, :)
      R.block(k * ny + o, n * nf + ny * nf, 1, n) = (m.C * Ak).row(o);  // x0
      t(k * ny + o) = Ys(k, o);
    }
    for (int j = 0; j < nf; ++j) {
      X[j] = m.A * X[j];
      X[j].diagonal().array() += Fs(k, j);  // + I f_j(k)
    }
    Ak = m.A * Ak;
  }
  const Eigen::VectorXd th = R.colPivHouseholderQr().solve(t);
  m.B.resize(n, nf);
  for (int j = 0; j < nf; ++j) m.B.col(j) = th.segment(j * n, n);
  m.D.resize(ny, nf);
  for (int o = 0; o < ny; ++o) m.D.row(o) = th.segment(n * nf + o * nf, nf).transpose();

  // back to the data's units
  m.B = m.B * sf.cwiseInverse().asDiagonal();
  m.C = sy.asDiagonal() * m.C;
  m.D = sy.asDiagonal() * m.D * sf.cwiseInverse().asDiagonal();
  return r;
}

Eigen::VectorXd fit_percent(const Eigen::MatrixXd& Y, const Eigen::MatrixXd& Yhat) {
  Eigen::VectorXd fit(Y.cols());
  for (long j = 0; j < Y.cols(); ++j) {
    const double mean = Y.col(j).mean();
    const double den = (Y.col(j).array() - mean).matrix().norm();
    fit(j) = den > 0 ? 100.0 * (1.0 - (Y.col(j) - Yhat.col(j)).norm() / den) : 0.0;
  }
  return fit;
}

}  // namespace elevsim
