#pragma once
// Headless simulation of the engine model under a rail excitation, with a
// controller hosted in the control callback. Records one row per sample.

#include <functional>
#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "controllers/controller.h"
#include "plugin/controller_host.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"
#include "plugin/simulation_error.h"

namespace elevsim {

// a change of the car's load during a run (doors open at a landing, or a test):
// from time_s on, the car body has this mass and tilt inertia
struct LoadChange {
  double time_s = -1;  // < 0: none
  double mass_kg = 0;
  double inertia_kgm2 = 0;
};

// an extra recorded column: its name and a function sampled at each row
struct ExtraColumn {
  std::string name;
  std::function<double()> value;
};

struct SimulationOptions {
  double duration_s = 30;
  double sample_rate_hz = 1000;  // recording rate; 1/rate a multiple of the timestep
  HostOptions host;
  std::function<void(double fraction)> progress;  // called now and then with 0..1
  LoadChange load_change;                         // the run gets its own copy of the model if set
  std::vector<ExtraColumn> extra;                 // appended after the columns below
  PhysicalBounds bounds;                          // the car leaving these is a SimulationError
  bool check_stability = true;                    // refuse a timestep the integrator cannot be stable at
  // filled, when given, with MuJoCo's warnings of the run (engine_warnings)
  std::vector<std::string>* warnings = nullptr;
};

// throws SimulationError when the engine's integrator cannot be stable at its
// timestep on the loaded car's analytic model (its stiffest mode, in Hz, named)
void check_timestep_stability(const EngineModel& engine);

// Columns (SI units): t (s); x_c (m); theta (rad); a_com, a_floor (m/s^2, lateral
// kinematic acceleration in the shaft frame); theta_ddot (rad/s^2); x1..x4 (m,
// rollers); xr1..xr4 (m), vr1..vr4 (m/s) (rail at the rollers); u1..u4 (N,
// actuator forces); v_c (m/s); theta_dot (rad/s); a_com_sensor, a_floor_sensor
// (m/s^2, body-fixed accelerometers, which also read -g sin(theta)); gap1..gap4
// (m, roller relative to the car at its mount, x_i - x_c - h_i theta); power (W,
// sum over the actuators of |u_i v_i|, v_i the stroke rate).
// Throws SimulationError, naming the time and the cause, if MuJoCo had to reset
// the state, the state is not finite, or the car leaves opt.bounds.
Table simulate_engine(const EngineModel& engine, Controller* controller, const RailExcitation& rail,
                      const SimulationOptions& opt);

// names of the columns above, in order
const std::vector<std::string>& timeseries_columns();
std::string timeseries_unit(const std::string& column);

}  // namespace elevsim
