#include "controllers/identification/hankel_toeplitz_model.h"

#include <stdexcept>
#include <string>

namespace elevsim {

Eigen::MatrixXd DiscreteStateSpace::simulate(const Eigen::MatrixXd& F) const {
  Eigen::MatrixXd Y(F.rows(), C.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
  for (long k = 0; k < F.rows(); ++k) {
    const Eigen::VectorXd f = F.row(k).transpose();
    Y.row(k) = (C * x + D * f).transpose();
    x = A * x + B * f;
  }
  return Y;
}

std::vector<Eigen::MatrixXd> DiscreteStateSpace::markov(int count) const {
  std::vector<Eigen::MatrixXd> h;
  if (count <= 0) return h;
  h.push_back(D);
  Eigen::MatrixXd AkB = B;
  for (int k = 1; k < count; ++k) {
    h.push_back(C * AkB);
    AkB = A * AkB;
  }
  return h;
}

DiscreteStateSpace DiscreteStateSpace::observable_part(double tol) const {
  const int n = A.rows(), ny = C.rows();
  Eigen::MatrixXd O(n * ny, n);
  Eigen::MatrixXd CAk = C;
  for (int i = 0; i < n; ++i) {
    O.middleRows(i * ny, ny) = CAk;
    CAk = CAk * A;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(O, Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  int r = 0;
  while (r < s.size() && s(r) > tol * s(0)) ++r;
  if (r == n) return *this;
  const Eigen::MatrixXd T = svd.matrixV().leftCols(r);  // the unobservable subspace is A-invariant
  return {T.transpose() * A * T, T.transpose() * B, C * T, D, dt};
}

HankelToeplitzModel::HankelToeplitzModel(int p, int nf, int ny, Eigen::MatrixXd Theta, Eigen::MatrixXd Xi,
                                         Eigen::MatrixXd Dp)
    : p_(p), nf_(nf), ny_(ny), Theta_(std::move(Theta)), Xi_(std::move(Xi)), Dp_(std::move(Dp)) {
  auto check = [&](const Eigen::MatrixXd& M, long r, long c, const char* name) {
    if (M.rows() != r || M.cols() != c)
      throw std::invalid_argument(std::string("HankelToeplitzModel: ") + name + " is " + std::to_string(M.rows()) +
                                  " x " + std::to_string(M.cols()) + ", expected " + std::to_string(r) + " x " +
                                  std::to_string(c));
  };
  if (p < 1) throw std::invalid_argument("HankelToeplitzModel: p must be >= 1");
  check(Theta_, p * ny, p * nf, "Theta");
  check(Xi_, p * ny, p * ny, "Xi");
  check(Dp_, p * ny, p * nf, "D_p");
}

HankelToeplitzModel HankelToeplitzModel::from_state_space(const DiscreteStateSpace& full, int p) {
  const DiscreteStateSpace ss = full.observable_part();
  const int n = ss.A.rows(), nf = ss.B.cols(), ny = ss.C.rows();
  // C_p = [C; CA; ...; CA^{p-1}],  B_p = [A^{p-1}B, ..., AB, B]  (Eq. 6)
  Eigen::MatrixXd Cp(p * ny, n), Bp(n, p * nf), Dp = Eigen::MatrixXd::Zero(p * ny, p * nf);
  Eigen::MatrixXd CAk = ss.C, Ak = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < p; ++i) {
    Cp.middleRows(i * ny, ny) = CAk;
    Bp.middleCols((p - 1 - i) * nf, nf) = Ak * ss.B;
    CAk = CAk * ss.A;
    Ak = Ak * ss.A;
  }
  const std::vector<Eigen::MatrixXd> h = ss.markov(p);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j <= i; ++j) Dp.block(i * ny, j * nf, ny, nf) = h[i - j];
  // deadbeat M: A^p + M C_p = 0 (Eq. 7), least-norm solution through C_p's pseudo-inverse
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Cp);
  if (cod.rank() < n)
    throw std::invalid_argument("HankelToeplitzModel: C_p has rank " + std::to_string(cod.rank()) +
                                " < n = " + std::to_string(n) + "; increase p");
  const Eigen::MatrixXd Ap = Ak;                        // A^p
  const Eigen::MatrixXd M = -Ap * cod.pseudoInverse();  // M = -A^p C_p^+
  const Eigen::MatrixXd Theta = Cp * (Bp + M * Dp);     // Eq. 8
  const Eigen::MatrixXd Xi = -Cp * M;
  return HankelToeplitzModel(p, nf, ny, Theta, Xi, Dp);
}

Eigen::VectorXd HankelToeplitzModel::predict(const Eigen::VectorXd& f_past, const Eigen::VectorXd& y_past,
                                             const Eigen::VectorXd& f_now) const {
  return Theta_ * f_past + Xi_ * y_past + Dp_ * f_now;
}

namespace {
Eigen::VectorXd window(const Eigen::MatrixXd& M, long start, int p) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(p * M.cols());
  for (int i = 0; i < p; ++i)
    if (start + i >= 0 && start + i < M.rows()) w.segment(i * M.cols(), M.cols()) = M.row(start + i).transpose();
  return w;
}
}  // namespace

Eigen::MatrixXd HankelToeplitzModel::simulate(const Eigen::MatrixXd& F) const {
  if (F.cols() != nf_) throw std::invalid_argument("HankelToeplitzModel::simulate: wrong input count");
  const long N = F.rows();
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(N, ny_);
  Eigen::VectorXd y_past = Eigen::VectorXd::Zero(p_ * ny_);  // at rest before t = 0
  for (long k = 0; k < N; k += p_) {
    const Eigen::VectorXd yk = predict(window(F, k - p_, p_), y_past, window(F, k, p_));
    for (int i = 0; i < p_ && k + i < N; ++i) Y.row(k + i) = yk.segment(i * ny_, ny_).transpose();
    y_past = yk;
  }
  return Y;
}

Eigen::MatrixXd HankelToeplitzModel::predict_ahead(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y, int k) const {
  const long N = F.rows();
  Eigen::MatrixXd out = Y;
  for (long start = static_cast<long>(k) * p_; start < N; start += p_) {
    Eigen::VectorXd y_past = window(Y, start - static_cast<long>(k) * p_, p_);
    Eigen::VectorXd yk;
    for (int step = k - 1; step >= 0; --step) {
      const long s = start - static_cast<long>(step) * p_;
      yk = predict(window(F, s - p_, p_), y_past, window(F, s, p_));
      y_past = yk;
    }
    for (int i = 0; i < p_ && start + i < N; ++i) out.row(start + i) = yk.segment(i * ny_, ny_).transpose();
  }
  return out;
}

std::vector<Eigen::MatrixXd> HankelToeplitzModel::markov() const {
  std::vector<Eigen::MatrixXd> h;
  for (int j = p_ - 1; j >= 0; --j) h.push_back(Dp_.block((p_ - 1) * ny_, j * nf_, ny_, nf_));
  return h;
}

double HankelToeplitzModel::free_run_radius() const {
  return Eigen::EigenSolver<Eigen::MatrixXd>(Xi_, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace elevsim
