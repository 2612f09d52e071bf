#pragma once
// The p-step Hankel-Toeplitz model of the car (paper Eqs. 6-11):
//
//   Y_p(k) = Theta f_p(k-p) + Xi Y_p(k-p) + D_p f_p(k)
//
// with stacked windows f_p(k) = [f(k); ...; f(k+p-1)], Y_p(k) = [Y(k); ...; Y(k+p-1)].
// From X(k+p) = A^p X(k) + B_p f_p(k) and Y_p(k) = C_p X(k) + D_p f_p(k), a
// deadbeat matrix M with A^p + M C_p = 0 (it exists when the observability
// matrix C_p, p*ny x n, has rank n: p >= observability index) gives
//   Theta = C_p (B_p + M D_p),   Xi = -C_p M,
// D_p the lower block-triangular Toeplitz matrix of the Markov parameters
// D, CB, CAB, ..., CA^{p-2}B. See docs/identification.md.

#include <Eigen/Dense>
#include <vector>

namespace elevsim {

struct DiscreteStateSpace {
  Eigen::MatrixXd A, B, C, D;                                // x(k+1) = A x + B f,  y = C x + D f
  double dt = 0;                                             // sample time (s)
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& F) const;  // rows = samples, from x = 0
  // Markov parameters D, CB, CAB, ... (count of them)
  std::vector<Eigen::MatrixXd> markov(int count) const;
  // the observable part (same input-output map): x_o = T^T x with T an
  // orthonormal basis of the observability matrix's row space
  DiscreteStateSpace observable_part(double tol = 1e-10) const;
};

class HankelToeplitzModel {
 public:
  HankelToeplitzModel() = default;
  HankelToeplitzModel(int p, int nf, int ny, Eigen::MatrixXd Theta, Eigen::MatrixXd Xi, Eigen::MatrixXd Dp);

  // the exact lifted model of a state-space model (of its observable part);
  // throws if p is too short for C_p to have full column rank
  static HankelToeplitzModel from_state_space(const DiscreteStateSpace& ss, int p);

  int p() const { return p_; }
  int inputs() const { return nf_; }
  int outputs() const { return ny_; }
  const Eigen::MatrixXd& Theta() const { return Theta_; }  // p ny x p nf
  const Eigen::MatrixXd& Xi() const { return Xi_; }        // p ny x p ny
  const Eigen::MatrixXd& Dp() const { return Dp_; }        // p ny x p nf

  // Y_p(k) from f_p(k-p), Y_p(k-p), f_p(k) (Eq. 9)
  Eigen::VectorXd predict(const Eigen::VectorXd& f_past, const Eigen::VectorXd& y_past,
                          const Eigen::VectorXd& f_now) const;
  // free run from inputs alone, starting at rest; F rows = samples, nf columns
  Eigen::MatrixXd simulate(const Eigen::MatrixXd& F) const;
  // k-block-ahead prediction from measured outputs: the block Y_p(j) is
  // predicted from the measured Y_p(j - k p) by k recursive blocks
  Eigen::MatrixXd predict_ahead(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y, int k) const;
  // Markov parameters D, CB, ..., CA^{p-2}B from the last block row of D_p
  std::vector<Eigen::MatrixXd> markov() const;
  // spectral radius of Xi: the free run is stable when it is below 1
  double free_run_radius() const;

 private:
  int p_ = 0, nf_ = 0, ny_ = 0;
  Eigen::MatrixXd Theta_, Xi_, Dp_;
};

}  // namespace elevsim
