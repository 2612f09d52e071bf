#include "apps/common_options.h"

#include <cstdio>

#include "apps/flag_checks.h"
#include "apps/flag_names.h"
#include "common/input_error.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

const char* const kRailHelp =
    "rail excitation, terms summed with '+':\n"
    "  white[:rms=M,fmin=HZ,fmax=HZ]   band-limited Gaussian white noise at each roller (default\n"
    "                                  rms 1.9e-4 m, 0.5-30 Hz; calibrated to the paper's Table 3)\n"
    "  psd[:rms=M,lmin=M,lmax=M,slope=W]  spatial random profile per rail, PSD ~ n^-W between\n"
    "                                  wavelengths lmin..lmax (default 1e-4 m, 0.2-20 m, 2),\n"
    "                                  swept at --speed: bottom rollers follow the top ones\n"
    "  joints[:length=M,step=M,kink=RAD,blend=M,kink_mean=RAD]  rail joints (default 5 m, 2e-4 m, 2e-4 rad,\n"
    "                                  0.02 m); kinks kink_mean +- kink (default 0: random signs alone)\n"
    "  csv:FILE                        measured profile, columns height, left, right (m)\n"
    "  none                            straight rails";

void add_car_options(CLI::App& app, CarOptions& o) {
  app.add_option("--load", o.load.load,
                 "load case: light (Table 2: m_c 2000 kg, I_c 4048 kg m^2) or heavy "
                 "(+1000 kg rated load: 3000 kg, 6072 kg m^2)")
      ->check(CLI::IsMember({"light", "heavy"}))
      ->capture_default_str();
  app.add_option("--mass", o.load.mass_kg,
                 "override the car mass m_c (kg); the inertia scales with it unless "
                 "--inertia is given")
      ->check(positive("kg"));
  app.add_option("--inertia", o.load.inertia_kgm2, "override the car tilt inertia I_c (kg m^2)")
      ->check(positive("kg m^2"));
  app.add_option("--force-limit", o.load.force_limit_n,
                 "force limit of each guide-shoe actuator (N; default: the "
                 "model's forcerange, 300 N)")
      ->check(positive("N"));
  app.add_option("--mjcf", o.mjcf,
                 "MJCF file of a car with the structure of models/car.xml (default: the "
                 "built-in car)");
}

void add_rail_options(CLI::App& app, RailOptions& o) {
  app.add_option("--rail", o.spec, kRailHelp)->capture_default_str();
  app.add_option("--seed", o.seed, "random seed of the rail profile, a non-negative integer (same seed, same result)")
      ->check(seed_value())
      ->capture_default_str();
  app.add_option("--speed", o.speed_mps, "car speed along the rails (m/s, at most 30)")
      ->check(within(1e-3, kMaxCarSpeed_mps, "m/s"))
      ->capture_default_str();
}

void add_trip_option(CLI::App& app, std::string& text) {
  app.add_option("--trip", text,
                 std::string(kTripSpecHelp) + "; the rails are then the shaft's map over height (--rail, default " +
                     kDefaultShaftRail +
                     "), the record lasts the trip (no --duration, --warmup or "
                     "--speed), the indicators start with the motion, and timeseries.csv gains z (m), "
                     "v_z (m/s) and a_z (m/s^2)");
}

void apply_trip_option(const CLI::App& app, const std::string& text, CaseDescription& c) {
  if (app.count("--trip") == 0) return;
  for (const char* flag : {"--duration", "--warmup", "--speed"})
    if (app.get_option_no_throw(flag) && app.count(flag) > 0)
      throw InputError(std::string(flag) +
                       " does not combine with --trip: the trip sets the record's length, the "
                       "indicators' start (the motion's) and the speed");
  set_trip(c, parse_trip_flag(text));
  if (app.count("--rail") == 0) c.rail.spec = kDefaultShaftRail;
}

