#pragma once
// What a case is made of, below the flags: the car (model and load case), the
// rail, and how the controller meets the car (host and design assumptions).
// The command layer fills these from its flags (apps/common_options).

#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller_registry.h"
#include "plugin/controller_host.h"
#include "plugin/engine_model.h"
#include "plugin/engine_simulation.h"
#include "plugin/identification_experiment.h"
#include "plugin/rail_profile.h"
#include "plugin/shaft_rails.h"
#include "plugin/trip_profile.h"

namespace elevsim {

struct CarOptions {
  std::string mjcf;  // empty: built-in models/car.xml
  LoadCase load;
};

struct RailOptions {
  std::string spec = "white";
  uint64_t seed = 1;  // the rail's; also the sensor noise's and the preparation's base seed
  double speed_mps = 4.0;
  // a whole trip through a shaft (--trip): spec is then the shaft's map over
  // height (plugin/shaft_rails), played along the trip's profile, and the
  // record lasts the trip; none: the car at the constant speed_mps
  std::optional<TripSpec> trip;
  // im-smc-map on a trip: the map of the shaft it reads, over shaft height (a
  // map learned on an earlier trip), with no error added; null: the rail it
  // plays back, shifted and with RailMapOptions' error (ControlOptions)
  std::shared_ptr<const ShaftRails> map;

  // throws an InputError naming the field and its unit ({speed_mps} must be
  // positive (m/s)); spec's grammar is checked where the rail is made (make_rail)
  void validate() const;
};

// the ranges ControlOptions::validate allows beyond the signs
inline constexpr double kMaxNoiseScale = 1000;  // times the sensor set's densities
inline constexpr double kMaxDelay_s = 1;        // a measurement delay (s)
inline constexpr double kMaxActuatorLag_s = 1;  // an actuator's time constant (s)

// --commissioning: how the car is identified for the laws designed on it.
// installation (the default): the parked car through the run's sensor set, the
// sensors zeroed at rest (plugin/identification_experiment.h); paper: the
// paper's idealised setting (ControlOptions::experiment, exact by default,
// reads states no car measures)
enum class Commissioning { Installation, Paper };
const char* commissioning_name(Commissioning c);  // "installation", "paper"
// --smc-model: IM-SMC on the subspace (PO-MOESP) model or on the paper's Eq. (15) model, realised
enum class SmcModel { Subspace, Eq15 };
const char* smc_model_name(SmcModel m);  // "subspace", "eq15"

// how the observers of an identified model take the rail its sensors see
// directly (NoiseModel::rail_feedthrough): as process and sensor noise at once,
// their cross covariance (feedthrough), or as process noise alone (white, the
// filter of the earlier releases). The analytic car has no such feedthrough.
enum class ObserverRail { Feedthrough, White };
const char* observer_rail_name(ObserverRail r);  // "feedthrough", "white"

// how the controller meets the car: rate, sensors and their noise, delay,
// actuator lag, and what the laws are designed on. Each field's flag, help and
// range: cases/control_option_rows.h
struct ControlOptions {
  double control_rate_hz = 1000;
  bool noise = true;       // --noise on|off
  double noise_scale = 1;  // the densities times this (when on)
  // --sensors: a named sensor set (controllers/instrumentation.h), the same
  // default for every command that simulates a controlled car
  std::string sensors = "typical";
  // --sensor-bias on|off: the set's sensor offsets, drawn per seed, and the
  // observers estimate them; off: none (the `ideal` set has none)
  bool sensor_bias = true;
  double delay_s = 0;
  double actuator_lag_s = kDefaultActuatorLag_s;
  // each kind's own options by their key (--smc, --adapt: controllers/law_option.h,
  // declared in controllers/kinds/); a missing key takes the option's fallback
  std::map<std::string, std::string> law_options;
  std::string experiment =
      "exact";  // --experiment: IM-SMC's identification experiment (plugin/identification_experiment.h)
  Commissioning commissioning = Commissioning::Installation;
  SmcModel smc_model = SmcModel::Subspace;
  // --design-model: lqg and ga-lqr designed, and the GA's training loops run, on the
  // model identified on the car (IM-SMC's, the paper's setting) or on the analytic one
  DesignBasis design_model = DesignBasis::Identified;
  ObserverRail observer_rail = ObserverRail::Feedthrough;  // --observer-rail
  double rail_map_shift_s = RailMapOptions{}.shift_s;      // im-smc-map: the map's registration error, as a time (s)
  double rail_map_error_m = RailMapOptions{}.error_m;      // im-smc-map: the map's own error (m RMS per sample)

