#include "apps/common_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/input_error.h"
#include "apps/flag_checks.h"
#include "controllers/im_smc_parameters.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

const char* const kRailHelp =
    "rail excitation, terms summed with '+':\n"
    "  white[:rms=M,fmin=HZ,fmax=HZ]   band-limited Gaussian white noise at each roller (default\n"
    "                                  rms 1.9e-4 m, 0.5-30 Hz; calibrated to the paper's Table 3)\n"
    "  psd[:rms=M,lmin=M,lmax=M,slope=W]  spatial random profile per rail, PSD ~ n^-W between\n"
    "                                  wavelengths lmin..lmax (default 1e-4 m, 0.2-20 m, 2),\n"
    "                                  swept at --speed: bottom rollers follow the top ones\n"
    "  joints[:length=M,step=M,kink=RAD,blend=M]  rail joints (default 5 m, 2e-4 m, 2e-4 rad, 0.02 m)\n"
    "  csv:FILE                        measured profile, columns height, left, right (m)\n"
    "  none                            straight rails";

void add_car_options(CLI::App& app, CarOptions& o) {
  app.add_option("--load", o.load.load, "load case: light (Table 2: m_c 2000 kg, I_c 4048 kg m^2) or heavy "
                                        "(+1000 kg rated load: 3000 kg, 6072 kg m^2)")
      ->check(CLI::IsMember({"light", "heavy"}))
      ->capture_default_str();
  app.add_option("--mass", o.load.mass_kg, "override the car mass m_c (kg); the inertia scales with it unless "
                                           "--inertia is given")
      ->check(positive("kg"));
  app.add_option("--inertia", o.load.inertia_kgm2, "override the car tilt inertia I_c (kg m^2)")
      ->check(positive("kg m^2"));
  app.add_option("--force-limit", o.load.force_limit_n, "force limit of each guide-shoe actuator (N; default: the "
                                                        "model's forcerange, 300 N)")
      ->check(positive("N"));
  app.add_option("--mjcf", o.mjcf, "MJCF file of a car with the structure of models/car.xml (default: the "
                                   "built-in car)");
}

void add_rail_options(CLI::App& app, RailOptions& o) {
  app.add_option("--rail", o.spec, kRailHelp)->capture_default_str();
  app.add_option("--seed", o.seed, "random seed of the rail profile, a non-negative integer (same seed, same result)")
      ->check(non_negative(""))
      ->capture_default_str();
  app.add_option("--speed", o.speed_mps, "car speed along the rails (m/s)")
      ->check(positive("m/s"))
      ->capture_default_str();
}

namespace {
// each set's densities and bandwidths, from the table
std::string sensors_help() {
  std::string h = "sensor set: noise densities and first-order bandwidths of datasheet classes (docs/control.md "
                  "\"Sensor sets\"; no bandwidth given: unlimited):";
  auto bw = [](double hz) {
    char b[32];
    if (hz > 0) std::snprintf(b, sizeof b, " to %g Hz", hz);
    return std::string(hz > 0 ? b : "");
  };
  for (const SensorSet& s : sensor_sets()) {
    const SensorDensities& d = s.density;
    const SensorResponse& r = s.response;
    char line[512];
    std::snprintf(line, sizeof line,
                  "\n  %s: accelerometers %g m/s^2/sqrt(Hz)%s, tilt %g rad/sqrt(Hz)%s%s, gyro %g rad/s/sqrt(Hz)%s, "
                  "gaps %g m/sqrt(Hz)%s, force sensors %g N/sqrt(Hz)%s",
                  s.name, d.accel, bw(r.accel_hz).c_str(), d.tilt, bw(r.tilt_hz).c_str(),
                  r.tilt_reads_lateral_acceleration ? " (an inclinometer: reads theta - a_lat/g)" : "", d.rate,
                  bw(r.rate_hz).c_str(), d.gap, bw(r.gap_hz).c_str(), d.force, bw(r.force_hz).c_str());
    h += line;
  }
  return h;
}

const SensorSet& chosen_sensor_set(const ControlOptions& o) {
  try {
    return sensor_set(o.sensors);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--sensors: ") + e.what());
  }
}
}  // namespace

