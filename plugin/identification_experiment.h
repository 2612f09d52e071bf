#pragma once
// The identification experiment on the engine model (elevsim identify): the
// guide-shoe actuators play an excitation while the rail runs, the model's
// sensors record the outputs, sensor noise is added, and the record is reduced
// to the identification sample time by block averaging.
//
// Inputs f: the actuator forces u1..u4 (N) and the rail displacements at the
// rollers xr1..xr4 (m), so that the rail is a known input, not an unmodelled
// disturbance (a rail map, as some commercial systems record); either group
// may be left out. Outputs: the paper's Y = [x_c, theta, a_com, theta_ddot].
// Sensor noise (white, RMS at the 1 kHz record, times --noise-scale):
//   x_c 1e-6 m, theta 1e-6 rad, a_com 3e-3 m/s^2, theta_ddot 3e-3 rad/s^2.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim {

struct ExperimentOptions {
  std::string excite = "prbs";  // prbs or multisine
  double amplitude_n = 100;     // excitation amplitude (N), inside the force limit
  double duration_s = 60;
  double dt = 0.005;            // identification sample time (s), a multiple of 1 ms
  uint64_t seed = 1;            // excitation and noise seed
  double noise_scale = 1;       // 0: no sensor noise
  bool forces = true, rail = true;
  bool gap_outputs = false;     // also record the four gap sensors (outputs gap1..gap4)
};

struct ExperimentData {
  Eigen::MatrixXd F, Y, Y_clean;  // samples x inputs, samples x outputs (noisy and noise-free)
  std::vector<std::string> input_names, output_names, output_units;
  double dt = 0;
};

// sensor noise of one 1 kHz sample: x_c (m), theta (rad), a_com (m/s^2), theta'' (rad/s^2), gaps (m)
inline const double kSensorNoiseRms[5] = {1e-6, 1e-6, 3e-3, 3e-3, 2.2e-6};

ExperimentData run_identification_experiment(const EngineModel& engine, const RailExcitation& rail,
                                             const ExperimentOptions& opt);

}  // namespace elevsim
