#include "controllers/model/integrator_stability.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace elevsim {

double rk4_amplification(std::complex<double> z) {
  return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
}

namespace {

// max over the eigenvalues of the method's growth measure at step h (> 0: unstable)
double margin(const Eigen::VectorXcd& s, double h, Integrator method) {
  double worst = -1;
  for (const auto& e : s) {
    const double g = method == Integrator::Rk4 ? rk4_amplification(e * h) - 1.0 : std::abs(e) * h - 2.0;
    worst = std::max(worst, g);
  }
  return worst;
}

}  // namespace

StabilityCheck check_integrator_stability(const Eigen::MatrixXd& A, double h, Integrator method) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument("check_integrator_stability: A must be square and non-empty, is " +
                                std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  if (!(h > 0)) throw std::invalid_argument("check_integrator_stability: the timestep must be positive");
  const Eigen::VectorXcd s = A.eigenvalues();
  StabilityCheck c;
  for (const auto& e : s) c.stiffest_hz = std::max(c.stiffest_hz, std::abs(e) / (2 * std::numbers::pi));
  // the undamped limit: |z| = 2 sqrt(2) on RK4's imaginary axis, 2 for symplectic Euler
  const double z_max = method == Integrator::Rk4 ? 2 * std::numbers::sqrt2 : 2.0;
  c.limit_hz = z_max / (2 * std::numbers::pi * h);
  // a small tolerance: an undamped mode sits on |R| = 1 to rounding
  c.worst_margin = margin(s, h, method);
  c.stable = c.worst_margin <= 1e-12;
  // the longest stable step, by bisection on [0, h_hi] (the region is bounded)
  double lo = 0, hi = h;
  while (margin(s, hi, method) <= 1e-12 && hi < 1e6) lo = hi, hi *= 2;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (margin(s, mid, method) <= 1e-12 ? lo : hi) = mid;
  }
  c.largest_stable_h = lo;
  return c;
}

}  // namespace elevsim