  // throws an InputError naming the field, its value and its allowed range
  // (the rows' ranges: {delay_s} 2: must be within 0..1 (s)), and the
  // experiment that does not go with the commissioning
  void validate() const;
};

// the control period 1/{control_rate_hz} a whole number (at least one) of the
// engine's timesteps, and {delay_s} a whole number of control periods, as the
// host needs them: checked before any preparation
void check_control_rate(const ControlOptions& o, double timestep_s);

// the host's options (sensor noise seeded from the rail seed) and the matching
// assumptions of the controller designs
HostOptions host_options(const ControlOptions& o, uint64_t seed);
// the control settings that only some controllers take (adapt on, smc
// map_feedforward, ...) refused when none of `names` takes them; `flag` is the
// caller's flag that names them
void check_controller_flags(const std::vector<std::string>& names, const ControlOptions& o, const std::string& flag);
// the controllers of a --controllers list, each once, in the list's order; an
// InputError naming `flag` (and `command`'s help) for an unknown one or none
std::vector<std::string> known_controllers(const std::string& list, const std::string& flag,
                                           const std::string& command);
// names with the baseline (passive) first: the reductions are against it
std::vector<std::string> with_baseline_first(std::vector<std::string> names);
ControllerSetup controller_setup(const ControlOptions& o);
// the value of the kind's option `opt` in `o`, or its fallback when it is not given
std::string law_option_value(const ControlOptions& o, const LawOption& opt);
// the identification experiment the options name: installation for
// {commissioning} installation, else {experiment}
std::string identification_experiment(const ControlOptions& o);
// the sensors an installation identification reads through: the run's set,
// its bandwidths, noise and offsets (the noise seed is the experiment's own)
ExperimentSensors experiment_sensors(const ControlOptions& o);
// the control settings of a run, for its JSON results (SI units in the keys)
nlohmann::json control_settings_json(const ControlOptions& o, const EngineModel& engine);
// a figure's conditions, one line: "sensors typical, commissioning installation,
// design basis identified, rail white, seed 1" (the identification experiment
// named when it is not the commissioning's own name); without
// `controlled` (the passive car) only the rail and the seed
std::string conditions_text(const ControlOptions& o, const RailOptions& rail, bool controlled = true);

EngineModel load_engine(const CarOptions& o);
// the other rated load case: light for heavy, heavy for light
std::string other_load(const std::string& load);
// the car's body becoming the other load case's (its mass and inertia from the
// car's model) at time_s
LoadChange load_change_to_other_load(const CarOptions& car, double time_s);
// the rail a case runs on: with o.trip the shaft's rails along the trip
// (duration_s is then the trip's own), else the rail at o.speed_mps
std::unique_ptr<RailExcitation> build_rail(const RailOptions& o, const EngineModel& engine, double duration_s);
// the map source of o.map along o.trip; null without a map. Throws InputError
// for a map without a trip (RailOptions::validate).
std::unique_ptr<RailExcitation> build_rail_map(const RailOptions& o);
// the rail a case's controller is prepared on (tuned, identified): a trip's
// shaft swept at the trip's rated speed, as a rail in time
RailOptions preparation_rail(const RailOptions& o);
// the trip's settings and its profile's times, for the JSON results (SI units in the keys)
nlohmann::json trip_settings_json(const TripSpec& spec);

}  // namespace elevsim
