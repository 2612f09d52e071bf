#pragma once
// The interface every guide-shoe controller implements. A controller knows
// nothing of the engine: it sees a Measurement (what the car's sensors give at
// a control tick) and returns the four actuator forces.

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "controllers/model/car_parameters.h"

namespace elevsim {

struct Measurement {
  double t = 0;                      // time of the control tick (s)
  double a_com = 0;                  // lateral accelerometer at the centre of mass (m/s^2)
  double a_floor = 0;                // lateral accelerometer at the floor centre (m/s^2)
  double theta = 0;                  // tilt sensor (rad)
  double theta_dot = 0;              // tilt rate gyro (rad/s)
  std::array<double, kShoes> gap{};  // roller gap sensors: x_i - (x_c + h_i theta), + towards +x (m)
  // actuator force sensors (load cells, or the actuators' current): u_1..u_4 as
  // applied, + pushes the car toward +x (N); sampled with the accelerometers
  std::array<double, kShoes> force{};
  // a second pair of accelerometers beside the first (m/s^2), with noise of its
  // own: the load estimator reads these, so that the noise the law acts on is not
  // in its regression (docs/control.md "Adaptation")
  double a_com_2 = 0, a_floor_2 = 0;
  // Not sensors. Filled only for a controller whose uses_truth() is true (a
  // labelled reference): the engine's true state in the analytic model's order
  // [x_c, x_c', theta, theta', x_1, x_1', ..., x_4, x_4'] (SI), without noise but
  // with the measurement delay; and the rail at the rollers [x_r1..4 (m), v_r1..4 (m/s)].
  std::array<double, 12> truth_state{};
  std::array<double, 8> truth_rail{};
  // Not a sensor either: a rail map, the rail at the rollers recorded on an
  // earlier run and looked up at the car's position, with the map's errors
  // [x_r1..4 (m), v_r1..4 (m/s)]. Filled only for a controller whose
  // uses_rail_map() is true.
  std::array<double, 8> rail_map{};
};

using Forces = std::array<double, kShoes>;  // u_1..u_4 (N), +x on the car

// a quantity of the controller's own recorded with a run, beside the engine's
// columns (an estimate, an error); its unit is the column's in timeseries.csv
struct DiagnosticColumn {
  std::string name;
  std::function<double()> value;  // read at each recorded sample
};

// a number of the controller's own for a run's metrics, read when it ends; the
// key carries the unit (final_mass_estimate_kg)
struct DiagnosticValue {
  std::string key;
  double value = 0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // which sensors of Measurement the control law reads (for reports)
  virtual std::string sensors_used() const = 0;
  // true: a reference that reads Measurement::truth_* (the oracle)
  virtual bool uses_truth() const { return false; }
  // true: the controller takes the rail as a known input from a rail map
  virtual bool uses_rail_map() const { return false; }
  // back to the initial state (called before a run)
  virtual void reset() = 0;
  // one control tick; must not allocate
  virtual void compute(const Measurement& y, Forces& u) = 0;
  // the spectral radius of the loop the law closes around its own design model
  // (below 1: stable on the model it was designed on; a law above 1 is refused
  // before it runs); NaN for a law without a linear design loop (passive,
  // skyhook, IM-SMC's sliding mode)
  virtual double design_loop_spectral_radius() const;

  // Diagnostics, none by default: columns recorded with a run, and numbers for
  // its metrics under diagnostics_key(). A controller that wraps another
  // passes the inner one's on, before its own.
  virtual std::vector<DiagnosticColumn> diagnostic_columns() const { return {}; }
  virtual std::string diagnostics_key() const { return {}; }
  virtual std::vector<DiagnosticValue> diagnostic_values() const { return {}; }
};

inline double Controller::design_loop_spectral_radius() const { return std::nan(""); }

}  // namespace elevsim
