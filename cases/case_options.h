#pragma once
// What a case is made of, below the flags: the car (model and load case), the
// rail, and how the controller meets the car (host and design assumptions).
// The command layer fills these from its flags (apps/common_options).

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller_registry.h"
#include "plugin/controller_host.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim {

struct CarOptions {
  std::string mjcf;  // empty: built-in models/car.xml
  LoadCase load;
};

struct RailOptions {
  std::string spec = "white";
  uint64_t seed = 1;  // the rail's; also the sensor noise's and the preparation's base seed
  double speed_mps = 4.0;
};

// how the controller meets the car: rate, sensors and their noise, delay, actuator lag
struct ControlOptions {
  double control_rate_hz = 1000;
  std::string noise = "on";
  double noise_scale = 1;  // the densities times this (when on)
  std::string sensors = "ideal";  // --sensors: a named sensor set (controllers/instrumentation.h)
  double delay_s = 0;
  double actuator_lag_s = kDefaultActuatorLag_s;
  std::string smc;  // --smc KEY=VALUE,...: the IM-SMC law's parameters
  std::string adapt = "off";  // --adapt: IM-SMC estimates the car's mass and inertia online
  std::string experiment = "exact";    // --experiment: IM-SMC's identification experiment (plugin/identification_experiment.h)
  std::string smc_model = "subspace";  // --smc-model: IM-SMC on the subspace model or on the Eq. (15) model realised
  // --design-model: lqg and ga-lqr designed, and the GA's training loops run, on the
  // model identified on the car (IM-SMC's, the paper's setting) or on the analytic one
  std::string design_model = "identified";
  double rail_map_shift_s = RailMapOptions{}.shift_s;  // im-smc-map: the map's registration error, as a time (s)
  double rail_map_error_m = RailMapOptions{}.error_m;  // im-smc-map: the map's own error (m RMS per sample)
};

// the host's options (sensor noise seeded from the rail seed) and the matching
// assumptions of the controller designs
HostOptions host_options(const ControlOptions& o, uint64_t seed);
// the control flags that only some controllers take (--adapt on, --smc
// map_feedforward) refused, naming `flag`, when none of `names` takes them
void check_controller_flags(const std::vector<std::string>& names, const ControlOptions& o, const std::string& flag);
ControllerSetup controller_setup(const ControlOptions& o);
// o.design_model; throws InputError naming --design-model for another value
DesignBasis design_basis(const ControlOptions& o);
// the control settings of a run, for its JSON results (SI units in the keys)
nlohmann::json control_settings_json(const ControlOptions& o, const EngineModel& engine);

EngineModel load_engine(const CarOptions& o);
std::unique_ptr<RailExcitation> build_rail(const RailOptions& o, const EngineModel& engine, double duration_s);

}  // namespace elevsim
