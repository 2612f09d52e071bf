#pragma once
// The car's tilt from the rate gyro, blended with the tilt sensor below the
// corner 1/(2 pi tau_c) (a complementary filter, docs/control.md 5b):
//   theta^' = omega + (theta_i - theta^) / tau_c,
// the integrator of the input omega + theta_i / tau_c, advanced exactly for
// inputs held over the period T:
//   theta^ <- d theta^ + (1 - d)(tau_c omega + theta_i),  d = exp(-T / tau_c).
// An inclinometer reads theta - x_c''/g; corrected by it alone, an
// accelerometer's a_com + g theta_i cancels x_c''. Blended, its error enters
// low-passed at the corner. The estimate starts at the first tilt reading;
// tau_c = 0 is the tilt sensor alone. Skyhook and the load estimator of
// --adapt read their tilt from it. Allocates nothing.

#include <cmath>
#include <stdexcept>

namespace elevsim {

class ComplementaryTilt {
 public:
  ComplementaryTilt() = default;
  ComplementaryTilt(double tau_s, double period_s) : tau_(tau_s) {
    if (!(tau_s >= 0) || !std::isfinite(tau_s) || !(period_s > 0))
      throw std::invalid_argument("a complementary tilt needs a finite tau_c >= 0 s and a period > 0 s");
    if (tau_s > 0) {
      decay_ = std::exp(-period_s / tau_s);
      gain_ = 1 - decay_;
    }
  }
  // the estimate at this sample, from the tilt sensor theta_i (rad) and the gyro omega (rad/s)
  double update(double theta_i, double omega) {
    theta_ = tau_ > 0 && started_ ? decay_ * theta_ + gain_ * (tau_ * omega + theta_i) : theta_i;
    started_ = true;
    return theta_;
  }
  void reset() {
    theta_ = 0;
    started_ = false;
  }
  double estimate() const { return theta_; }  // rad; 0 before the first reading
  bool started() const { return started_; }

 private:
  double tau_ = 0, decay_ = 0, gain_ = 1;
  double theta_ = 0;
  bool started_ = false;
};

}  // namespace elevsim
