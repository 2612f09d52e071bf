#pragma once
// Discrete-time algebraic Riccati equation (DARE) by SLICOT SB02OD (deflating
// subspace of the symplectic pencil, generalised Schur form), and the gains
// derived from it: discrete LQR and the steady-state Kalman filter.
//
// Errors: std::invalid_argument for bad input (dimensions, non-finite or
// non-symmetric weights, R or V not positive definite); std::runtime_error when
// no stabilising solution is found (SB02OD's INFO in words, closed loop not
// stable, residual too large).

#include <Eigen/Dense>

namespace elevsim {

// X = A'XA - (A'XB + S)(R + B'XB)^{-1}(B'XA + S') + Q, the stabilising solution.
// The LQR problem it solves: minimise sum_k x'Qx + 2 x'S u + u'R u subject to
// x_{k+1} = A x_k + B u_k; the optimal law is u = -K x, the cost x_0' X x_0.
struct DareSolution {
  Eigen::MatrixXd X;                   // n x n, symmetric
  Eigen::MatrixXd K;                   // m x n, K = (R + B'XB)^{-1}(B'XA + S'); u = -K x stabilises A - BK
  double residual;                     // ||lhs - rhs||_F / max(1, ||X||_F)
  double rcond;                        // SB02OD's reciprocal condition estimate of U1 in X = U2 U1^{-1}
  Eigen::VectorXcd closed_loop_poles;  // eigenvalues of A - BK (all inside the unit circle)
};

// residual above which solve_dare throws (relative, see DareSolution::residual)
inline constexpr double kDareResidualTolerance = 1e-8;

// A n x n, B n x m, Q n x n symmetric, R m x m symmetric positive definite,
// S n x m cross weight (empty = 0).
DareSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                        const Eigen::MatrixXd& R, const Eigen::MatrixXd& S = {});

// x_{k+1} = A x_k + B u_k + w_k,  y_k = C x_k + v_k,  E[ww'] = W, E[vv'] = V,
// E[wv'] = S (the same tick's noises; S = 0: uncorrelated)
struct KalmanFilterGains {
  Eigen::MatrixXd P;   // steady-state prior covariance of x_k given y_0..y_{k-1}
  Eigen::MatrixXd L;   // measurement-update gain: x_{k|k} = x_{k|k-1} + L e_k, e_k = y_k - C x_{k|k-1}
  Eigen::MatrixXd Kp;  // predictor gain A L + M: x_{k+1|k} = A x_{k|k-1} + B u_k + Kp e_k
  // the process noise's estimate from the innovation, E[w_k | e_k] = M e_k,
  // M = S (C P C' + V)^{-1}: x_{k+1|k} = A x_{k|k} + B u_k + M e_k (zero for S = 0)
  Eigen::MatrixXd M;
};

// Via the dual DARE (A -> A', B -> C', Q -> W, R -> V, S -> S):
//   P = A P A' + W - (A P C' + S)(C P C' + V)^{-1}(A P C' + S)',  A - Kp C stable.
// A n x n, C p x n, W n x n symmetric, V p x p symmetric positive definite,
// S n x p (empty: 0).
KalmanFilterGains steady_state_kalman(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, const Eigen::MatrixXd& W,
                                      const Eigen::MatrixXd& V, const Eigen::MatrixXd& S = {});

}  // namespace elevsim
