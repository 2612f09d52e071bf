#include "controllers/model/transmission_zeros.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace elevsim {

std::vector<ContinuousZero> transmission_zeros(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                               const Eigen::MatrixXd& C, double dt_s) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || C.cols() != n || C.rows() != m || !(dt_s > 0))
    throw std::invalid_argument("transmission_zeros: a square system (as many outputs as inputs) and dt > 0");
  const Eigen::MatrixXd CB = C * B;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(CB);
  if (!lu.isInvertible()) throw std::invalid_argument("transmission_zeros: C B is singular");
  // s held at zero: v = -(C B)^-1 C A x, so x(k+1) = (I - B (C B)^-1 C) A x
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n) - B * lu.solve(C);
  const Eigen::VectorXcd ev = (P * A).eigenvalues();
  // the m eigenvalues at 0 are the directions s itself takes (C P = 0): not zeros
  const double tiny = 1e-9 * std::max(1.0, A.norm());
  std::vector<ContinuousZero> zeros;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (std::abs(ev(i)) < tiny || ev(i).imag() < 0) continue;
    const std::complex<double> s = std::log(ev(i)) / dt_s;
    zeros.push_back({std::abs(s) / (2 * M_PI), std::abs(s) > 0 ? -s.real() / std::abs(s) : 0.0});
  }
  std::sort(zeros.begin(), zeros.end(),
            [](const ContinuousZero& a, const ContinuousZero& b) { return a.frequency_hz < b.frequency_hz; });
  return zeros;
}

}  // namespace elevsim
