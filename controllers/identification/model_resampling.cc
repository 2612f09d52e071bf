#include "controllers/identification/model_resampling.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

#include "controllers/model/discretization.h"

namespace elevsim {

ContinuousModel to_continuous(const DiscreteStateSpace& ss) {
  const int n = static_cast<int>(ss.A.rows()), m = static_cast<int>(ss.B.cols());
  const Eigen::VectorXcd ev = ss.A.eigenvalues();
  for (int i = 0; i < n; ++i)
    if (std::abs(ev(i)) < 1e-9 || (std::abs(ev(i).imag()) < 1e-12 && ev(i).real() < 0))
      throw std::runtime_error("the identified model has a pole at or left of 0 (" + std::to_string(ev(i).real()) +
                               "): it has no continuous-time equivalent at its sample time");
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n + m, n + m);
  M.topLeftCorner(n, n) = ss.A;
  M.topRightCorner(n, m) = ss.B;
  const Eigen::MatrixXd L = M.log() / ss.dt;
  ContinuousModel c;
  c.Ac = L.topLeftCorner(n, n);
  c.Bc = L.topRightCorner(n, m);
  c.C = ss.C;
  c.D = ss.D;
  return c;
}

DiscreteStateSpace resample(const DiscreteStateSpace& ss, double dt) {
  if (std::abs(dt - ss.dt) <= 1e-12 * ss.dt) return ss;
  const ContinuousModel c = to_continuous(ss);
  const ZohSystem z = discretize_zoh(c.Ac, c.Bc, dt);
  DiscreteStateSpace out;
  out.A = z.Ad;
  out.B = z.Bd;
  out.C = ss.C;
  out.D = ss.D;
  out.dt = dt;
  return out;
}

ContinuousModel with_point_sampled_outputs(ContinuousModel cm, double sample_time_s, double subsample_s) {
  const int nn = static_cast<int>(cm.Ac.rows());
  const int r = std::max(1, static_cast<int>(std::lround(sample_time_s / subsample_s)));
  const Eigen::MatrixXd step = (cm.Ac * (sample_time_s / r)).exp();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nn, nn), P = Eigen::MatrixXd::Identity(nn, nn);
  for (int q = 0; q < r; ++q) {
    M += P;
    P = step * P;
  }
  cm.C = cm.C * (M / r).inverse();
  return cm;
}

}  // namespace elevsim