namespace {
// each set's densities and bandwidths, from the table
std::string sensors_help() {
  std::string h =
      "sensor set: noise densities and first-order bandwidths of datasheet classes (docs/control.md "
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

// --sensor-bias: each set's offsets, from the table
std::string sensor_bias_help() {
  std::string h =
      "sensor offsets: on adds each set's zero offsets, drawn per seed from a normal distribution of these standard "
      "deviations, and the observers estimate them (docs/control.md \"Sensor offsets\"); off: none:";
  for (const SensorSet& s : sensor_sets()) {
    const SensorBias& b = s.bias;
    char line[256];
    if (b.any())
      std::snprintf(line, sizeof line, "\n  %s: accelerometers %g m/s^2, tilt %g rad, gyro %g rad/s", s.name,
                    b.accel_mps2, b.tilt_rad, b.rate_radps);
    else
      std::snprintf(line, sizeof line, "\n  %s: none", s.name);
    h += line;
  }
  return h;
}
}  // namespace

void add_preparation_file_options(CLI::App& app, PreparationOptions& prep, const std::string& identified_scope,
                                  const std::string& tuned_scope) {
  app.add_option("--identified", prep.identified_file,
                 "im-smc and the controllers on --design-model identified: identified_model.json written by elevsim "
                 "identify or run" +
                     identified_scope + " (default: identify the car first)")
      ->check(CLI::ExistingFile);
  for (const TunedPart* part : tuned_parts())
    app.add_option(part->flag, prep.tuned_files[part->key],
                   part->file_help + ", written by elevsim run" + tuned_scope + " (default: the GA tunes it first)")
        ->check(CLI::ExistingFile);
}

namespace {

// the control tick's rate and the sensors it reads: set, noise, offsets, delay
void add_sensor_options(CLI::App& app, ControlOptions& o) {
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
  app.add_option("--sensor-bias", o.sensor_bias, sensor_bias_help())
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app.add_option("--delay", o.delay_s, "measurement delay (s), a whole number of control periods")
      ->check(non_negative("s"))
      ->capture_default_str();
}

// what the laws are designed on and take: the sliding-mode parameters, the
// adaptation, the identification and its commissioning, the design basis, the rail map
void add_design_options(CLI::App& app, ControlOptions& o) {
  for (const LawOption* opt : law_options()) {  // each kind's own (controllers/kinds/)
    std::string& value = o.law_options.emplace(opt->key, opt->fallback).first->second;
    CLI::Option* flag = app.add_option(opt->flag, value, opt->help);
    if (!opt->choices.empty()) flag->check(CLI::IsMember(opt->choices))->capture_default_str();
  }
  app.add_option(
         "--experiment", o.experiment,
         "im-smc: the identification experiment of its model: " + experiment_names() + " (docs/identification.md)")
      ->check([](const std::string& v) {
        try {
          parse_experiment(v);
          return std::string();
        } catch (const InputError& e) {
          return user_message(e);
        }
      })
      ->capture_default_str();
  app.add_option("--commissioning", o.commissioning,
                 "how the car is identified for im-smc (and lqg, ga-lqr on the identified basis): installation (the "
                 "parked car through the run's --sensors, zeroed at rest; docs/identification.md) or paper (the "
                 "paper's setting, --experiment, reading states no car measures)")
      ->check(CLI::IsMember({"paper", "installation"}))
      ->capture_default_str();
  app.add_option("--smc-model", o.smc_model,
                 "im-smc: the identified model its law and observer are designed on: "
                 "subspace (PO-MOESP) or eq15 (the paper's Eq. 15 least squares, realised "
                 "by Ho-Kalman; docs/identification.md)")
      ->check(CLI::IsMember({"subspace", "eq15"}))
      ->capture_default_str();
  app.add_option("--design-model", o.design_model,
                 "what lqg and ga-lqr are designed on, and what the GA tunes ga-lqr and ga-smc against: identified "
                 "(the model identified on the car for im-smc, same experiment and seed; the paper's setting) or "
                 "analytic (the analytic car); lqr-oracle stays on the analytic model (docs/control.md 2)")
      ->check(CLI::IsMember({design_basis_name(DesignBasis::Identified), design_basis_name(DesignBasis::Analytic)}))
      ->capture_default_str();
  app.add_option("--rail-map-shift", o.rail_map_shift_s,
                 "im-smc-map: the rail map's position registration error, as "
                 "a time (s, within +-0.1; at v m/s it is v times this in m)")
      ->check(within(-0.1, 0.1, "s"))
      ->capture_default_str();
  app.add_option("--rail-map-error", o.rail_map_error_m,
                 "im-smc-map: the rail map's own error, white (m RMS per "
                 "control sample, at most 0.01)")
      ->check(within(0, 0.01, "m"))
      ->capture_default_str();
}

}  // namespace

void add_control_options(CLI::App& app, ControlOptions& o) {
  add_sensor_options(app, o);
  add_design_options(app, o);
  app.add_option("--actuator-lag", o.actuator_lag_s, "first-order time constant of the guide-shoe actuators (s)")
      ->check(non_negative("s"))
      ->capture_default_str();
}

}  // namespace elevsim
