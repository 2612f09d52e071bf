#include "cases/case_options.h"

#include <algorithm>
#include <cmath>

#include "cases/control_option_rows.h"
#include "common/comma_list.h"
#include "common/input_error.h"

namespace elevsim {

namespace {
const SensorSet& chosen_sensor_set(const ControlOptions& o) {
  try {
    return sensor_set(o.sensors);
  } catch (const std::invalid_argument& e) {
    throw InputError::about_fields(std::string("{sensors}: ") + e.what());
  }
}
}  // namespace

const char* observer_rail_name(ObserverRail r) { return r == ObserverRail::White ? "white" : "feedthrough"; }

const char* commissioning_name(Commissioning c) { return c == Commissioning::Paper ? "paper" : "installation"; }

const char* smc_model_name(SmcModel m) { return m == SmcModel::Eq15 ? "eq15" : "subspace"; }

std::vector<std::string> known_controllers(const std::string& list, const std::string& flag,
                                           const std::string& command) {
  std::vector<std::string> names;
  for (const auto& n : comma_list(list)) {
    if (!is_controller(n))
      throw InputError(flag + ": unknown controller '" + n + "' (see elevsim " + command + " --help)");
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  if (names.empty()) throw InputError(flag + ": name at least one controller");
  return names;
}

std::vector<std::string> with_baseline_first(std::vector<std::string> names) {
  const std::vector<std::string> baseline = controllers_where(&ControllerEntry::baseline);
  std::erase_if(names, [](const std::string& n) { return controller_entry(n).baseline; });
  names.insert(names.begin(), baseline.begin(), baseline.end());
  return names;
}

void check_controller_flags(const std::vector<std::string>& names, const ControlOptions& o, const std::string& flag) {
  const auto chosen = [&](const std::vector<std::string>& takers) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) {
      return std::find(takers.begin(), takers.end(), n) != takers.end();
    });
  };
  // each kind's own options (--smc, --adapt): for the controllers that declare them
  for (const LawOption* opt : law_options()) {
    const std::string v = law_option_value(o, *opt);
    if (v == opt->fallback) continue;
    const std::string field = "{" + opt->key + "}" + (opt->choices.empty() ? "" : " " + InputError::literal(v));
    if (!chosen(controllers_taking(opt->key)))
      throw InputError::about_fields(field + " is for " + one_of(controllers_taking(opt->key)) + ": name one with " +
                                     flag);
    if (!opt->narrowed) continue;
    const auto [words, takers] = opt->narrowed(v);
    if (!words.empty() && !chosen(takers))
      throw InputError::about_fields("{" + opt->key + "} " + words + " is for " + one_of(takers) + ": name one with " +
                                     flag);
  }
  // the identification's flags: for the controllers that identify the car on this design basis
  const DesignBasis basis = o.design_model;
  const auto identifies = [&](const std::string& n) { return needs_identified_model(controller_entry(n), basis); };
  std::vector<std::string> identifying;
  for (const auto& n : controller_names())
    if (identifies(n)) identifying.push_back(n);
  const bool any_identifies = std::any_of(names.begin(), names.end(), identifies);
  if (o.smc_model != ControlOptions{}.smc_model && !any_identifies)
    throw InputError::about_fields("{smc_model} is for " + one_of(identifying) + ": name one with " + flag);
  if (o.experiment != ControlOptions{}.experiment && !any_identifies)
    throw InputError::about_fields("{experiment} is for " + one_of(identifying) + ": name one with " + flag);
  if (o.commissioning != ControlOptions{}.commissioning && !any_identifies)
    throw InputError::about_fields("{commissioning} is for " + one_of(identifying) + ": name one with " + flag);
}

std::string law_option_value(const ControlOptions& o, const LawOption& opt) {
  const auto it = o.law_options.find(opt.key);
  return it == o.law_options.end() ? opt.fallback : it->second;
}

