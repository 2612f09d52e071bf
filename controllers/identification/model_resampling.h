#pragma once
// A discrete model identified at one sample time, used at another (the
// identification runs at 5 ms, the controller at 1 ms). For zero-order hold,
//   exp([Ac Bc; 0 0] T) = [A B; 0 I],
// so [Ac Bc] = log([A B; 0 I]) / T (principal logarithm), and the model at dt is
// exp([Ac Bc; 0 0] dt). C and D do not change.

#include "controllers/identification/hankel_toeplitz_model.h"

namespace elevsim {

struct ContinuousModel {
  Eigen::MatrixXd Ac, Bc, C, D;
};

// throws std::runtime_error when A has an eigenvalue on the negative real axis
// or at 0 (no real principal logarithm: the sample time is too long for the model)
ContinuousModel to_continuous(const DiscreteStateSpace& ss);
DiscreteStateSpace resample(const DiscreteStateSpace& ss, double dt);
// c sampled at dt with its input held (zero-order hold): A, B exact; C, D as they are
DiscreteStateSpace zoh_sampled(const ContinuousModel& c, double dt);

// An identification whose inputs and outputs are both block means of the same
// r samples, delta apart, over each sample time T = r delta (elevsim identify).
// Each block mean is the midpoint rule of the signal's mean over the interval
// [t_k, t_k + T], t_k half a subsample before the block's first sample, so the
// model's zero-order hold x(k+1) = A x(k) + B u_mean(k) is right with x(k) the
// state at t_k, and its samples lie at tau_q = (q + 1/2) delta after it:
//   y_mean(k) = C M x(k) + (D + C S) u_mean(k),
//   M = (1/r) sum_{q<r} exp(Ac tau_q),   S = (1/r) sum_{q<r} Gamma(tau_q) Bc,
//   Gamma(tau) = integral_0^tau exp(Ac s) ds,
// the within-interval response to the held input adding to the feedthrough.
// The point-sampled model is C = C_mean M^{-1}, D = D_mean - C S (docs/identification.md,
// "A model in step with the car"). Returns cm with that C and D; r = round(T / subsample_s).
ContinuousModel with_point_sampled_outputs(ContinuousModel cm, double sample_time_s, double subsample_s);

// M and S above for cm's Ac and Bc: what turns a point-sampled row c and
// feedthrough d into the block means' c M and d + c S (a row or a column
// known in point form, added to a block-mean model: actuator_model_completion)
struct BlockMeanReading {
  Eigen::MatrixXd M, S;
};
BlockMeanReading block_mean_reading(const ContinuousModel& cm, double sample_time_s, double subsample_s);

}  // namespace elevsim