void add_control_options(CLI::App& app, ControlOptions& o) {
  app.add_option("--control-rate", o.control_rate_hz, "controller tick rate (Hz), zero-order hold")
      ->check(positive("Hz"))
      ->capture_default_str();
  app.add_option("--sensors", o.sensors, sensors_help())
      ->check(CLI::Validator(
          [](std::string& v) {
            try {
              sensor_set(v);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "SET", "sensor set"))
      ->capture_default_str();
  app.add_option("--noise", o.noise, "sensor noise: on (the densities of --sensors) or off")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--noise-scale", o.noise_scale, "the sensor noise densities times this factor")
      ->check(positive(""))
      ->capture_default_str();
  app.add_option("--delay", o.delay_s, "measurement delay (s), a whole number of control periods")
      ->check(non_negative("s"))
      ->capture_default_str();
  app.add_option("--smc", o.smc, "IM-SMC law parameters KEY=VALUE,...: " + im_smc_parameter_help() +
                                 "; see docs/control.md");
  app.add_option("--adapt", o.adapt, "im-smc: on estimates the car's mass (kg) and tilt inertia (kg m^2) online (RLS "
                                     "in the control tick) and moves the law to the identified model corrected for them")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--rail-map-shift", o.rail_map_shift_s, "im-smc-map: the rail map's position registration error, as "
                                                         "a time (s, within +-0.1; at v m/s it is v times this in m)")
      ->check(within(-0.1, 0.1, "s"))
      ->capture_default_str();
  app.add_option("--rail-map-error", o.rail_map_error_m, "im-smc-map: the rail map's own error, white (m RMS per "
                                                         "control sample, at most 0.01)")
      ->check(within(0, 0.01, "m"))
      ->capture_default_str();
  app.add_option("--experiment", o.experiment, "im-smc: the identification experiment of its model: " +
                                             experiment_names() + " (docs/identification.md)")
      ->check([](const std::string& v) {
        try {
          parse_experiment(v);
          return std::string();
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
      })
      ->capture_default_str();
  app.add_option("--smc-model", o.smc_model, "im-smc: the identified model its law and observer are designed on: "
                                             "subspace (PO-MOESP) or eq15 (the paper's Eq. 15 least squares, realised "
                                             "by Ho-Kalman; docs/identification.md)")
      ->check(CLI::IsMember({"subspace", "eq15"}))
      ->capture_default_str();
  app.add_option("--actuator-lag", o.actuator_lag_s, "first-order time constant of the guide-shoe actuators (s)")
      ->check(non_negative("s"))
      ->capture_default_str();
}

namespace {
// --smc KEY=VALUE,...: each key and its range from the law's parameter table
ImSmcOptions parse_smc(const std::string& spec) {
  ImSmcOptions o;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double v = 0;
    try {
      size_t used = 0;
      if (eq == std::string::npos) throw std::invalid_argument("no value");
      v = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError("--smc: '" + item + "' is not KEY=NUMBER");
    }
    const ImSmcParameter* p = nullptr;
    try {
      p = &im_smc_parameter(key);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("--smc: ") + e.what());
    }
    if (const std::string e = p->check(v); !e.empty()) throw InputError("--smc " + key + "=" + item.substr(eq + 1) + ": " + e);
    p->set(o, v);
  }
  return o;
}
}  // namespace

namespace {
// "a, b or c"
std::string one_of(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}
}  // namespace

