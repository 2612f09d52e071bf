#pragma once
// A discrete model identified at one sample time, used at another (the
// identification runs at 5 ms, the controller at 1 ms). For zero-order hold,
//   exp([Ac Bc; 0 0] T) = [A B; 0 I],
// so [Ac Bc] = log([A B; 0 I]) / T (principal logarithm), and the model at dt is
// exp([Ac Bc; 0 0] dt). C and D do not change.

#include "controllers/hankel_toeplitz_model.h"

namespace elevsim {

struct ContinuousModel {
  Eigen::MatrixXd Ac, Bc, C, D;
};

// throws std::runtime_error when A has an eigenvalue on the negative real axis
// or at 0 (no real principal logarithm: the sample time is too long for the model)
ContinuousModel to_continuous(const DiscreteStateSpace& ss);
DiscreteStateSpace resample(const DiscreteStateSpace& ss, double dt);

}  // namespace elevsim
