#pragma once
// Online estimate of the car's mass m_c and tilt inertia I_c, inside the control
// tick, from the sensors the car carries: what makes IM-SMC adaptive
// (--adapt on, docs/control.md "Adaptation").
//
// A change of load changes only the car body's rows of the model (paper Eq. 1):
//   m_c x_c''   = F = sum_i (k1_i gap_i + c1_i gap_i' + u_i)
//   I_c theta'' = M = sum_i h_i (k1_i gap_i + c1_i gap_i' + u_i)
// The roller rows, k1, c1 and h_i do not depend on the load. Measured: x_c'' =
// a_com + g theta (the accelerometer tilts with the car; theta from the rate
// gyro blended with the tilt sensor below 0.16 Hz, since an inclinometer reads
// theta - x_c''/g and would cancel x_c''), theta'' = (a_floor -
// a_com) / h_floor, the gaps, and the actuator forces u_i from their force
// sensors, sampled with the accelerometers. (The command through the lag model
// is not enough: the net force on a well-controlled car is a few newtons, the
// difference of spring and actuator forces of a hundred, and where in the
// period the accelerometer samples the lagging force matters at that scale:
// it made the mass 48% too high.) Each row is a one-parameter regression
//   x_c'' = rho_F (F / m0),  theta'' = rho_M (M / I0),  rho_F = m0 / m_c, rho_M = I0 / I_c,
// in the units of the model's car (m0, I0), so both parameters are 1 for it.
//
// Integral form: under good control the net force F is small, about m_c times
// the residual acceleration, and the gap rate it holds, differenced from noisy
// gaps, is as large as F itself: least squares of the equation as it stands is
// biased toward zero (errors in variables). Integrated over a window of W ticks,
//   m_c (v_c(k) - v_c(k-W)) = sum_i [k1_i int gap_i + c1_i (gap_i(k) - gap_i(k-W)) + int u_i],
// the gap rate drops out: the velocity change is the summed accelerometer, the
// damper term needs the gaps at the window's ends only, and the regressor's
// noise falls by two orders. The equation is kept in this form (the integrating
// filter (1 - z^-W)/(1 - z^-1) on both sides, a state-variable filter of
// continuous-time identification), smoothed by `passes` more moving averages on
// both sides, and solved by RLS with forgetting (recursive_least_squares).
//
// Feedback: the law acts on its accelerometers' noise, so that noise is in the
// forces of the same window, and a regression on those accelerometers is biased
// (by 6.5% in mass on the engine car). The estimator reads a second pair, whose
// noise the law never sees (Measurement::a_com_2, a_floor_2).
//
// Timing: the host samples every sensor at the tick; the integral over the
// period [k-1, k] is the trapezoid, the mean of the two ticks' samples of
// every quantity (gaps, forces, accelerations, tilt), so each term of the
// relation is integrated alike.
//
// update() allocates nothing.

#include <Eigen/Dense>
#include <array>

#include "controllers/controller.h"
#include "controllers/estimators/complementary_tilt.h"
#include "controllers/estimators/load_over_model.h"
#include "controllers/identification/recursive_least_squares.h"
#include "controllers/model/car_parameters.h"

namespace elevsim {

struct CarBodyEstimatorOptions {
  double memory_s = 2;  // forgetting factor lambda = 1 - dt / memory_s
  int window = 20;      // W (ticks) of the integral form
  int passes = 1;  // further moving averages of W ticks on both sides (against the sampling's errors at high frequency)
};

class CarBodyEstimator {
 public:
  // p: the running car's k1, c1, h_i and floor height (load-independent);
  // model_mass_kg, model_inertia_kgm2: the car the law's model describes (m0, I0)
  CarBodyEstimator(const CarParameters& p, double model_mass_kg, double model_inertia_kgm2, double control_period_s,
                   const CarBodyEstimatorOptions& opt = {});
  void reset();
  void update(const Measurement& y);  // one tick

  // the estimated car over the model car, m_c/m0 and I_c/I0 (1/rho_F, 1/rho_M;
  // {1, 1} until the data outweigh the prior)
  LoadOverModel load_over_model() const { return {1 / rho_(0), 1 / rho_(1)}; }
  // rho_F and rho_M are positive numbers: an estimate a law can be moved to (not
  // so without excitation)
  bool has_usable_estimate() const;
  // how much the regressions are excited: the RMS over the memory of their
  // regressors, the net force over m0 (m/s^2) and the net moment over I0
  // (rad/s^2), from the RLS covariance: P^-1 = sum lambda^i phi_i^2 + prior, so
  // RMS = sqrt((1 - lambda) / P). Under forgetting it falls when the net force
  // and moment fall away (a car at rest)
  std::array<double, 2> excitation() const;
  double mass_kg() const { return m0_ / rho_(0); }
  double inertia_kgm2() const { return I0_ / rho_(1); }
  long samples() const { return samples_; }

 private:
  CarBodyEstimatorOptions opt_;
  CarParameters p_;
  double m0_, I0_, dt_;
  RecursiveLeastSquares rls_f_, rls_m_;
  // state (fixed size)
  // the previous tick's samples (the trapezoid's other end)
  std::array<double, kShoes> gap_prev_{}, force_prev_{};
  double a_com_prev_ = 0, a_floor_prev_ = 0;
  static constexpr double kTiltTau_s = 1.0;  // the complementary tilt's tau_c (s), skyhook's
  ComplementaryTilt tilt_;                   // the tilt of x_c'' = a_com + g theta; its estimate is the last tick's
  bool have_prev_ = false;
  // per tick, the last kRing ticks: impulses of the force and moment without the
  // damper (k1 gap + u) T, the damper's gap sums sum_i c1_i gap_i and sum_i c1_i h_i gap_i,
  // the velocity and tilt-rate changes a T; and the window sums
  static constexpr int kRing = 128;
  struct Tick {
    double jf = 0, jm = 0, cf = 0, cm = 0, dv = 0, dw = 0;
  };
  std::array<Tick, kRing> ring_{};
  int head_ = 0;
  Tick sum_{};
  // moving averages over W ticks of (phi_F, phi_M, dv, dw), `passes` deep
  struct Boxcar {
    std::array<double, kRing> buf{};
    double sum = 0;
    long n = 0;
    double push(double x, int W);  // the mean of the last W values
  };
  static constexpr int kMaxPasses = 3;
  std::array<std::array<Boxcar, 4>, kMaxPasses> smooth_{};

  long samples_ = 0;
  Eigen::Vector2d rho_;  // (rho_F, rho_M) = (m0/m_c, I0/I_c): the regressions' parameters
  Eigen::Matrix<double, 1, 1> phi_, y_;
};

}  // namespace elevsim
