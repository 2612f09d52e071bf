#pragma once
// The car's sensors and actuators as elevsim assumes them by default, written
// once. The noise of the sensors: the host adds it, the filters
// (Kalman filters of LQG and IM-SMC) assume it, and the help texts print it.
// White Gaussian, given as one-sided densities; at a sample rate f_s the
// standard deviation of one sample is density * sqrt(f_s / 2).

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

// the first-order time constant of the guide-shoe actuators (s): the host's lag
// and what the designs assume, unless a flag says otherwise
inline constexpr double kDefaultActuatorLag_s = 0.005;

// with the sensor noise off, the filters still assume this fraction of the
// default densities, to stay well posed
inline constexpr double kNoiseOffFilterFraction = 0.01;

}  // namespace elevsim
