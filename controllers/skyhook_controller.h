#pragma once
// Skyhook damping, the feedback of commercial active roller guides: the car's
// absolute lateral velocity and tilt rate, estimated from its accelerometers by
// leaky integrators, are fed back as a force and a moment that act like dampers
// to a fixed "sky":
//   a_x = a_com + g theta            (the accelerometer reads -g sin(theta))
//   alpha = (a_floor - a_com) / h_f  (the accelerometer pair, h_f the floor height)
//   v' = a_x - v / tau,  w' = alpha - w / tau      (leaky integrators)
//   F = -c_x v,  M = -c_theta w,  u = T [F; M],  T = G'(G G')^{-1}, G = [1 1 1 1; h_1 .. h_4]
// and each u_i limited to its rating, the direction of u kept. The leak
// (corner 1/(2 pi tau)) keeps the accelerometers' offset and drift from
// integrating into a velocity; well above it the estimate is the velocity.

#include <Eigen/Dense>

#include "controllers/car_parameters.h"
#include "controllers/controller.h"

namespace elevsim {

struct SkyhookOptions {
  double c_x = 1.2e4;      // skyhook damping of translation c_x (N s/m): about 0.3 of critical at 1.5 Hz
  double c_theta = 2.4e4;  // skyhook damping of tilt c_theta (N m s/rad)
  double tau_s = 1.0;      // leaky integrator time constant tau (s)
  double g = 9.81;         // gravity, for the accelerometers' tilt reading (m/s^2)

  // throws std::invalid_argument naming the field and its unit
  void validate() const;
};

class SkyhookController final : public Controller {
 public:
  SkyhookController(const CarParameters& p, double control_period_s, const SkyhookOptions& opt = {});
  std::string name() const override { return "skyhook"; }
  std::string sensors_used() const override {
    return "a_com, a_floor (accelerometers), theta (tilt, for the accelerometers' gravity reading)";
  }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;

  // the estimates: absolute lateral velocity (m/s) and tilt rate (rad/s)
  double velocity_estimate() const { return v_; }
  double tilt_rate_estimate() const { return w_; }
  const SkyhookOptions& options() const { return opt_; }

 private:
  SkyhookOptions opt_;
  double floor_height_;
  std::array<double, kShoes> u_max_{};
  double decay_, gain_;  // one step of the leaky integrator: x <- decay x + gain input
  Eigen::Matrix<double, 4, 2> T_;
  double v_ = 0, w_ = 0;
  Eigen::Vector4d u_ = Eigen::Vector4d::Zero();
};

}  // namespace elevsim
