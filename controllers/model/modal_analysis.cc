#include "controllers/model/modal_analysis.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace elevsim {

std::vector<Mode> modes_from_eigenvalues(const Eigen::VectorXcd& s) {
  std::vector<Mode> out;
  std::vector<double> real_roots;
  for (int i = 0; i < s.size(); ++i) {
    const std::complex<double> l = s(i);
    if (l.imag() > 1e-9 * std::abs(l)) {
      out.push_back({std::abs(l) / (2 * std::numbers::pi), -l.real() / std::abs(l)});
    } else if (std::abs(l.imag()) <= 1e-9 * std::abs(l)) {
      real_roots.push_back(l.real());
    }
  }
  std::sort(real_roots.begin(), real_roots.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  for (size_t i = 0; i + 1 < real_roots.size(); i += 2) {
    // s^2 + 2 zeta w s + w^2 with roots a, b:  w^2 = a b,  2 zeta w = -(a + b)
    const double a = real_roots[i], b = real_roots[i + 1];
    const double w = std::sqrt(std::abs(a * b));
    out.push_back({w / (2 * std::numbers::pi), w > 0 ? -(a + b) / (2 * w) : 1.0});
  }
  std::sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) { return a.frequency_hz < b.frequency_hz; });
  return out;
}

std::vector<Mode> continuous_modes(const Eigen::MatrixXd& A) {
  return modes_from_eigenvalues(Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues());
}

std::vector<Mode> discrete_modes(const Eigen::MatrixXd& Ad, double dt) {
  Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(Ad, false).eigenvalues();
  for (int i = 0; i < z.size(); ++i) z(i) = std::log(z(i)) / dt;  // principal branch
  return modes_from_eigenvalues(z);
}

}  // namespace elevsim
