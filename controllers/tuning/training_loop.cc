#include "controllers/tuning/training_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "controllers/sensor_chain.h"

namespace elevsim {

double controller_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, Controller& c,
                                const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed,
                                double warmup_s) {
  const int nz = dm.states();
  const bool lag = nz > dm.plant_states;
  // y = [a_com, a_floor, theta, theta', gap_1..4] (control_design_model.h)
  const Eigen::VectorXd sd = sample_noise_sd(noise, dm.dt);
  std::mt19937_64 rng(noise_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nz), y(kSensors), u = Eigen::VectorXd::Zero(kShoes);
  Measurement m;
  Forces f{};
  c.reset();
  const long first = std::lround(warmup_s / dm.dt);
  double sum_a2 = 0, excess = 0;
  long count = 0;
  // the sensors as the host delivers them: the coupling and the low-passes, then the noise
  SensorChain chain(noise.response, dm.dt, kGravity);
  // and each sensor's offset, drawn once, as the host draws them
  const SensorOffsets offsets = SensorOffsets::draw(noise.bias, noise_seed);
  for (long s = 0; s < R.rows(); ++s) {
    y = dm.C * z + dm.Du * u;
    if (dm.Dr.size()) y += dm.Dr * R.row(s).transpose();
    m.t = s * dm.dt;
    m.a_com = y(0);
    m.a_floor = y(1);
    m.theta = y(2);
    m.theta_dot = y(3);
    for (int i = 0; i < kShoes; ++i) {
      m.gap[i] = y(4 + i);
      m.force[i] = lag ? z(dm.plant_states + i) : u(i);
    }
    chain.apply(m);
    offsets.add_to(m);
    m.a_com += sd(0) * normal(rng);
    m.a_floor += sd(1) * normal(rng);
    m.theta += sd(2) * normal(rng);
    m.theta_dot += sd(3) * normal(rng);
    for (int i = 0; i < kShoes; ++i) m.gap[i] += sd(4 + i) * normal(rng);
    m.a_com_2 = m.a_com;
    m.a_floor_2 = m.a_floor;
    if (dm.analytic_states)  // the true state in the analytic coordinates (an identified model has its own)
      for (int i = 0; i < 12; ++i) m.truth_state[i] = z(i);
    for (int i = 0; i < 8; ++i) m.truth_rail[i] = m.rail_map[i] = R(s, i);
    c.compute(m, f);
    for (int i = 0; i < kShoes; ++i) {
      u(i) = f[i];
      if (std::abs(u(i)) > u_max[i]) excess += std::pow((std::abs(u(i)) - u_max[i]) / u_max[i], 2);
    }
    limit_forces(u, u_max);
    if (s >= first) {
      double a = dm.Cp.row(0).dot(z) + dm.Dp.row(0).dot(u);  // x_c''
      if (dm.Dpr.size()) a += dm.Dpr.row(0).dot(R.row(s));
      sum_a2 += a * a;
      ++count;
    }
    z = dm.A * z + dm.Bu * u + dm.Br * R.row(s).transpose();
    const double x_c = dm.Cp.row(2).dot(z);
    if (!std::isfinite(x_c) || std::abs(x_c) > 1) return std::numeric_limits<double>::infinity();
  }
  const double rms = std::sqrt(sum_a2 / std::max<long>(1, count));
  return rms * (1 + 10 * excess / std::max<long>(1, R.rows()));
}

}  // namespace elevsim
