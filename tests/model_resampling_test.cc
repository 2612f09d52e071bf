// A model identified from block means, read as point samples
// (controllers/identification/model_resampling.h, with_point_sampled_outputs):
// checked against a continuous system simulated by RK4 at a fine step, an
// independent computation of what each block mean of its outputs holds, and
// against the same system identified from its own block-mean record.
#include "controllers/identification/model_resampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "controllers/identification/lifted_identification.h"
#include "controllers/identification/realisation_coordinates.h"
#include "controllers/model/discretization.h"

namespace elevsim {
namespace {

// a damped oscillator of 4 Hz with a force in: outputs the position (no
// feedthrough) and the acceleration (feedthrough 1/m), like the car's rows
struct Oscillator {
  Eigen::MatrixXd A{2, 2}, B{2, 1}, C{2, 2}, D{2, 1};
  Oscillator() {
    const double m = 2, w = 2 * M_PI * 4, zeta = 0.08;
    A << 0, 1, -w * w, -2 * zeta * w;
    B << 0, 1 / m;
    C << 1, 0, -w * w, -2 * zeta * w;
    D << 0, 1 / m;
  }
  Eigen::Vector2d x_dot(const Eigen::Vector2d& x, double u) const { return A * x + B * u; }
  Eigen::Vector2d y(const Eigen::Vector2d& x, double u) const { return C * x + D * u; }
};

// RK4 at h from x over t in [0, span] with the input u(t)
template <class Input>
Eigen::Vector2d rk4(const Oscillator& s, Eigen::Vector2d x, double t0, double span, Input u, int steps) {
  const double h = span / steps;
  for (int i = 0; i < steps; ++i) {
    const double t = t0 + i * h;
    const Eigen::Vector2d k1 = s.x_dot(x, u(t)), k2 = s.x_dot(x + h / 2 * k1, u(t + h / 2)),
                          k3 = s.x_dot(x + h / 2 * k2, u(t + h / 2)), k4 = s.x_dot(x + h * k3, u(t + h));
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(WithPointSampledOutputs, RecoversTheContinuousOutputsFromBlockMeansReadAtTheirMidpoints) {
  // one block of r = 5 samples delta apart, the state x0 at t_k, the input held
  // at u over [t_k, t_k + T], samples at t_k + (q + 1/2) delta: the block mean is
  // C_mean x0 + D_mean u, its columns found by simulation (x0 = e_i, u = 0 and
  // x0 = 0, u = 1). The model (exp(A T), Gamma(T) B, C_mean, D_mean) read as point
  // samples must give C and D back.
  const Oscillator s;
  const double delta = 1e-3, T = 5 * delta;
  const auto block_mean = [&](const Eigen::Vector2d& x0, double u) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero(), x = rk4(
                                                       s, x0, 0, delta / 2, [&](double) { return u; }, 200);
    for (int q = 0; q < 5; ++q) {
      sum += s.y(x, u);
      x = rk4(
          s, x, 0, delta, [&](double) { return u; }, 400);
    }
    return Eigen::Vector2d(sum / 5);
  };
  DiscreteStateSpace ss;
  const ZohSystem z = discretize_zoh(s.A, s.B, T);
  ss.A = z.Ad;
  ss.B = z.Bd;
  ss.C.resize(2, 2);
  ss.C << block_mean({1, 0}, 0), block_mean({0, 1}, 0);
  ss.D = block_mean({0, 0}, 1);
  ss.dt = T;
  const ContinuousModel cm = with_point_sampled_outputs(to_continuous(ss), T, delta);
  EXPECT_LT((cm.C - s.C).norm() / s.C.norm(), 1e-9);
  EXPECT_LT((cm.D - s.D).norm() / s.D.norm(), 1e-9);
  // the block means themselves are off by what the reading undoes: the
  // acceleration's feedthrough by several per cent at 4 Hz and 5 ms
  EXPECT_GT((ss.D - s.D).norm() / s.D.norm(), 0.01);
}

TEST(WithPointSampledOutputs, TheOscillatorIdentifiedFromBlockMeansOfASmoothAndAHeldInputComesBack) {
  // the record at 1 kHz (point samples of u and y), block means of 5 on both
  // sides, identified; read at the midpoints the force column and the
  // acceleration's feedthrough are the oscillator's within 0.3 % (measured 0.1
  // and 0.21 %)
  const Oscillator s;
  const double delta = 1e-3;
  const int r = 5;
  const long samples = 60000;
  // a smooth input (three sines) plus a held one (a pseudo-random level held 20 ms)
  std::vector<double> level(samples / 20 + 2);
  uint64_t state = 12345;
  for (double& l : level) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    l = (state >> 63) ? 1.0 : -1.0;
  }
  const auto u = [&](double t) {
    const long hold = static_cast<long>(std::floor(t / 0.02 + 1e-9));
    return level[hold] + 0.6 * std::sin(2 * M_PI * 1.3 * t) + 0.4 * std::sin(2 * M_PI * 7.1 * t + 0.3) +
           0.3 * std::sin(2 * M_PI * 17.0 * t + 1.1);
  };
  Eigen::MatrixXd F(samples / r, 1), Y(samples / r, 2);
  F.setZero();
  Y.setZero();
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (long k = 0; k < samples; ++k) {
    const double t = k * delta;
    F(k / r, 0) += u(t) / r;
    Y.row(k / r) += s.y(x, u(t)).transpose() / r;
    x = rk4(s, x, t, delta, u, 20);
  }
  RealisationOptions o;
  o.order = 2;
  const Realisation real = identify_realisation(F, Y, r * delta, {"u"}, o);
  ASSERT_EQ(real.model.A.rows(), 2);
  const auto column_error = [&](const ContinuousModel& cm) {
    const RealisationComparison c =
        compare_realisations(s.A, s.B, s.C.topRows(1), cm.Ac, cm.Bc, cm.C.topRows(1), 2 * M_PI * 4);
    return c.input_columns(0);
  };
  const ContinuousModel mid = with_point_sampled_outputs(to_continuous(real.model), r * delta, delta);
  EXPECT_LT(column_error(mid), 3e-3);
  EXPECT_LT(std::abs(mid.D(1, 0) - s.D(1, 0)) / s.D(1, 0), 3e-3);
  // the feedthrough as identified (the block means' own) holds the
  // within-block response to the force too: measured 0.99 %, over 4 times the
  // midpoint reading's error
  const double identified_d = std::abs(to_continuous(real.model).D(1, 0) - s.D(1, 0)) / s.D(1, 0);
  EXPECT_GT(identified_d, 3 * std::abs(mid.D(1, 0) - s.D(1, 0)) / s.D(1, 0));
}

}  // namespace
}  // namespace elevsim