void check_controller_flags(const std::vector<std::string>& names, const ControlOptions& o, const std::string& flag) {
  auto any = [&](bool ControllerEntry::*property) {
    return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return controller_entry(n).*property; });
  };
  if (o.adapt == "on" && !any(&ControllerEntry::supports_adaptation))
    throw InputError("--adapt on is for " + one_of(controllers_where(&ControllerEntry::supports_adaptation)) +
                     ": name one with " + flag);
  if (o.smc_model != ControlOptions{}.smc_model && !any(&ControllerEntry::needs_identified_model))
    throw InputError("--smc-model is for " + one_of(controllers_where(&ControllerEntry::needs_identified_model)) +
                     ": name one with " + flag);
  if (o.experiment != ControlOptions{}.experiment && !any(&ControllerEntry::needs_identified_model))
    throw InputError("--experiment is for " + one_of(controllers_where(&ControllerEntry::needs_identified_model)) +
                     ": name one with " + flag);
  if (o.smc.find("map_feedforward") != std::string::npos && !any(&ControllerEntry::uses_rail_map))
    throw InputError("--smc map_feedforward is for " + one_of(controllers_where(&ControllerEntry::uses_rail_map)) +
                     ": name one with " + flag);
}

HostOptions host_options(const ControlOptions& o, uint64_t seed) {
  HostOptions h;
  h.control_rate_hz = o.control_rate_hz;
  h.noise.on = o.noise == "on";
  if (!(o.noise_scale > 0) || !std::isfinite(o.noise_scale)) throw InputError("--noise-scale must be positive");
  const SensorSet& set = chosen_sensor_set(o);
  static_cast<SensorDensities&>(h.noise) = set.density.scaled(o.noise_scale);
  h.sensors = set.response;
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
          {"density", {{"accel_mps2_per_sqrt_hz", d.accel},
                       {"tilt_rad_per_sqrt_hz", d.tilt},
                       {"rate_radps_per_sqrt_hz", d.rate},
                       {"gap_m_per_sqrt_hz", d.gap},
                       {"force_n_per_sqrt_hz", d.force}}},
          {"bandwidth_hz", {{"accel", r.accel_hz}, {"tilt", r.tilt_hz}, {"rate", r.rate_hz}, {"gap", r.gap_hz},
                            {"force", r.force_hz}}},
          {"tilt_reads_lateral_acceleration", r.tilt_reads_lateral_acceleration}};
}
}  // namespace

nlohmann::json control_settings_json(const ControlOptions& o, const EngineModel& engine) {
  return {{"rate_hz", o.control_rate_hz},
          {"sensor_noise", o.noise},
          {"sensor_noise_scale", o.noise_scale},
          {"sensors", sensors_json(o)},
          {"delay_s", o.delay_s},
          {"actuator_lag_s", o.actuator_lag_s},
          {"adapt", o.adapt},
          {"identification_experiment", o.experiment},
          {"smc_model", o.smc_model},
          {"rail_map_shift_s", o.rail_map_shift_s},
          {"rail_map_error_m", o.rail_map_error_m},
          {"force_limit_n", engine.parameters().u_max[0]}};
}

ControllerSetup controller_setup(const ControlOptions& o) {
  ControllerSetup s;
  s.control_period_s = 1.0 / o.control_rate_hz;
  s.actuator_lag_s = o.actuator_lag_s;
  s.smc = parse_smc(o.smc);
  s.smc.adapt = o.adapt == "on";
  // the filters assume the noise the host adds: the sensor set's densities (one
  // source of the densities, one set for every controller)
  const SensorNoise host = host_options(o, 0).noise;
  const SensorDensities assumed =
      host.on ? SensorDensities(host) : chosen_sensor_set(o).density.scaled(kNoiseOffFilterFraction);
  static_cast<SensorDensities&>(s.noise) = assumed;
  return s;
}

EngineModel load_engine(const CarOptions& o) { return EngineModel::load(o.mjcf, o.load); }

std::unique_ptr<RailExcitation> build_rail(const RailOptions& o, const EngineModel& engine, double duration_s) {
  RailContext ctx;
  ctx.duration_s = duration_s;
  ctx.speed_mps = o.speed_mps;
  ctx.h = engine.parameters().h;
  ctx.seed = o.seed;
  return make_rail(o.spec, ctx);
}

}  // namespace elevsim