void ControlOptions::validate() const {
  auto fail = [](const std::string& text) { throw InputError::about_fields(text); };
  for (const ControlOptionRow& row : control_option_rows())  // the numbers' ranges, one source
    if (row.number)
      if (const std::string no = row.refusal(this->*row.number); !no.empty())
        fail("{" + row.field + "} " + row.value_text(*this) + ": " + no);
  for (const LawOption* opt : elevsim::law_options()) {
    if (opt->choices.empty()) continue;
    const std::string v = law_option_value(*this, *opt);
    if (std::find(opt->choices.begin(), opt->choices.end(), v) == opt->choices.end())
      fail("{" + opt->key + "} " + InputError::literal(v) + ": use " + one_of(opt->choices));
  }
  if (commissioning == Commissioning::Installation && experiment != ControlOptions{}.experiment &&
      experiment != "installation")
    fail("{experiment} " + experiment +
         " is one of the paper's settings: name {commissioning} paper with it (installation, the default, "
         "identifies the parked car through its sensors)");
  if (commissioning == Commissioning::Paper && experiment == "installation")
    fail("{experiment} installation is {commissioning} installation: name that");
}

void check_control_rate(const ControlOptions& o, double timestep_s) {
  o.validate();
  check_host_timing(o.control_rate_hz, o.delay_s, timestep_s);
}

HostOptions host_options(const ControlOptions& o, uint64_t seed) {
  HostOptions h;
  h.control_rate_hz = o.control_rate_hz;
  h.noise.on = o.noise;
  o.validate();
  const SensorSet& set = chosen_sensor_set(o);
  static_cast<SensorDensities&>(h.noise) = set.density.scaled(o.noise_scale);
  h.sensors = set.response;
  h.noise.bias = o.sensor_bias ? set.bias : SensorBias{};
  h.noise.seed = seed * 7919 + 17;  // not the rail's own stream
  h.delay_s = o.delay_s;
  h.actuator_lag_s = o.actuator_lag_s;
  h.rail_map.shift_s = o.rail_map_shift_s;
  h.rail_map.error_m = o.rail_map_error_m;
  h.rail_map.seed = seed * 7919 + 23;
  return h;
}

namespace {
// the sensor set by name and its numbers (the densities before --noise-scale;
// a bandwidth of 0 Hz: none)
nlohmann::json sensors_json(const ControlOptions& o) {
  const SensorSet& s = chosen_sensor_set(o);
  const SensorDensities& d = s.density;
  const SensorResponse& r = s.response;
  return {{"set", s.name},
          {"density",
           {{"accel_mps2_per_sqrt_hz", d.accel},
            {"tilt_rad_per_sqrt_hz", d.tilt},
            {"rate_radps_per_sqrt_hz", d.rate},
            {"gap_m_per_sqrt_hz", d.gap},
            {"force_n_per_sqrt_hz", d.force}}},
          {"bandwidth_hz",
           {{"accel", r.accel_hz}, {"tilt", r.tilt_hz}, {"rate", r.rate_hz}, {"gap", r.gap_hz}, {"force", r.force_hz}}},
          {"tilt_reads_lateral_acceleration", r.tilt_reads_lateral_acceleration},
          {"offset_sd",
           {{"accel_mps2", s.bias.accel_mps2}, {"tilt_rad", s.bias.tilt_rad}, {"rate_radps", s.bias.rate_radps}}}};
}
}  // namespace

std::string conditions_text(const ControlOptions& o, const RailOptions& rail, bool controlled) {
  const std::string on_rail =
      "rail " + rail.spec + (rail.trip ? " (along the trip)" : "") + ", seed " + std::to_string(rail.seed);
  if (!controlled) return on_rail;
  const std::string experiment = identification_experiment(o);
  const std::string commissioning = commissioning_name(o.commissioning);
  return "sensors " + o.sensors + ", commissioning " + commissioning +
         (experiment == commissioning ? "" : " (experiment " + experiment + ")") + ", design basis " +
         design_basis_name(o.design_model) + ", " + on_rail;
}

nlohmann::json control_settings_json(const ControlOptions& o, const EngineModel& engine) {
  nlohmann::json j = {{"rate_hz", o.control_rate_hz},
                      {"sensor_noise", o.noise ? "on" : "off"},
                      {"sensor_noise_scale", o.noise_scale},
                      {"sensors", sensors_json(o)},
                      {"sensor_bias", o.sensor_bias ? "on" : "off"},
                      {"delay_s", o.delay_s},
                      {"actuator_lag_s", o.actuator_lag_s},
                      {"commissioning", commissioning_name(o.commissioning)},
                      {"identification_experiment", identification_experiment(o)},
                      {"smc_model", smc_model_name(o.smc_model)},
                      {"design_model", design_basis_name(o.design_model)},
                      {"observer_rail", observer_rail_name(o.observer_rail)},
                      {"rail_map_shift_s", o.rail_map_shift_s},
                      {"rail_map_error_m", o.rail_map_error_m},
                      {"force_limit_n", engine.parameters().u_max[0]}};
  for (const LawOption* opt : law_options())
    if (opt->recorded) j[opt->key] = law_option_value(o, *opt);
  return j;
}

