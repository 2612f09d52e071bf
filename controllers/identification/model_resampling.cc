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
  return zoh_sampled(to_continuous(ss), dt);
}

DiscreteStateSpace zoh_sampled(const ContinuousModel& c, double dt) {
  const ZohSystem z = discretize_zoh(c.Ac, c.Bc, dt);
  DiscreteStateSpace out;
  out.A = z.Ad;
  out.B = z.Bd;
  out.C = c.C;
  out.D = c.D;
  out.dt = dt;
  return out;
}

BlockMeanReading block_mean_reading(const ContinuousModel& cm, double sample_time_s, double subsample_s) {
  const int nn = static_cast<int>(cm.Ac.rows()), m = static_cast<int>(cm.Bc.cols());
  const int r = std::max(1, static_cast<int>(std::lround(sample_time_s / subsample_s)));
  const double delta = sample_time_s / r;
  // exp([Ac Bc; 0 0] tau) = [exp(Ac tau) Gamma(tau) Bc; 0 I]
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nn + m, nn + m);
  G.topLeftCorner(nn, nn) = cm.Ac;
  G.topRightCorner(nn, m) = cm.Bc;
  const Eigen::MatrixXd step = (G * delta).exp();
  Eigen::MatrixXd P = (G * (delta / 2)).exp();  // at tau_0 = delta / 2
  BlockMeanReading b{Eigen::MatrixXd::Zero(nn, nn), Eigen::MatrixXd::Zero(nn, m)};
  for (int q = 0; q < r; ++q) {
    b.M += P.topLeftCorner(nn, nn);
    b.S += P.topRightCorner(nn, m);
    P = step * P;  // tau_{q+1} = tau_q + delta
  }
  b.M /= r;
  b.S /= r;
  return b;
}

ContinuousModel with_point_sampled_outputs(ContinuousModel cm, double sample_time_s, double subsample_s) {
  const BlockMeanReading b = block_mean_reading(cm, sample_time_s, subsample_s);
  cm.C = cm.C * b.M.inverse();
  cm.D = cm.D - cm.C * b.S;
  return cm;
}

}  // namespace elevsim
