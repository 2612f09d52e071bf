#include "controllers/ga_lqr_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>


namespace elevsim {

double lqg_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, const LqrWeights& w,
                         const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s) {
  Eigen::MatrixXd K, L;
  try {
    K = design_lqr(dm, w);
    L = design_kalman(dm, noise);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  const int nz = dm.states();
  const double k = std::sqrt(0.5 / dm.dt);
  Eigen::VectorXd sd(kSensors);
  sd << noise.accel, noise.accel, noise.tilt, noise.rate, noise.gap, noise.gap, noise.gap, noise.gap;
  sd *= k;
  std::mt19937_64 rng(noise_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nz), zh = Eigen::VectorXd::Zero(nz), zp(nz), y(kSensors),
                  u = Eigen::VectorXd::Zero(kShoes);
  const long first = std::lround(warmup_s / dm.dt);
  double sum_a2 = 0, excess = 0;
  long count = 0;
  for (long s = 0; s < R.rows(); ++s) {
    // sensors of the true (design) model, with noise
    y = dm.C * z + dm.Du * u;
    for (int i = 0; i < kSensors; ++i) y(i) += sd(i) * normal(rng);
    zp = zh + L * (y - dm.C * zh - dm.Du * u);
    u = -K * zp;
    for (int i = 0; i < kShoes; ++i)
      if (std::abs(u(i)) > u_max[i]) excess += std::pow((std::abs(u(i)) - u_max[i]) / u_max[i], 2);
    limit_forces(u, u_max);
    if (s >= first) {
      const double a = dm.Cp.row(0).dot(z) + dm.Dp.row(0).dot(u);  // x_c''
      sum_a2 += a * a;
      ++count;
    }
    zh = dm.A * zp + dm.Bu * u;
    z = dm.A * z + dm.Bu * u + dm.Br * R.row(s).transpose();
    const double x_c = dm.Cp.row(2).dot(z);  // the car's displacement, in any model's coordinates
    if (!std::isfinite(x_c) || std::abs(x_c) > 1) return std::numeric_limits<double>::infinity();
  }
  const double rms = std::sqrt(sum_a2 / std::max<long>(1, count));
  // penalty: mean squared excess over the limit, relative to the limit
  return rms * (1 + 10 * excess / std::max<long>(1, R.rows()));
}

namespace {

LqrWeights weights_from(const std::vector<double>& x) {
  LqrWeights w;
  for (int i = 0; i < kPerformance; ++i) w.q[i] = std::pow(10.0, x[i]);
  w.r = std::pow(10.0, x[kPerformance]);
  return w;
}

}  // namespace

GaResult tune_lqr_weights(const DesignModel& dm, const std::array<double, kShoes>& u_max, const NoiseModel& noise,
                          const Eigen::MatrixXd& R, const GaOptions& opt) {
  std::vector<double> lo(kPerformance + 1, opt.log10_q_min), hi(kPerformance + 1, opt.log10_q_max);
  lo[kPerformance] = opt.log10_r_min;
  hi[kPerformance] = opt.log10_r_max;
  // the hand weights join the first generation
  const LqrWeights hand;
  std::vector<double> x0(kPerformance + 1);
  for (int i = 0; i < kPerformance; ++i) x0[i] = std::log10(std::max(hand.q[i], std::pow(10.0, opt.log10_q_min)));
  x0[kPerformance] = std::log10(hand.r);
  const auto cost = [&](const std::vector<double>& x) {
    return lqg_training_cost(dm, u_max, weights_from(x), noise, R, opt.seed + 101, opt.warmup_s);
  };
  const GaSearchResult g = ga_search(cost, lo, hi, x0, opt, "elevsim LQR weights");
  GaResult res;
  res.weights = weights_from(g.x);
  res.cost = g.cost;
  res.initial_cost = g.initial_cost;
  res.evaluations = g.evaluations;
  return res;
}

}  // namespace elevsim
