#include "controllers/laws/skyhook_controller.h"

#include <cmath>
#include <stdexcept>

#include "controllers/laws/lqg_controller.h"
#include "controllers/laws/skyhook_gains.h"

namespace elevsim {

void SkyhookOptions::validate() const {
  for (const SkyhookGain& k : skyhook_gains()) {
    const std::string bad = k.check(this->*k.member);
    if (!bad.empty()) throw std::invalid_argument("skyhook: " + k.key + " " + bad);
  }
  if (!(std::isfinite(g) && g >= 0)) throw std::invalid_argument("skyhook: g must be zero or positive (m/s^2)");
  if (!(std::isfinite(washout_s) && washout_s >= 0))
    throw std::invalid_argument("skyhook: washout_s must be zero or positive (s)");
}

SkyhookController::SkyhookController(const CarParameters& p, double dt, const SkyhookOptions& opt, std::string name)
    : opt_(opt), name_(std::move(name)), floor_height_(p.floor_height), u_max_(p.u_max) {
  opt.validate();
  if (!(dt > 0)) throw std::invalid_argument("skyhook: the control period must be positive (s)");
  if (!(std::abs(p.floor_height) > 0))
    throw std::invalid_argument("skyhook: the floor accelerometer must sit away from the centre of mass");
  // the leaky integrator x' = input - x / tau, exact over one period for an input held
  decay_ = std::exp(-dt / opt.tau_s);
  gain_ = opt.tau_s * (1 - decay_);
  tilt_ = ComplementaryTilt(opt.tilt_tau_s, dt);
  if (opt.washout_s > 0) washout_decay_ = std::exp(-dt / opt.washout_s);
  Eigen::Matrix<double, 2, 4> G;
  G << 1, 1, 1, 1, p.h[0], p.h[1], p.h[2], p.h[3];
  T_ = G.transpose() * (G * G.transpose()).inverse();
}

std::string SkyhookController::sensors_used() const {
  if (opt_.tilt_tau_s > 0)
    return "a_com, a_floor (accelerometers), theta_dot (rate gyro) and theta (tilt, below the complementary "
           "corner), for the accelerometers' gravity reading";
  return "a_com, a_floor (accelerometers), theta (tilt, for the accelerometers' gravity reading)";
}

void SkyhookController::reset() {
  v_ = w_ = 0;
  mean_a_ = mean_alpha_ = 0;
  tilt_.reset();
  u_.setZero();
}

void SkyhookController::compute(const Measurement& y, Forces& u) {
  const bool first = !tilt_.started();
  const double theta = tilt_.update(y.theta, y.theta_dot);
  double a_x = y.a_com + opt_.g * theta;                 // lateral acceleration at the centre of mass
  double alpha = (y.a_floor - y.a_com) / floor_height_;  // tilt acceleration (the gravity reading cancels)
  if (opt_.washout_s > 0) {                              // less their slow means, which start at the first reading
    mean_a_ = first ? a_x : washout_decay_ * mean_a_ + (1 - washout_decay_) * a_x;
    mean_alpha_ = first ? alpha : washout_decay_ * mean_alpha_ + (1 - washout_decay_) * alpha;
    a_x -= mean_a_;
    alpha -= mean_alpha_;
  }
  v_ = decay_ * v_ + gain_ * a_x;
  w_ = decay_ * w_ + gain_ * alpha;
  u_ = T_ * Eigen::Vector2d(-opt_.c_x * v_, -opt_.c_theta * w_);
  limit_forces(u_, u_max_);
  for (int i = 0; i < kShoes; ++i) u[i] = u_(i);
}

}  // namespace elevsim
