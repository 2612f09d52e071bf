#include "controllers/estimators/car_body_estimator.h"

#include <cmath>
#include <stdexcept>

#include "common/input_error.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

namespace {
constexpr double kInitialP =
    10;  // regressors in units of 1 mm/s^2 over the window: the prior weighs as a few ms of data
}  // namespace

CarBodyEstimator::CarBodyEstimator(const CarParameters& p, double m0, double I0, double dt,
                                   const CarBodyEstimatorOptions& opt)
    : opt_(opt),
      p_(p),
      m0_(m0),
      I0_(I0),
      dt_(dt),
      rls_f_(1, 1, forgetting_rls(dt, opt.memory_s, kInitialP)),
      rls_m_(1, 1, forgetting_rls(dt, opt.memory_s, kInitialP)),
      tilt_(kTiltTau_s, dt) {
  if (!(m0 > 0 && I0 > 0)) throw std::invalid_argument("adaptation needs the model car's mass and inertia");
  if (!(opt.memory_s > 10 * dt)) throw InputError::about_fields("{smc} adapt_memory_s must exceed 10 control periods");
  if (opt.passes < 0 || opt.passes > kMaxPasses) throw std::invalid_argument("adaptation: 0..3 smoothing passes");
  if (opt.window < 1 || opt.window >= kRing) throw std::invalid_argument("adaptation: the window must be 1..127 ticks");
  reset();
}

void CarBodyEstimator::reset() {
  rls_f_.reset();
  rls_m_.reset();
  gap_prev_.fill(0);
  force_prev_.fill(0);
  tilt_.reset();
  a_com_prev_ = a_floor_prev_ = 0;
  have_prev_ = false;
  ring_.fill(Tick{});
  head_ = 0;
  sum_ = Tick{};
  for (auto& pass : smooth_)
    for (Boxcar& b : pass) b = Boxcar{};
  samples_ = 0;
  rho_.setOnes();
}

void CarBodyEstimator::update(const Measurement& y) {
  // this tick's share of the integrals over the period [k-1, k]: the trapezoid,
  // the mean of this tick's and the last tick's samples of every quantity
  auto mean = [this](double now, double before) { return have_prev_ ? 0.5 * (now + before) : now; };
  Tick t;
  for (int i = 0; i < kShoes; ++i) {
    const double j = (p_.k1[i] * mean(y.gap[i], gap_prev_[i]) + mean(y.force[i], force_prev_[i])) *
                     dt_;  // Eq. 1 without the damper, times T
    t.jf += j;
    t.jm += p_.h[i] * j;
    t.cf += p_.c1[i] * y.gap[i];
    t.cm += p_.c1[i] * p_.h[i] * y.gap[i];
  }
  const double a_com = mean(y.a_com_2, a_com_prev_), a_floor = mean(y.a_floor_2, a_floor_prev_);
  // the tilt for the accelerometer's gravity reading: the rate gyro, blended with
  // the tilt sensor (an inclinometer's reading alone would cancel x_c'')
  const double theta_before = tilt_.estimate(), theta = tilt_.update(y.theta, y.theta_dot);
  t.dv = (a_com + kGravity * mean(theta, theta_before)) * dt_;  // x_c'' T
  t.dw = (a_floor - a_com) / p_.floor_height * dt_;             // theta'' T
  gap_prev_ = y.gap;
  force_prev_ = y.force;
  a_com_prev_ = y.a_com_2;
  a_floor_prev_ = y.a_floor_2;
  const bool first = !have_prev_;
  have_prev_ = true;
  if (first) {  // no period behind the first tick: only its gaps
    ring_[head_].cf = t.cf;
    ring_[head_].cm = t.cm;
    head_ = (head_ + 1) % kRing;
    return;
  }

  // window sums over the last W periods; the damper's term from the gaps at its ends
  const int W = opt_.window;
  const Tick& out = ring_[(head_ - W + kRing) % kRing];  // the tick W periods ago (its gaps: the window's start)
  const Tick& leaving = out;
  sum_.jf += t.jf;
  sum_.jm += t.jm;
  sum_.dv += t.dv;
  sum_.dw += t.dw;
  ring_[head_] = t;
  head_ = (head_ + 1) % kRing;
  ++samples_;
  if (samples_ > W) {  // the period that leaves the window
    sum_.jf -= leaving.jf;
    sum_.jm -= leaving.jm;
    sum_.dv -= leaving.dv;
    sum_.dw -= leaving.dw;
  }
  if (samples_ < W) return;
  const double phi_f = sum_.jf + (t.cf - out.cf), phi_m = sum_.jm + (t.cm - out.cm);
  // the same moving averages on both sides keep the relation and take out what
  // the control-rate samples get wrong at high frequency
  double q[4] = {phi_f, phi_m, sum_.dv, sum_.dw};
  for (int pass = 0; pass < opt_.passes; ++pass)
    for (int c = 0; c < 4; ++c) q[c] = smooth_[pass][c].push(q[c], W);
  if (samples_ < static_cast<long>(W) * (opt_.passes + 1)) return;

  // x_c' change = rho_F (int F) / m0, theta' change = rho_M (int M) / I0; theta = rho - 1,
  // both sides in units of 1 mm/s^2 (1 mrad/s^2) over the window
  const double unit = 1e-3 * W * dt_;
  phi_(0) = q[0] / m0_ / unit;
  y_(0) = q[2] / unit - phi_(0);
  rls_f_.update(phi_, y_);
  phi_(0) = q[1] / I0_ / unit;
  y_(0) = q[3] / unit - phi_(0);
  rls_m_.update(phi_, y_);
  // reported once the data outweigh the prior a hundredfold (P below P(0)/100): the
  // first samples, of a car at rest, would say little and swing wildly
  if (rls_f_.covariance_trace() < 0.01 * kInitialP) rho_(0) = 1 + rls_f_.theta()(0, 0);
  if (rls_m_.covariance_trace() < 0.01 * kInitialP) rho_(1) = 1 + rls_m_.theta()(0, 0);
}

std::array<double, 2> CarBodyEstimator::excitation() const {
  const double one_minus_lambda = dt_ / opt_.memory_s;
  // the regressors are in units of 1 mm/s^2 (1 mrad/s^2)
  return {1e-3 * std::sqrt(one_minus_lambda / rls_f_.covariance_trace()),
          1e-3 * std::sqrt(one_minus_lambda / rls_m_.covariance_trace())};
}

bool CarBodyEstimator::has_usable_estimate() const {
  return std::isfinite(rho_(0)) && std::isfinite(rho_(1)) && rho_(0) > 0 && rho_(1) > 0;
}

double CarBodyEstimator::Boxcar::push(double x, int W) {
  const int slot = static_cast<int>(n % kRing);
  sum += x;
  if (n >= W) sum -= buf[(n - W) % kRing];
  buf[slot] = x;
  ++n;
  return sum / std::min<long>(n, W);
}

}  // namespace elevsim
