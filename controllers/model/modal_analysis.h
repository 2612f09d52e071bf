#pragma once
// Natural frequencies and damping ratios from the eigenvalues of a
// continuous-time system matrix (or of a discrete one, mapped by s = ln(z)/dt).

#include <Eigen/Dense>
#include <vector>

namespace elevsim {

struct Mode {
  double frequency_hz;  // undamped natural frequency |s| / 2 pi (Hz)
  double zeta;          // damping ratio -Re(s) / |s|
};

// modes sorted by frequency; eigenvalues in complex-conjugate pairs give one mode,
// real eigenvalues are paired in order of magnitude (overdamped modes)
std::vector<Mode> modes_from_eigenvalues(const Eigen::VectorXcd& s);
std::vector<Mode> continuous_modes(const Eigen::MatrixXd& A);
std::vector<Mode> discrete_modes(const Eigen::MatrixXd& Ad, double dt);

}  // namespace elevsim
