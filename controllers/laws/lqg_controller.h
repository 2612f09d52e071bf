#pragma once
// LQR on a design model discretised at the control rate (paper section 7; the
// analytic car or the identified one, controllers/model/design_basis.h),
// with the actuator lag in the design model, and the two ways of getting its
// state:
//   - LQG (name "lqg"): a steady-state Kalman filter from the car's sensors
//     (accelerometers, tilt, rate gyro, gap sensors) as the host delivers them
//     (the inclinometer's coupling, each sensor's low-pass:
//     controllers/estimators/sensor_observer.h), the rail treated as process
//     noise, since a real car does not measure it;
//   - oracle ("lqr-oracle"): the engine's true state, a labelled reference that
//     shows what the actuators allow at best. Its lag states are its own
//     commands passed through the known lag.
// The cost is sum_k perf' W perf + rho |u / u_ref|^2 over the performance
// outputs [x_c'', x_c', x_c, theta'', theta', theta] in units of kPerfScale.

#include <Eigen/Dense>
#include <array>
#include <string>

#include "controllers/controller.h"
#include "controllers/estimators/sensor_observer.h"
#include "controllers/instrumentation.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

// one unit of each performance output (SI): the weights are per unit
inline constexpr std::array<double, kPerformance> kPerfScale = {0.03, 1e-3, 1e-4, 0.01, 1e-4, 1e-5};
inline constexpr double kForceScale = 100.0;  // N

// typical magnitudes of the design state z = [X; f] (SI): the Riccati equations
// (and the H-infinity synthesis) are solved in these units, since metres,
// radians and newtons differ by 1e7
Eigen::VectorXd design_state_scale(const DesignModel& dm);

struct LqrWeights {
  std::array<double, kPerformance> q = {1.0, 0.0, 0.0, 0.1, 0.0, 0.0};  // a, v, x, theta'', theta', theta
  double r = 0.01;                                                      // on (u / 100 N)^2
};

// what the Kalman filters assume of the sensors: their densities (by default
// the ones the host adds), how they follow their signals (the sensor set's
// bandwidths and inclinometer coupling, as the host applies them), and the rail
// they cannot measure
struct NoiseModel : SensorDensities {
  double rail_rms_m = 1.9e-4;         // rail displacement at a roller (m)
  double rail_rate_rms_mps = 2.1e-2;  // its rate (m/s)
  SensorResponse response;            // {}: the `ideal` set's, no low-pass, no coupling
  SensorBias bias;                    // the offsets' spread; each one > 0 is a state of the filters
  // the filter takes the rail that an identified model's sensors see directly
  // (DesignModel::Dr) as process noise and sensor noise at once, their cross
  // covariance (--observer-rail feedthrough, the product's default,
  // cases/case_options.h); false: the rail as process noise alone
  bool rail_feedthrough = false;
};

// The gains, for tests and for the GA: K (4 x nz), and the Kalman gain L (of
// the filter's state, z with the sensors' low-pass states appended).
struct LqgGains {
  Eigen::MatrixXd K, L;
};
LqgGains design_lqg(const DesignModel& dm, const LqrWeights& w, const NoiseModel& noise);
Eigen::MatrixXd design_lqr(const DesignModel& dm, const LqrWeights& w);  // K
// the design model's measured rows (sensor_names()) as the host delivers them:
// with the coupling, the inclinometer row is -a_com / g (it reads theta - x_c''/g,
// and the body-fixed a_com row is x_c'' - g theta); each row through its
// sensor's low-pass (corners from noise.response); with rail_feedthrough, the
// model's rail feedthrough Dr delivered too (SensorObserverModel::Dr)
SensorObserverModel delivered_sensor_model(const DesignModel& dm, const SensorResponse& r,
                                           bool rail_feedthrough = false);
// the steady-state Kalman filter on it: the rail as process noise (and with
// noise.rail_feedthrough, as the sensors' noise correlated with it), each sensor's own density
SensorObserver design_kalman(const DesignModel& dm, const NoiseModel& noise);

// The force limit applied to a command vector: all four scaled by the same
// factor, so that the direction (the force and moment it asks for) is kept.
// Returns that factor (1 inside the limit).
double limit_forces(Eigen::Ref<Eigen::VectorXd> u, const std::array<double, kShoes>& u_max);

class LqgController final : public Controller {
 public:
  LqgController(const DesignModel& dm, const CarParameters& p, const LqrWeights& w, const NoiseModel& noise,
                bool oracle, std::string name);
  std::string name() const override { return name_; }
  std::string sensors_used() const override;
  bool uses_truth() const override { return oracle_; }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  const LqgGains& gains() const { return g_; }
  // by the separation principle: the largest of |eig(A - Bu K)| and, for LQG,
  // |eig(Ao - Ao L Co)| (the filter's prior error); the oracle's is the first
  double design_loop_spectral_radius() const override;

 private:
  DesignModel dm_;
  LqgGains g_;
  SensorObserver observer_;
  bool oracle_;
  std::string name_;
  std::array<double, kShoes> u_max_{};
  double lag_a_ = 0;
  // preallocated (compute() does not allocate)
  Eigen::VectorXd zpost_, y_, u_, f_;  // zpost_: the oracle's state
};

}  // namespace elevsim
