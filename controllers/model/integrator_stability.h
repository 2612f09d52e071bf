#pragma once
// Whether an explicit integrator can be stable at a timestep h on a linear
// system x' = A x: every eigenvalue s of A must put z = s h inside the
// integrator's stability region. For the classical fourth-order Runge-Kutta
// method that is |R(z)| <= 1 with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (on the
// imaginary axis |z| <= 2 sqrt(2)); for the semi-implicit (symplectic) Euler
// method MuJoCo uses, an undamped mode of angular frequency w needs w h < 2.

#include <Eigen/Dense>
#include <complex>

namespace elevsim {

enum class Integrator { Rk4, SemiImplicitEuler };

// |R(z)| of one RK4 step for the test equation x' = s x, z = s h
double rk4_amplification(std::complex<double> z);

struct StabilityCheck {
  bool stable = true;
  double stiffest_hz = 0;       // the highest natural frequency |s| / 2 pi of A (Hz)
  double limit_hz = 0;          // the highest undamped frequency the method is stable at, at h (Hz)
  double worst_margin = 0;      // RK4: max |R(s h)| - 1 over the eigenvalues; Euler: max |s| h - 2
  double largest_stable_h = 0;  // the longest timestep that is stable for every mode (s)
};

// throws std::invalid_argument for a non-square A or h <= 0
StabilityCheck check_integrator_stability(const Eigen::MatrixXd& A, double h, Integrator method);

}  // namespace elevsim
