#pragma once
// A state-space realisation of a lifted (Eq. 15) model, for a controller that
// needs one: IM-SMC designed on the paper's own identified model
// (--smc-model eq15, docs/identification.md).
//
// The lifted model's free run from rest gives its impulse responses (an
// impulse at the start of a block; the block-recursive model is periodic in
// the sample within a block, and this takes its first phase). The
// Eigensystem Realisation Algorithm (Ho-Kalman) then realises them:
//   H0 = [h_{i+j+1}], H1 = [h_{i+j+2}] (i, j < r),  H0 = U S V^T (rank n),
//   A = S^-1/2 U^T H1 V S^-1/2,  B = (S^1/2 V^T)(:, 1:nf),  C = (U S^1/2)(1:ny, :),  D = h_0,
// on inputs and outputs scaled by `input_scale`, `output_scale` (their RMS), so
// that forces (N) and rail displacements (m) weigh alike. Unstable poles are
// reflected into the unit circle.

#include "controllers/identification/hankel_toeplitz_model.h"

namespace elevsim {

struct LiftedRealisationOptions {
  int order = 12;           // state dimension n
  int hankel_blocks = 200;  // r: the Hankel matrices span 2 r samples
};

struct LiftedRealisation {
  DiscreteStateSpace model;
  Eigen::VectorXd singular_values;  // of H0 (scaled)
  int reflected_poles = 0;
};

LiftedRealisation realise_lifted(const HankelToeplitzModel& lifted, double dt, const Eigen::VectorXd& input_scale,
                                 const Eigen::VectorXd& output_scale, const LiftedRealisationOptions& opt = {});

}  // namespace elevsim