std::string identification_experiment(const ControlOptions& o) {
  return o.commissioning == Commissioning::Installation ? std::string("installation") : o.experiment;
}

ExperimentSensors experiment_sensors(const ControlOptions& o) {
  const HostOptions h = host_options(o, 0);
  return {chosen_sensor_set(o).name, h.noise, h.sensors};
}

ControllerSetup controller_setup(const ControlOptions& o) {
  ControllerSetup s;
  s.design_basis = o.design_model;
  s.control_period_s = 1.0 / o.control_rate_hz;
  s.actuator_lag_s = o.actuator_lag_s;
  for (const LawOption* opt : law_options()) opt->apply(law_option_value(o, *opt), s.hand);
  // the filters assume the noise the host adds: the sensor set's densities (one
  // source of the densities, one set for every controller)
  const HostOptions host = host_options(o, 0);
  const SensorDensities assumed =
      host.noise.on ? SensorDensities(host.noise) : chosen_sensor_set(o).density.scaled(kNoiseOffFilterFraction);
  static_cast<SensorDensities&>(s.noise) = assumed;
  // and the sensors as the host delivers them: the set's low-passes and coupling,
  // and the offsets' spread (the observers' offset states)
  s.noise.response = host.sensors;
  s.noise.bias = host.noise.bias;
  s.noise.rail_feedthrough = o.observer_rail == ObserverRail::Feedthrough;
  return s;
}

EngineModel load_engine(const CarOptions& o) { return EngineModel::load(o.mjcf, o.load); }

std::string other_load(const std::string& load) { return load == "light" ? "heavy" : "light"; }

LoadChange load_change_to_other_load(const CarOptions& car, double time_s) {
  CarOptions other = car;
  other.load.load = other_load(car.load.load);
  const EngineModel to = load_engine(other);
  return {time_s, to.parameters().m_c, to.parameters().I_c};
}

void RailOptions::validate() const {
  // a trip sets its own speed (preparation_rail)
  if (!trip && !(speed_mps > 0)) throw InputError::about_fields("{speed_mps} must be positive (m/s)");
  if (map && !trip) throw InputError::about_fields("a rail map over the shaft's height needs a trip ({trip})");
}

std::unique_ptr<RailExcitation> build_rail(const RailOptions& o, const EngineModel& engine, double duration_s) {
  o.validate();
  if (o.trip) return make_trip_rail(o.spec, *o.trip, engine.parameters().h, o.seed);
  RailContext ctx;
  ctx.duration_s = duration_s;
  ctx.speed_mps = o.speed_mps;
  ctx.h = engine.parameters().h;
  ctx.seed = o.seed;
  return make_rail(o.spec, ctx);
}

std::unique_ptr<RailExcitation> build_rail_map(const RailOptions& o) {
  if (!o.map) return nullptr;
  o.validate();
  return std::make_unique<HeightDrivenRail>(o.map, TripProfile(*o.trip));
}

RailOptions preparation_rail(const RailOptions& o) {
  RailOptions p = o;
  if (o.trip) p.speed_mps = o.trip->speed_mps;
  p.trip.reset();
  p.map.reset();
  return p;
}

nlohmann::json trip_settings_json(const TripSpec& spec) {
  const TripProfile trip(spec);
  return {{"height_m", spec.height_m},
          {"rated_speed_mps", spec.speed_mps},
          {"acceleration_limit_mps2", spec.acceleration_mps2},
          {"jerk_limit_mps3", spec.jerk_mps3},
          {"direction", spec.direction == TripDirection::up ? "up" : "down"},
          {"dwell_s", spec.dwell_s},
          {"trip_time_s", trip.motion_time_s()},
          {"record_s", trip.duration_s()},
          {"peak_speed_mps", trip.peak_speed_mps()},
          {"peak_acceleration_mps2", trip.peak_acceleration_mps2()},
          {"reaches_rated_speed", trip.reaches_rated_speed()},
          {"motion_s", {trip.motion_start_s(), trip.motion_end_s()}},
          {"constant_speed_s", {trip.cruise_start_s(), trip.cruise_end_s()}},
          {"start_height_m", trip.start_height_m()},
          {"end_height_m", trip.end_height_m()}};
}

}  // namespace elevsim
