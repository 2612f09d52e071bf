#pragma once
// Skyhook damping, the feedback of commercial active roller guides: the car's
// absolute lateral velocity and tilt rate, estimated from its accelerometers by
// leaky integrators, are fed back as a force and a moment that act like dampers
// to a fixed "sky" (docs/control.md 5b):
//   theta^' = omega + (theta_i - theta^) / tau_c  (the tilt: the rate gyro omega,
//                                              the inclinometer theta_i below 1/(2 pi tau_c))
//   a_x = a_com + g theta^                    (the accelerometer reads -g sin(theta))
//   alpha = (a_floor - a_com) / h_f           (the accelerometer pair, h_f the floor height)
//   a_x, alpha less their means over washout_s (a first-order washout, started
//                                              at the first reading: the sensors' offsets)
//   v' = a_x - v / tau,  w' = alpha - w / tau (leaky integrators)
//   F = -c_x v,  M = -c_theta w,  u = T [F; M],  T = G'(G G')^{-1}, G = [1 1 1 1; h_1 .. h_4]
// and each u_i limited to its rating, the direction of u kept. The leak
// (corner 1/(2 pi tau)) keeps the accelerometers' offset and drift from
// integrating into a velocity; well above it the estimate is the velocity.
//
// Why the gyro: an inclinometer finds the vertical from the specific force, so
// it reads theta - a_lat/g, and a_com + g theta_i = a_lat - g theta + g theta - a_lat
// = 0: corrected by the inclinometer alone, the accelerometer loses the very
// acceleration it is there to measure. With the complementary tilt the
// corrected reading is a_x = a_lat tau_c s / (tau_c s + 1): the lateral
// acceleration high-passed at 1/(2 pi tau_c), the inclinometer's part only
// below it. tau_c = 0 is the inclinometer alone (the earlier correction).

#include <Eigen/Dense>

#include "controllers/controller.h"
#include "controllers/estimators/complementary_tilt.h"
#include "controllers/model/car_parameters.h"

namespace elevsim {

struct SkyhookOptions {
  double c_x = 1.2e4;       // skyhook damping of translation c_x (N s/m): about 0.3 of critical at 1.5 Hz
  double c_theta = 2.4e4;   // skyhook damping of tilt c_theta (N m s/rad)
  double tau_s = 1.0;       // leaky integrator time constant tau (s)
  double tilt_tau_s = 1.0;  // complementary tilt's time constant tau_c (s), corner 0.16 Hz; 0: the inclinometer alone
  double g = 9.81;          // gravity, for the accelerometers' tilt reading (m/s^2)
  // the washout that keeps the sensors' offsets (a constant a_x or alpha) out of
  // the integrators, whose leak alone would turn an offset b into a steady force
  // c_x tau b (s; 0: none)
  double washout_s = 10;

  // throws std::invalid_argument naming the field and its unit
  void validate() const;
};

class SkyhookController final : public Controller {
 public:
  SkyhookController(const CarParameters& p, double control_period_s, const SkyhookOptions& opt = {},
                    std::string name = "skyhook");
  std::string name() const override { return name_; }
  std::string sensors_used() const override;
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;

  // the estimates: absolute lateral velocity (m/s), tilt rate (rad/s) and the
  // tilt the gravity correction uses (rad)
  double velocity_estimate() const { return v_; }
  double tilt_rate_estimate() const { return w_; }
  double tilt_estimate() const { return tilt_.estimate(); }
  const SkyhookOptions& options() const { return opt_; }

 private:
  SkyhookOptions opt_;
  std::string name_;
  double floor_height_;
  std::array<double, kShoes> u_max_{};
  double decay_, gain_;     // one step of the leaky integrator: x <- decay x + gain input
  ComplementaryTilt tilt_;  // the gravity correction's tilt, from its first reading on
  Eigen::Matrix<double, 4, 2> T_;
  double v_ = 0, w_ = 0;
  double mean_a_ = 0, mean_alpha_ = 0, washout_decay_ = 1;  // the washout's means of a_x and alpha
  Eigen::Vector4d u_ = Eigen::Vector4d::Zero();
};

}  // namespace elevsim
