#pragma once
// The car's sensors and actuators as elevsim assumes them, written once. The
// noise of the sensors: the host adds it, the filters (Kalman filters of LQG
// and IM-SMC) assume it, and the help texts print it. White Gaussian, given as
// one-sided densities; at a sample rate f_s the standard deviation of one
// sample is density * sqrt(f_s / 2).
//
// A sensor set (--sensors) names the densities, the bandwidth of each sensor
// and whether the inclinometer reads the car's lateral acceleration, from
// classes of datasheets (docs/control.md "Sensor sets"). `ideal` is the set of
// the earlier results: these densities, no bandwidth limit, no coupling.

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/comma_list.h"

namespace elevsim {

struct SensorDensities {
  double accel = 1e-4;  // accelerometers (m/s^2/sqrt(Hz)): 10 ug/sqrt(Hz), a servo accelerometer
  double tilt = 1e-7;   // tilt sensor (rad/sqrt(Hz))
  double rate = 1e-5;   // rate gyro (rad/s/sqrt(Hz))
  double gap = 1e-7;    // roller gap sensors (m/sqrt(Hz)): an eddy-current probe
  double force = 0.02;  // actuator force sensors (N/sqrt(Hz)): a load cell

  // every density times k
  SensorDensities scaled(double k) const { return {accel * k, tilt * k, rate * k, gap * k, force * k}; }
};

// How each sensor follows its signal: a first-order low-pass of corner f_c
// (Hz; 0: none, the sensor follows at once), and whether the tilt sensor is an
// inclinometer that reads the direction of gravity, so also the car's lateral
// acceleration (docs/control.md "Sensor sets").
struct SensorResponse {
  double accel_hz = 0, tilt_hz = 0, rate_hz = 0, gap_hz = 0, force_hz = 0;
  bool tilt_reads_lateral_acceleration = false;

  bool any() const {
    return accel_hz > 0 || tilt_hz > 0 || rate_hz > 0 || gap_hz > 0 || force_hz > 0 || tilt_reads_lateral_acceleration;
  }
};

// The sensors' offsets: a zero offset and its drift, constant over a run and
// drawn per run (seed) from a normal distribution of these standard deviations;
// the host adds them after each sensor's low-pass, with its noise
// (--sensor-bias, docs/control.md "Sensor offsets"). The second accelerometer
// pair shares the first pair's offsets. 0: none.
struct SensorBias {
  double accel_mps2 = 0;  // each accelerometer's offset (m/s^2)
  double tilt_rad = 0;    // the tilt sensor's (rad)
  double rate_radps = 0;  // the rate gyro's (rad/s)

