#pragma once
// Discrete-time H-infinity output-feedback synthesis (SLICOT SB10DD, the
// method of Green and Limebeer, "Linear Robust Control", 1995) on a
// generalized plant with no feedthrough from the command to the measurement:
//   s(k+1) = A s + B1 w + B2 u
//   z      = C1 s + D11 w + D12 u      (weighted performance outputs)
//   y      = C2 s + D21 w              (measurements; D22 = 0)
// and the controller it returns,
//   x(k+1) = AK x + BK y,   u = CK x + DK y,
// which keeps the closed loop stable with ||T_zw||_inf < gamma.
// SB10DD needs (A, B2) stabilisable, (C2, A) detectable, D12 of full column
// rank, D21 of full row rank, and no invariant zero of either the control or
// the filtering problem on the unit circle; it says which one fails.

#include <Eigen/Dense>
#include <optional>

namespace elevsim {

struct GeneralizedPlant {
  Eigen::MatrixXd A, B1, B2, C1, C2, D11, D12, D21;
};

struct OutputFeedback {
  Eigen::MatrixXd AK, BK, CK, DK;
};

// the controller at this gamma, or nothing when no admissible controller
// reaches it: SB10DD's "gamma too small" and its two Riccati equations without
// a stabilising solution, a closed loop that is not stable, or one whose norm
// on a frequency grid (hinf_norm_on_grid, 400 points from 1e-6 cycles per
// sample) exceeds gamma, which SB10DD lets through near the optimum of a
// fast-sampled plant, where its Riccati equations are ill-conditioned; throws
// std::invalid_argument for a plant the method cannot take, naming the reason
std::optional<OutputFeedback> hinf_controller_at(const GeneralizedPlant& P, double gamma);

struct HinfSynthesis {
  OutputFeedback controller;
  double gamma = 0;          // the gamma it was computed at: factor x gamma_reached
  double gamma_reached = 0;  // the least gamma the bisection found admissible
  double gamma_refused = 0;  // the largest it found not admissible
};

// gamma_opt by bisection on log gamma to a relative width of rel_tol, then the
// controller at factor x the least admissible gamma (factor >= 1: a little
// above the optimum, where SB10DD's matrices are well conditioned); throws
// std::runtime_error when no gamma up to 1e8 is admissible
HinfSynthesis synthesise_hinf(const GeneralizedPlant& P, double factor, double rel_tol = 1e-3);

// the closed loop of the plant and the controller, in the same form
// (state [s; x], input w, output z)
struct ClosedLoop {
  Eigen::MatrixXd A, B, C, D;
};
ClosedLoop close_loop(const GeneralizedPlant& P, const OutputFeedback& K);

// the largest singular value of C (e^{j w dt} I - A)^{-1} B + D over
// frequencies (Hz) from f_lo to the Nyquist frequency 1 / (2 dt): a
// logarithmic grid of `points`, each local maximum then refined by golden
// section (an estimate from below, independent of the Riccati equations)
double hinf_norm_on_grid(const ClosedLoop& T, double dt, double f_lo = 0.01, int points = 800);

}  // namespace elevsim
