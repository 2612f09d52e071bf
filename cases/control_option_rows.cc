#include "cases/control_option_rows.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/comma_list.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "common/range_text.h"

namespace elevsim {

namespace {

ControlOptionRow number_row(std::string field, std::string flag, double ControlOptions::*value, double lo, double hi,
                            bool above_lo, std::string unit, std::string help) {
  ControlOptionRow r;
  r.field = std::move(field);
  r.flag = std::move(flag);
  r.number = value;
  r.lo = lo;
  r.hi = hi;
  r.above_lo = above_lo;
  r.unit = std::move(unit);
  r.help = std::move(help);
  return r;
}

// an on/off choice held as a bool
ControlOptionRow on_off_row(std::string field, std::string flag, bool ControlOptions::*value, std::string help) {
  ControlOptionRow r;
  r.field = std::move(field);
  r.flag = std::move(flag);
  r.help = std::move(help);
  r.choices = {"on", "off"};
  r.chosen = [value](const ControlOptions& o) { return std::string(o.*value ? "on" : "off"); };
  r.choose = [value](ControlOptions& o, const std::string& name) { o.*value = name == "on"; };
  return r;
}

// a choice held as an enum E, named by `name_of`, its values `values` in the help's order
template <typename E>
ControlOptionRow enum_row(std::string field, std::string flag, E ControlOptions::*value, std::vector<E> values,
                          const char* (*name_of)(E), std::string help) {
  ControlOptionRow r;
  r.field = std::move(field);
  r.flag = std::move(flag);
  r.help = std::move(help);
  for (const E v : values) r.choices.push_back(name_of(v));
  r.chosen = [value, name_of](const ControlOptions& o) { return std::string(name_of(o.*value)); };
  r.choose = [value, values, name_of](ControlOptions& o, const std::string& name) {
    for (const E v : values)
      if (name == name_of(v)) o.*value = v;
  };
  return r;
}

// each set's densities and bandwidths, from the table
std::string sensors_help() {
  std::string h =
      "sensor set: noise densities and first-order bandwidths of datasheet classes (docs/control.md "
      "\"Sensor sets\"; no bandwidth given: unlimited):";
  auto bw = [](double hz) { return hz > 0 ? " to " + number_text(hz) + " Hz" : std::string(); };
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

ControlOptionRow sensors_row() {
  ControlOptionRow r;
  r.field = "sensors";
  r.flag = "--sensors";
  r.help = sensors_help();
  r.text = &ControlOptions::sensors;
  r.check_word = "SET";
  r.check_text = [](const std::string& name) {
    try {
      sensor_set(name);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  };
  return r;
}

ControlOptionRow experiment_row() {
  ControlOptionRow r;
  r.field = "experiment";
  r.flag = "--experiment";
  r.help = "im-smc: the identification experiment of its model: " + experiment_names() + " (docs/identification.md)";
  r.text = &ControlOptions::experiment;
  r.check_text = [](const std::string& name) { parse_experiment(name); };
  return r;
}

const char* const kCommissioningHelp =
    "how the car is identified for im-smc (and lqg, ga-lqr on the identified basis): installation (the "
    "parked car through the run's --sensors, zeroed at rest; docs/identification.md) or paper (the "
    "paper's setting, --experiment, reading states no car measures)";
const char* const kSmcModelHelp =
    "im-smc: the identified model its law and observer are designed on: subspace (PO-MOESP) or eq15 (the "
    "paper's Eq. 15 least squares, realised by Ho-Kalman; docs/identification.md)";
const char* const kDesignModelHelp =
    "what lqg and ga-lqr are designed on, and what the GA tunes ga-lqr and ga-smc against: identified (the "
    "model identified on the car for im-smc, same experiment and seed; the paper's setting) or analytic (the "
    "analytic car); lqr-oracle stays on the analytic model (docs/control.md 2)";

const char* const kObserverRailHelp =
    "how the observers of lqg, ga-lqr, im-smc and ga-smc on an identified model take the rail its sensors see "
    "directly: feedthrough (the same tick's rail as process and sensor noise, their cross covariance) or white "
    "(process noise alone, the earlier releases' filter); on the analytic car the same (docs/control.md 2a)";

// a row of the design's flags (after the kinds' own in the help)
ControlOptionRow design(ControlOptionRow r) {
  r.group = ControlOptionRow::Group::Design;
  return r;
}

std::vector<ControlOptionRow> make_rows() {
  const double inf = std::numeric_limits<double>::infinity();
  return {
      number_row("control_rate_hz", "--control-rate", &ControlOptions::control_rate_hz, 0, inf, true, "Hz",
                 "controller tick rate (Hz), zero-order hold"),
      sensors_row(),
      on_off_row("noise", "--noise", &ControlOptions::noise, "sensor noise: on (the densities of --sensors) or off"),
      number_row("noise_scale", "--noise-scale", &ControlOptions::noise_scale, 0, kMaxNoiseScale, true, "",
                 "the sensor noise densities times this factor"),
      on_off_row("sensor_bias", "--sensor-bias", &ControlOptions::sensor_bias, sensor_bias_help()),
      number_row("delay_s", "--delay", &ControlOptions::delay_s, 0, kMaxDelay_s, false, "s",
                 "measurement delay (s), a whole number of control periods"),
      design(experiment_row()),
      design(enum_row<Commissioning>("commissioning", "--commissioning", &ControlOptions::commissioning,
                                     {Commissioning::Paper, Commissioning::Installation}, commissioning_name,
                                     kCommissioningHelp)),
      design(enum_row<SmcModel>("smc_model", "--smc-model", &ControlOptions::smc_model,
                                {SmcModel::Subspace, SmcModel::Eq15}, smc_model_name, kSmcModelHelp)),
      design(enum_row<DesignBasis>("design_model", "--design-model", &ControlOptions::design_model,
                                   {DesignBasis::Identified, DesignBasis::Analytic}, design_basis_name,
                                   kDesignModelHelp)),
      design(enum_row<ObserverRail>("observer_rail", "--observer-rail", &ControlOptions::observer_rail,
                                    {ObserverRail::Feedthrough, ObserverRail::White}, observer_rail_name,
                                    kObserverRailHelp)),
      design(number_row("rail_map_shift_s", "--rail-map-shift", &ControlOptions::rail_map_shift_s, -0.1, 0.1, false,
                        "s",
                        "im-smc-map: the rail map's position registration error, as "
                        "a time (s, within +-0.1; at v m/s it is v times this in m)")),
      design(number_row("rail_map_error_m", "--rail-map-error", &ControlOptions::rail_map_error_m, 0, 0.01, false, "m",
                        "im-smc-map: the rail map's own error, white (m RMS per "
                        "control sample, at most 0.01)")),
      design(number_row("actuator_lag_s", "--actuator-lag", &ControlOptions::actuator_lag_s, 0, kMaxActuatorLag_s,
                        false, "s", "first-order time constant of the guide-shoe actuators (s)")),
  };
}

}  // namespace

std::string ControlOptionRow::range_text() const { return elevsim::range_text(lo, hi, above_lo, unit); }

std::string ControlOptionRow::refusal(double v) const {
  const bool allowed = std::isfinite(v) && (above_lo ? v > lo : v >= lo) && v <= hi;
  return allowed ? "" : "must be " + range_text();
}

std::string ControlOptionRow::refusal(const std::string& name) const {
  for (const std::string& c : choices)
    if (c == name) return "";
  return "use " + choice_list();
}

std::string ControlOptionRow::choice_list() const { return one_of(choices); }

std::string ControlOptionRow::value_text(const ControlOptions& o) const {
  if (number) return number_text(o.*number);
  if (text) return o.*text;
  return chosen(o);
}

const std::vector<ControlOptionRow>& control_option_rows() {
  static const std::vector<ControlOptionRow> rows = make_rows();
  return rows;
}

const ControlOptionRow& control_option_row(const std::string& field) {
  for (const ControlOptionRow& r : control_option_rows())
    if (r.field == field) return r;
  throw std::out_of_range("no control option row for " + field);
}

}  // namespace elevsim
