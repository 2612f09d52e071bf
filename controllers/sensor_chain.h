#pragma once
// What each sensor delivers, before its noise: the inclinometer's coupling to
// the lateral acceleration, then each sensor's first-order low-pass
// (controllers/instrumentation.h). Written once: the controller host applies
// it to the engine's readings, the GA's training loops to the linear car's,
// and the observers model it (controllers/estimators/sensor_observer.h).

#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "controllers/controller.h"
#include "controllers/instrumentation.h"

namespace elevsim {

class SensorChain {
 public:
  SensorChain() = default;
  // sampled every period_s; gravity_mps2 > 0 when the inclinometer reads the lateral acceleration
  SensorChain(const SensorResponse& r, double period_s, double gravity_mps2) : response_(r), gravity_(gravity_mps2) {
    if (r.tilt_reads_lateral_acceleration && !(gravity_mps2 > 0))
      throw std::invalid_argument("an inclinometer needs gravity g > 0");
    on_ = r.any();
    a_com_ = a_floor_ = FirstOrderLowPass(r.accel_hz, period_s);
    tilt_ = FirstOrderLowPass(r.tilt_hz, period_s);
    rate_ = FirstOrderLowPass(r.rate_hz, period_s);
    gap_.fill(FirstOrderLowPass(r.gap_hz, period_s));
    force_.fill(FirstOrderLowPass(r.force_hz, period_s));
  }
  bool on() const { return on_; }

  // y's sensors as the car's sensors see them at this sample (allocates nothing)
  void apply(Measurement& y) {
    if (!on_) return;
    if (response_.tilt_reads_lateral_acceleration) {
      // an inclinometer reads the direction of gravity, -a_com / g: theta - a_lat / g,
      // with a_lat = x_c'' = a_com + g theta the lateral acceleration at the centre of mass
      const double a_lat = y.a_com + gravity_ * y.theta;
      y.theta -= a_lat / gravity_;
    }
    y.a_com = a_com_.step(y.a_com);
    y.a_floor = a_floor_.step(y.a_floor);
    y.theta = tilt_.step(y.theta);
    y.theta_dot = rate_.step(y.theta_dot);
    for (int i = 0; i < kShoes; ++i) y.gap[i] = gap_[i].step(y.gap[i]);
    for (int i = 0; i < kShoes; ++i) y.force[i] = force_[i].step(y.force[i]);
  }
  // every filter at rest
  void reset() {
    for (FirstOrderLowPass* f : {&a_com_, &a_floor_, &tilt_, &rate_}) f->reset();
    for (int i = 0; i < kShoes; ++i) gap_[i].reset(), force_[i].reset();
  }

 private:
  SensorResponse response_;
  double gravity_ = 0;
  bool on_ = false;
  FirstOrderLowPass a_com_, a_floor_, tilt_, rate_;
  std::array<FirstOrderLowPass, kShoes> gap_, force_;
};

// One run's sensor offsets (SensorBias): each accelerometer's, the tilt
// sensor's and the gyro's, drawn in that order from the noise seed's own stream
// (kSensorOffsetStream, so the noise's is unchanged), held over the run, added
// after the low-passes with the noise. None for a SensorBias{}. The host and
// the GA's training loops draw and add them alike.
struct SensorOffsets {
  double a_com = 0, a_floor = 0, tilt = 0, rate = 0;  // m/s^2, m/s^2, rad, rad/s

  static SensorOffsets draw(const SensorBias& b, uint64_t noise_seed) {
    SensorOffsets o;
    if (!b.any()) return o;
    std::mt19937_64 rng(noise_seed ^ kSensorOffsetStream);
    std::normal_distribution<double> n(0.0, 1.0);
    o.a_com = b.accel_mps2 * n(rng);
    o.a_floor = b.accel_mps2 * n(rng);
    o.tilt = b.tilt_rad * n(rng);
    o.rate = b.rate_radps * n(rng);
    return o;
  }
  // y's sensors with their offsets (the second accelerometer pair, copied from
  // the first after this, shares them)
  void add_to(Measurement& y) const {
    y.a_com += a_com;
    y.a_floor += a_floor;
    y.theta += tilt;
    y.theta_dot += rate;
  }
};

}  // namespace elevsim
