#pragma once
// A controller on the linear car (a DesignModel) driven by a white rail, for
// tests that judge a law without the engine: the controller reads the model's
// measurements (no noise, no low-pass), and an offset can be added to both
// accelerometers.

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>

#include "controllers/controller.h"
#include "controllers/model/control_design_model.h"

namespace elevsim::test {

struct LinearRun {
  double rms = 0;         // x_c'' over the last half of the run (m/s^2)
  double mean_force = 0;  // the largest |mean force| of a shoe over that half (N)
};

// `steps` control periods of pm driven by a white rail (1e-4 m per sample, its
// rate by differences, scaled by 0.05), from rest; infinite values for a loop
// that diverges
inline LinearRun linear_closed_loop(Controller& c, const DesignModel& pm, uint64_t seed, long steps,
                                    double offset_mps2 = 0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(pm.states()), u = Eigen::VectorXd::Zero(4), r(8), xr_prev(4);
  xr_prev.setZero();
  Measurement y;
  Forces f{};
  double ss = 0;
  long count = 0;
  Eigen::Vector4d force_sum = Eigen::Vector4d::Zero();
  c.reset();
  for (long k = 0; k < steps; ++k) {
    const Eigen::VectorXd ym = pm.C * z + pm.Du * u;
    y.a_com = ym(0) + offset_mps2, y.a_floor = ym(1) + offset_mps2, y.theta = ym(2), y.theta_dot = ym(3);
    for (int i = 0; i < 4; ++i) y.gap[i] = ym(4 + i);
    c.compute(y, f);
    for (int i = 0; i < 4; ++i) u(i) = f[i];
    for (int i = 0; i < 4; ++i) {
      r(i) = 1e-4 * n(rng);
      r(4 + i) = (r(i) - xr_prev(i)) / 1e-3 * 0.05;
      xr_prev(i) = r(i);
    }
    if (k >= steps / 2) {
      const double a = pm.Cp.row(0).dot(z) + pm.Dp.row(0).dot(u);
      ss += a * a;
      force_sum += u;
      ++count;
    }
    z = pm.A * z + pm.Bu * u + pm.Br * r;
    if (!std::isfinite(z(0)) || std::abs(z(0)) > 1) return {INFINITY, INFINITY};
  }
  return {std::sqrt(ss / count), force_sum.cwiseAbs().maxCoeff() / count};
}

// no force: the passive car in the loop above
class ZeroController final : public Controller {
 public:
  std::string name() const override { return "zero"; }
  std::string sensors_used() const override { return "none"; }
  void reset() override {}
  void compute(const Measurement&, Forces& u) override { u.fill(0); }
};

}  // namespace elevsim::test