  bool any() const { return accel_mps2 > 0 || tilt_rad > 0 || rate_radps > 0; }
};

// a named set of sensors: representative values of datasheet classes, not of
// one product (the classes and the sources: docs/control.md "Sensor sets")
struct SensorSet {
  const char* name;
  SensorDensities density;
  SensorResponse response;
  SensorBias bias;
};

inline const std::array<SensorSet, 3>& sensor_sets() {
  static const std::array<SensorSet, 3> sets = {{
      // the earlier results' sensors: near-ideal tilt and gaps, no bandwidth limit
      {"ideal", SensorDensities{}, SensorResponse{}, SensorBias{}},
      // servo accelerometers, MEMS inclinometer, industrial MEMS gyro,
      // eddy-current probes, load cells
      // offsets: 1 mg, 0.06 degree, 10 degree/h
      {"typical", {1e-4, 2e-5, 1e-4, 3e-7, 0.05}, {300, 10, 100, 10000, 1000, true}, {9.81e-3, 1e-3, 5e-5}},
      // MEMS accelerometers, low-cost inclinometer and gyro, lower-grade gap and
      // force sensors
      // offsets: 5 mg, 0.2 degree, 100 degree/h
      {"low-cost", {1e-3, 1e-4, 3e-4, 1e-6, 0.1}, {200, 5, 50, 1000, 200, true}, {4.9e-2, 3.5e-3, 5e-4}},
  }};
  return sets;
}

// "ideal, typical or low-cost"
inline std::string sensor_set_names() {
  std::vector<std::string> names;
  for (const SensorSet& s : sensor_sets()) names.emplace_back(s.name);
  return one_of(names);
}

// the set of that name; throws std::invalid_argument naming the sets
inline const SensorSet& sensor_set(const std::string& name) {
  for (const SensorSet& s : sensor_sets())
    if (name == s.name) return s;
  throw std::invalid_argument("unknown sensor set '" + name + "': use " + sensor_set_names());
}

// A sensor's bandwidth: the first-order low-pass y' = w (x - y), w = 2 pi f_c,
// advanced once per sample of period T by its exact solution for an input
// linear between samples (first-order hold):
//   y_k = a y_{k-1} + (c - a) x_{k-1} + (1 - c) x_k,  a = exp(-w T), c = (1 - a) / (w T)
// No delay as f_c grows (a, c -> 0: y_k = x_k). f_c = 0: none, y_k = x_k.
// Starts at rest (x = y = 0); allocates nothing.
class FirstOrderLowPass {
 public:
  FirstOrderLowPass() = default;
  FirstOrderLowPass(double corner_hz, double period_s) {
    if (!(corner_hz >= 0) || !std::isfinite(corner_hz) || !(period_s > 0))
      throw std::invalid_argument("a low-pass needs a finite corner >= 0 Hz and a period > 0 s");
    if (corner_hz == 0) return;
    const double wT = 2 * M_PI * corner_hz * period_s;
    a_ = std::exp(-wT);
    const double c = -std::expm1(-wT) / wT;  // (1 - a) / (w T)
    b_prev_ = c - a_;
    b_now_ = 1 - c;
    on_ = true;
  }
  double step(double x) {
    if (!on_) return x;
    y_ = a_ * y_ + b_prev_ * x_prev_ + b_now_ * x;
    x_prev_ = x;
    return y_;
  }
  void reset() { y_ = x_prev_ = 0; }
  bool on() const { return on_; }
  // the recursion's weights, for an observer that models the filter: a, c - a, 1 - c
  double decay() const { return a_; }
  double weight_previous() const { return b_prev_; }
  double weight_now() const { return b_now_; }

 private:
  bool on_ = false;
  double a_ = 0, b_prev_ = 0, b_now_ = 1;
  double y_ = 0, x_prev_ = 0;
};

// A FirstOrderLowPass undone: given its outputs y_k, its inputs
//   x_k = (y_k - a y_{k-1} - (c - a) x_{k-1}) / (1 - c),
// exact for a filter started at rest on the same samples (the installation's
// identification undoes each sensor's datasheet response with it). Its pole
// -(c - a) / (1 - c) is inside the unit circle for every corner > 0; noise is
// raised towards the sample rate's Nyquist frequency, where the filter lowered it.
class FirstOrderLowPassInverse {
 public:
  FirstOrderLowPassInverse() = default;
  explicit FirstOrderLowPassInverse(const FirstOrderLowPass& f)
      : on_(f.on()), a_(f.decay()), b_prev_(f.weight_previous()), b_now_(f.weight_now()) {}
  double step(double y) {
    if (!on_) return y;
    const double x = (y - a_ * y_prev_ - b_prev_ * x_prev_) / b_now_;
    y_prev_ = y;
    x_prev_ = x;
    return x;
  }

 private:
  bool on_ = false;
  double a_ = 0, b_prev_ = 0, b_now_ = 1;
  double y_prev_ = 0, x_prev_ = 0;
};

// the first-order time constant of the guide-shoe actuators (s): the host's lag
// and what the designs assume, unless a flag says otherwise
inline constexpr double kDefaultActuatorLag_s = 0.005;

// an observer's offset states wander as a random walk that moves them by their
// own standard deviation in this time (s): slow against the car's modes
inline constexpr double kBiasWalk_s = 20;

// the offsets are drawn from the noise seed xor this: a stream of their own
inline constexpr uint64_t kSensorOffsetStream = 0x165667b19e3779f9ULL;

// with the sensor noise off, the filters still assume this fraction of the
// sensor set's densities, to stay well posed
inline constexpr double kNoiseOffFilterFraction = 0.01;

}  // namespace elevsim
