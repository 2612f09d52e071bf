#pragma once
// Identification of the car's response from sampled inputs F (N x nf) and
// outputs Y (N x ny), sample time dt. Two estimators, reported side by side:
//
//  1. identify_lifted_ls: the paper's Eq. (15), least squares of the lifted
//     Hankel-Toeplitz model, solved block row by block row (so that D_p stays
//     causal, lower block-triangular) by a column-pivoting QR factorisation,
//     never by inverting u_p u_p^T. An equation-error method: biased by output
//     noise.
//  2. identify_realisation: against that bias. The subspace method PO-MOESP
//     (past inputs and outputs as instruments, uncorrelated with the future
//     output noise) gives A and C from the extended observability matrix; B, D
//     and the initial state are then fitted by linear least squares on the
//     free-run (output-error) residual, which output noise does not bias.
//     Unstable poles, if any, are reflected into the unit circle.
// Data are scaled to unit RMS per channel inside; results are in the data's units.

#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/identification/hankel_toeplitz_model.h"

namespace elevsim {

struct IdentificationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LiftedLsOptions {
  int p = 6;           // horizon p (samples); p * ny >= n for the deadbeat M
  double ridge = 0.0;  // Tikhonov term on the scaled regressor (0: none)
};

HankelToeplitzModel identify_lifted_ls(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y,
                                       const std::vector<std::string>& input_names, const LiftedLsOptions& opt);

struct RealisationOptions {
  int hankel_blocks = 20;  // block rows i of the past and future Hankel matrices (i ny > n)
  int order = 0;           // state dimension n; 0: at the largest drop of the singular values
                           // (8 for the car seen from its body: two roller modes are unobservable)
};

struct Realisation {
  DiscreteStateSpace model;
  Eigen::VectorXd singular_values;  // of the PO-MOESP projection (scaled data): the order's evidence
  int reflected_poles = 0;          // unstable poles moved into the unit circle
};

Realisation identify_realisation(const Eigen::MatrixXd& F, const Eigen::MatrixXd& Y, double dt,
                                 const std::vector<std::string>& input_names, const RealisationOptions& opt);

// 100 (1 - |y - yhat| / |y - mean(y)|) per column (MATLAB compare's fit)
Eigen::VectorXd fit_percent(const Eigen::MatrixXd& Y, const Eigen::MatrixXd& Yhat);

// throws IdentificationError naming the inputs that are constant or linearly
// dependent on others (no excitation of their own)
void check_excitation(const Eigen::MatrixXd& F, const std::vector<std::string>& input_names);

}  // namespace elevsim
