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

// An identification whose outputs are block means of r samples, delta apart,
// over each sample time T = r delta (elevsim identify): y_mean(k) = C M x(k),
// M = (1/r) sum_{q<r} exp(Ac q delta), so the point-sampled output matrix is
// C M^{-1} (docs/control.md). Returns cm with that C; r = round(T / subsample_s).
ContinuousModel with_point_sampled_outputs(ContinuousModel cm, double sample_time_s, double subsample_s);

}  // namespace elevsim
