#include "controllers/skyhook_controller.h"

#include <cmath>
#include <stdexcept>

#include "controllers/lqg_controller.h"

namespace elevsim {

void SkyhookOptions::validate() const {
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("skyhook: ") + what);
  };
  need(std::isfinite(c_x) && c_x >= 0, "c_x must be zero or positive (N s/m)");
  need(std::isfinite(c_theta) && c_theta >= 0, "c_theta must be zero or positive (N m s/rad)");
  need(std::isfinite(tau_s) && tau_s > 0, "tau_s must be positive (s)");
  need(std::isfinite(g) && g >= 0, "g must be zero or positive (m/s^2)");
}

SkyhookController::SkyhookController(const CarParameters& p, double dt, const SkyhookOptions& opt)
    : opt_(opt), floor_height_(p.floor_height), u_max_(p.u_max) {
  opt.validate();
  if (!(dt > 0)) throw std::invalid_argument("skyhook: the control period must be positive (s)");
  if (!(std::abs(p.floor_height) > 0))
    throw std::invalid_argument("skyhook: the floor accelerometer must sit away from the centre of mass");
  // the leaky integrator x' = input - x / tau, exact over one period for an input held
  decay_ = std::exp(-dt / opt.tau_s);
  gain_ = opt.tau_s * (1 - decay_);
  Eigen::Matrix<double, 2, 4> G;
  G << 1, 1, 1, 1, p.h[0], p.h[1], p.h[2], p.h[3];
  T_ = G.transpose() * (G * G.transpose()).inverse();
}

void SkyhookController::reset() {
  v_ = w_ = 0;
  u_.setZero();
}

void SkyhookController::compute(const Measurement& y, Forces& u) {
  const double a_x = y.a_com + opt_.g * y.theta;               // lateral acceleration at the centre of mass
  const double alpha = (y.a_floor - y.a_com) / floor_height_;  // tilt acceleration (the gravity reading cancels)
  v_ = decay_ * v_ + gain_ * a_x;
  w_ = decay_ * w_ + gain_ * alpha;
  u_ = T_ * Eigen::Vector2d(-opt_.c_x * v_, -opt_.c_theta * w_);
  limit_forces(u_, u_max_);
  for (int i = 0; i < kShoes; ++i) u[i] = u_(i);
}

}  // namespace elevsim
