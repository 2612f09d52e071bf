#pragma once
// The finite transmission zeros of a square discrete system x(k+1) = A x + B v,
// s = C x with C B invertible (relative degree one, as IM-SMC's sliding
// function is from its virtual force and moment): the nonzero eigenvalues of
//   (I - B (C B)^-1 C) A,
// the dynamics left when the input holds s at zero (the zero dynamics). A law
// that inverts the model to drive s leaves the closed loop with these poles
// (IM-SMC's equivalent control, Eq. 19, a regularised two-step inversion, with
// poles near them), so a zero pair the model puts on the wrong side of the unit
// circle is an oscillation the model's closed loop has and the car's may not
// (docs/control.md 5e).

#include <Eigen/Dense>
#include <vector>

namespace elevsim {

struct ContinuousZero {
  double frequency_hz = 0;  // |log(z)| / (2 pi dt)
  double damping = 0;       // -Re(log z) / |log z|: negative outside the unit circle
};

// the zeros with a non-negative imaginary part, one of each conjugate pair,
// as continuous frequencies and damping ratios at the sample time dt_s, by
// frequency; throws std::invalid_argument when the sizes do not fit or C B is singular
std::vector<ContinuousZero> transmission_zeros(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                               const Eigen::MatrixXd& C, double dt_s);

}  // namespace elevsim
