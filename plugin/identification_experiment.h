#pragma once
// The identification experiment on the engine model (elevsim identify): the
// guide-shoe actuators play an excitation while the rail runs, the model's
// sensors record the outputs, sensor noise is added, and the record is reduced
// to the identification sample time by block averaging, inputs and outputs
// alike (the model's state is then at half a record step before each block:
// controllers/identification/model_resampling.h).
//
// Three experiments (docs/identification.md, "Experiments"):
//   exact:  inputs the actuator forces u1..u4 (N) and the rail displacements at
//           the rollers xr1..xr4 (m), a known input (a rail map, as some
//           commercial systems record; either group may be left out);
//           outputs the paper's Y = [x_c, theta, a_com, theta_ddot];
//   parked: the car stands at a landing (the rail does not move), the
//           actuators excite it; inputs u1..u4, outputs only what a car
//           measures: [theta, a_com, theta_ddot] (no x_c);
//   moving: the car travels on the rail while the actuators excite it; the
//           rail is an unmeasured input; inputs u1..u4, the same outputs;
//   installation: the parked experiment as a service engineer runs it, read
//           only through the run's sensor set (ExperimentOptions::sensors):
//           every signal what the host delivers to a controller, with the
//           set's noise, bandwidths, inclinometer coupling and offsets. The
//           car stands still for kZeroing_s first and each sensor is zeroed
//           on that rest (its mean subtracted), then the excitation plays;
//           each sensor's datasheet low-pass is undone (its exact inverse,
//           FirstOrderLowPassInverse) and every signal, inputs and outputs
//           alike, goes through one prefilter (kInstallationPrefilter_hz).
//           Inputs the force sensors u1..u4;
//           outputs the body-fixed accelerometer a_com_sensor (x_c'' - g theta),
//           the accelerometer pair's theta_ddot = (a_floor - a_com) / h_floor,
//           the rate gyro theta_dot and the gaps. Neither the inclinometer
//           (with the coupling it reads -a_com_sensor / g) nor x_c, x_c'' or the rail;
//           theta and x_c'' are derived from the identified model
//           (controllers/identification/sensor_outputs.h).
// a_com is x_c'' at the centre of mass: the accelerometer's reading with the
// tilt's gravity term removed (a_com_sensor + g theta, as IM-SMC's observer forms it).
// Sensor noise (white, RMS at the 1 kHz record, times --noise-scale):
//   x_c 1e-6 m, theta 1e-6 rad, a_com 3e-3 m/s^2, theta_ddot 3e-3 rad/s^2.

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <vector>

#include "plugin/controller_host.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim {

enum class Experiment { Exact, Parked, Moving, Installation };

// the one list of experiments: name and help line
struct ExperimentEntry {
  Experiment experiment;
  const char* name;
  const char* help;
  bool rail_moves;               // the car travels on the rail
  bool rail_measured;            // the rail at the rollers is an input of the model
  bool through_sensors = false;  // read only through the run's sensor set (installation)
};
const std::vector<ExperimentEntry>& experiment_entries();
const ExperimentEntry& experiment_entry(Experiment e);
// throws InputError naming `field` (a {field} text, common/input_error.h) and the choices
Experiment parse_experiment(const std::string& name, const std::string& field = "{experiment}");
std::string experiment_names();  // "exact, parked, moving or installation"

// installation: the car at rest before the excitation, the sensors zeroed on
// its last kZeroingMean_s (s)
inline constexpr double kZeroing_s = 2.0, kZeroingMean_s = 1.5;
// the installation's excitation amplitude for a controller's commissioning (N):
// most of the actuators' 300 N, the signal-to-noise the typical sensors need
// (at 100 N the heavy car's completed model fits its x_c at -196 % and the
// map of its analytic structure leaves 3.7 %; docs/identification.md "Commissioning")
inline constexpr double kInstallationAmplitude_n = 250;
// the amplitude on actuators rated u_max (N): kInstallationAmplitude_n, or
// the same share of a smaller limit (5/6 of it: 125 N on 150 N actuators)
inline double installation_amplitude_n(double u_max_n) {
  return std::min(kInstallationAmplitude_n, u_max_n * 5.0 / 6.0);
}
// the installation's prefilter (Hz): every input and output through one
// first-order low-pass of this corner before the fit, just above the rollers'
// modes (about 27 Hz): the fit weighs the car's band (body modes, the 11.4 Hz
// zero pair, the rollers) and not the sensors' noise towards 250 Hz; the car's
// map between the filtered signals is the car's own (docs/identification.md)
inline constexpr double kInstallationPrefilter_hz = 30;

// the sensors the installation experiment reads through: the run's set
// (cases/case_options' host_options), its noise seeded from the experiment's
struct ExperimentSensors {
  std::string set = "ideal";  // the set's name, for the record
  SensorNoise noise;          // densities, on/off, offsets; its seed is replaced by the experiment's
  SensorResponse response;    // bandwidths and coupling
};

struct ExperimentOptions {
  Experiment experiment = Experiment::Exact;
  std::string excite = "prbs";  // prbs or multisine
  double amplitude_n = 100;     // excitation amplitude (N), inside the force limit
  double duration_s = 60;
  double dt = 0.005;                // identification sample time (s), a multiple of 1 ms
  uint64_t seed = 1;                // excitation and noise seed
  double noise_scale = 1;           // 0: no sensor noise
  bool forces = true, rail = true;  // exact: which input groups (parked and moving: u alone)
  bool gap_outputs = false;         // also record the four gap sensors (outputs gap1..gap4)
  ExperimentSensors sensors;        // installation: the sensor set it reads through
};

struct ExperimentData {
  Eigen::MatrixXd F, Y, Y_clean;  // samples x inputs, samples x outputs (noisy and noise-free)
  std::vector<std::string> input_names, output_names, output_units;
  double dt = 0;
  Experiment experiment = Experiment::Exact;
  // what the car does not measure (parked, moving), block means kept only to
  // check the model a simulation allows: the rail at the rollers xr1..xr4 (m)
  // and x_c (m), noise-free
  Eigen::MatrixXd rail_unmeasured;
  Eigen::VectorXd x_c_unmeasured;
  // installation: the car's theta (rad) and x_c'' (m/s^2), noise-free through
  // the same prefilter, the outputs the identified model derives (for checks)
  Eigen::MatrixXd car_unmeasured;  // samples x 2: theta, a_com
};

// sensor noise of one 1 kHz sample: x_c (m), theta (rad), a_com (m/s^2), theta'' (rad/s^2), gaps (m)
inline const double kSensorNoiseRms[5] = {1e-6, 1e-6, 3e-3, 3e-3, 2.2e-6};

// parked: `rail` is not played (the car stands still); moving and exact play it
ExperimentData run_identification_experiment(const EngineModel& engine, const RailExcitation& rail,
                                             const ExperimentOptions& opt);

}  // namespace elevsim
