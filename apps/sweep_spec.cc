#include "apps/sweep_spec.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "apps/flag_names.h"
#include "cases/case_pipeline.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "controllers/controller_registry.h"
#include "plugin/identification_experiment.h"
#include "plugin/rail_sources.h"
#include "plugin/shaft_rails.h"

namespace elevsim {

namespace {

std::string where(const std::string& file, const toml::node& n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

template <class T>
std::vector<T> list(const toml::table& grid, const std::string& file, const char* key, std::vector<T> fallback) {
  const toml::node* n = grid.get(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) throw InputError(where(file, *n) + ": grid." + key + " must be a list, e.g. " + key + " = [...]");
  if (a->empty()) throw InputError(where(file, *n) + ": grid." + key + " is empty: the sweep would have no cases");
  std::vector<T> out;
  for (const toml::node& e : *a) {
    if constexpr (std::is_same_v<T, std::string>) {
      if (!e.is_string()) throw InputError(where(file, e) + ": grid." + key + " holds strings");
      out.push_back(*e.value<std::string>());
    } else if constexpr (std::is_same_v<T, double>) {
      if (!e.is_number()) throw InputError(where(file, e) + ": grid." + key + " holds numbers");
      out.push_back(*e.value<double>());
    } else {
      if (!e.is_integer() || *e.value<int64_t>() < 0)
        throw InputError(where(file, e) + ": grid." + key + " holds non-negative integers");
      out.push_back(static_cast<T>(*e.value<int64_t>()));
    }
  }
  return out;
}

}  // namespace

SweepSpec read_sweep(const std::string& file) {
  toml::table doc;
  try {
    doc = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw InputError(file + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  for (const auto& [k, v] : doc)
    if (k != "sweep" && k != "grid")
      throw InputError(where(file, v) + ": unknown table or key '" + std::string(k.str()) +
                       "' (use [sweep] and [grid])");
  SweepSpec spec;
  if (const toml::table* s = doc["sweep"].as_table()) {
    for (const auto& [k, v] : *s) {
      const std::string key(k.str());
      if (key == "trip") {
        if (!v.is_string()) throw InputError(where(file, v) + ": sweep.trip must be a string, as --trip takes it");
        try {
          spec.trip = parse_trip_spec(*v.value<std::string>());
        } catch (const std::invalid_argument& e) {
          throw InputError(where(file, v) + ": sweep.trip: " + e.what());
        }
        continue;
      }
      if (key != "duration_s" && key != "warmup_s")
        throw InputError(where(file, v) + ": unknown key sweep." + key + " (duration_s, warmup_s, trip)");
      if (!v.is_number()) throw InputError(where(file, v) + ": sweep." + key + " must be a number (s)");
      (key == "duration_s" ? spec.duration_s : spec.warmup_s) = *v.value<double>();
    }
  } else if (doc.contains("sweep")) {
    throw InputError(where(file, *doc.get("sweep")) + ": sweep must be a table: [sweep]");
  }
  if (spec.trip)
    if (const toml::table* t = doc["sweep"].as_table())
      for (const char* key : {"duration_s", "warmup_s"})
        if (t->contains(key))
          throw InputError(where(file, *t->get(key)) + ": sweep." + key +
                           " does not combine with sweep.trip: the "
                           "trip sets the record's length and the indicators' start (the motion's)");
  if (!(spec.duration_s > 0)) throw InputError(file + ": sweep.duration_s must be positive");
  if (!(spec.warmup_s >= 0 && spec.warmup_s < spec.duration_s))
    throw InputError(file + ": sweep.warmup_s must be in [0, duration_s)");
  const toml::table* g = doc["grid"].as_table();
  if (!g) throw InputError(file + ": no [grid] table: name at least one list of values");
  static const std::vector<std::string> keys = {
      "load",           "mass_kg",       "speed_mps",      "rail",
      "seed",           "controller",    "force_limit_n",  "actuator_lag_s",
      "noise",          "noise_scale",   "duration_s",     "adapt",
      "experiment",     "trip_height_m", "trip_speed_mps", "trip_acceleration_mps2",
      "trip_jerk_mps3", "design_model"};
  for (const auto& [k, v] : *g)
    if (std::find(keys.begin(), keys.end(), std::string(k.str())) == keys.end())
      throw InputError(
          where(file, v) + ": unknown key grid." + std::string(k.str()) +
          " (load, mass_kg, speed_mps, rail, seed, controller, force_limit_n, actuator_lag_s, noise, noise_scale, "
          "duration_s, adapt, experiment, trip_height_m, trip_speed_mps, trip_acceleration_mps2, "
          "trip_jerk_mps3, design_model)");
  static const std::vector<std::string> trip_keys = {"trip_height_m", "trip_speed_mps", "trip_acceleration_mps2",
                                                     "trip_jerk_mps3"};
  for (const auto& key : trip_keys)
    if (g->contains(key) && !spec.trip)
      throw InputError(where(file, *g->get(key)) + ": grid." + key +
                       " varies a trip: give the trip in [sweep] as "
                       "trip = \"height=H,speed=V,acceleration=A,jerk=J\"");
  if (spec.trip)
    for (const char* key : {"speed_mps", "duration_s"})
      if (g->contains(key))
        throw InputError(where(file, *g->get(key)) + ": grid." + key +
                         " does not combine with sweep.trip: vary "
                         "trip_speed_mps; the record lasts the trip");
  const auto loads = list<std::string>(*g, file, "load", {"light"});
  const auto masses = list<double>(*g, file, "mass_kg", {0.0});
  const auto speeds = list<double>(*g, file, "speed_mps", {4.0});
  const auto rails = list<std::string>(*g, file, "rail", {spec.trip ? kDefaultShaftRail : "white"});
  const TripSpec base = spec.trip.value_or(TripSpec{});
  const auto trip_heights = list<double>(*g, file, "trip_height_m", {base.height_m});
  const auto trip_speeds = list<double>(*g, file, "trip_speed_mps", {base.speed_mps});
  const auto trip_accelerations = list<double>(*g, file, "trip_acceleration_mps2", {base.acceleration_mps2});
  const auto trip_jerks = list<double>(*g, file, "trip_jerk_mps3", {base.jerk_mps3});
  const auto seeds = list<uint64_t>(*g, file, "seed", {1});
  const auto controllers = list<std::string>(*g, file, "controller", {"passive"});
  const auto limits = list<double>(*g, file, "force_limit_n", {0.0});
  const auto lags = list<double>(*g, file, "actuator_lag_s", {0.005});
  const auto noises = list<std::string>(*g, file, "noise", {"on"});
  const auto noise_scales = list<double>(*g, file, "noise_scale", {1.0});
  const auto durations = list<double>(*g, file, "duration_s", {spec.duration_s});
  const auto adapts = list<std::string>(*g, file, "adapt", {"off"});
  const auto experiments = list<std::string>(*g, file, "experiment", {"installation"});
  const auto design_models = list<std::string>(*g, file, "design_model", {"identified"});
  auto check = [&](bool ok, const char* key, const std::string& what) {
    if (!ok) throw InputError(where(file, *g->get(key)) + ": grid." + key + ": " + what);
  };
  for (const auto& l : loads) check(l == "light" || l == "heavy", "load", "'" + l + "' is not light or heavy");
  // the ranges every command checks (ControlOptions::validate, LoadCase::validate), here with the file's line
  for (double m : masses)
    check((m > 0 && std::isfinite(m)) || (m == 0 && !g->contains("mass_kg")), "mass_kg",
          "masses must be positive and finite (kg)");
  for (double v : speeds)
    check(v > 0 && v <= kMaxCarSpeed_mps, "speed_mps", "speeds must be within 0..30 (m/s), above 0");
  for (double f : limits)
    check((f >= 1 && f <= 1e6) || (f == 0 && !g->contains("force_limit_n")), "force_limit_n",
          "limits must be within 1..1e6 (N)");
  for (double t : lags) check(t >= 0 && t <= kMaxActuatorLag_s, "actuator_lag_s", "lags must be within 0..1 (s)");
  for (const auto& n : noises) check(n == "on" || n == "off", "noise", "'" + n + "' is not on or off");
  for (double x : noise_scales)
    check(x > 0 && x <= kMaxNoiseScale, "noise_scale", "scales must be within 0..1000, above 0");
  for (const auto& r : spec.trip ? std::vector<std::string>{} : rails) {  // a trip's rails are the shaft's
    try {
      check_rail_spec(r);
    } catch (const InputError& e) {
      check(false, "rail", "'" + r + "': " + user_message(e));
    }
  }
  for (const auto& a : adapts) check(a == "on" || a == "off", "adapt", "'" + a + "' is not on or off");
  for (const auto& e : experiments)
    check(std::any_of(experiment_entries().begin(), experiment_entries().end(),
                      [&](const ExperimentEntry& x) { return e == x.name; }),
          "experiment", "'" + e + "' is not " + experiment_names());
  for (const auto& b : design_models)
    check(b == "identified" || b == "analytic", "design_model", "'" + b + "' is not identified or analytic");
  for (double d : spec.trip ? std::vector<double>{} : durations) {  // a trip's record is the trip
    std::string why;
    if (!(std::isfinite(d) && d <= kMaxSweepDuration_s)) {
      why = "durations must be finite, at most 1e5 s";
    } else {
      try {
        check_steady_window(d, spec.warmup_s);
      } catch (const InputError& e) {
        why = "with sweep.warmup_s " + number_text(spec.warmup_s, 12) + " s: " + user_message(e);
      }
    }
    if (why.empty()) continue;
    check(!g->contains("duration_s"), "duration_s", why);  // the grid's list, with its line
    throw InputError(file + ": sweep.duration_s " + number_text(d, 12) + ": " + why);
  }
  for (const auto& c : controllers) check(is_controller(c), "controller", "unknown controller '" + c + "'");
  // each trip of the grid, checked as --trip checks it (the key in the message)
  std::vector<std::optional<TripSpec>> trips;
  for (double h : trip_heights)
    for (double v : trip_speeds)
      for (double acc : trip_accelerations)
        for (double j : trip_jerks) {
          if (!spec.trip) {
            trips.push_back(std::nullopt);
            continue;
          }
          TripSpec t = base;
          t.height_m = h, t.speed_mps = v, t.acceleration_mps2 = acc, t.jerk_mps3 = j;
          if (const std::string e = t.validate(); !e.empty())
            throw InputError(file + ": the grid's trip (height " + number_text(h, 12) + " m, speed " +
                             number_text(v, 12) +
                             " m/s, "
                             "acceleration " +
                             number_text(acc, 12) + " m/s^2, jerk " + number_text(j, 12) + " m/s^3): " + e);
          trips.push_back(t);
        }

  // the cases are held in memory: bound their number
  double combinations = 1;
  for (size_t n : {loads.size(), masses.size(), speeds.size(), rails.size(), seeds.size(), controllers.size(),
                   limits.size(), lags.size(), noises.size(), noise_scales.size(), durations.size(), adapts.size(),
                   experiments.size(), trips.size(), design_models.size()})
    combinations *= n;
  if (combinations > kMaxSweepCases)
    throw InputError(file + ": the [grid] lists give " + number_text(combinations, 12) + " combinations (at most " +
                     number_text(kMaxSweepCases, 12) + "); split the sweep into several files");

  long id = 0;
  for (const auto& load : loads)
    for (double mass : masses)
      for (double speed : speeds)
        for (const auto& rail : rails)
          for (uint64_t seed : seeds)
            for (const auto& ctrl : controllers)
              for (double limit : limits)
                for (double lag : lags)
                  for (const auto& noise : noises)
                    for (double ns : noise_scales)
                      for (double dur : durations)
                        for (const auto& adapt : adapts)
                          for (const auto& exp : experiments)
                            for (const auto& trip : trips)
                              for (const auto& basis : design_models)
                                if ((adapt == "off" || controller_entry(ctrl).supports_adaptation) &&
                                    (exp == "installation" || controller_entry(ctrl).needs_identified_model ||
                                     (controller_entry(ctrl).uses_design_basis && basis == "identified")) &&
                                    (basis == "identified" || controller_entry(ctrl).uses_design_basis))
                                  spec.cases.push_back({id++, load, mass, trip ? trip->speed_mps : speed, rail, seed,
                                                        ctrl, limit, lag, noise, ns,
                                                        trip ? TripProfile(*trip).duration_s() : dur, adapt, exp, trip,
                                                        basis});
  if (spec.cases.empty())
    throw InputError(file +
                     ": the [grid] gives no case (each combination is one a controller does not take: adapt, "
                     "experiment or design_model with a controller that has no use for it)");
  return spec;
}

const std::vector<std::string>& sweep_parameter_columns() {
  static const std::vector<std::string> c = {"case",
                                             "load",
                                             "mass_kg",
                                             "speed_mps",
                                             "rail",
                                             "seed",
                                             "controller",
                                             "force_limit_n",
                                             "actuator_lag_s",
                                             "noise",
                                             "noise_scale",
                                             "duration_s",
                                             "adapt",
                                             "experiment",
                                             "trip_height_m",
                                             "trip_speed_mps",
                                             "trip_acceleration_mps2",
                                             "trip_jerk_mps3",
                                             "design_model"};
  return c;
}

std::vector<std::string> sweep_parameter_values(const SweepCase& c) {
  return {std::to_string(c.id),
          c.load,
          number_text(c.mass_kg, 12),
          number_text(c.speed_mps, 12),
          c.rail,
          std::to_string(c.seed),
          c.controller,
          number_text(c.force_limit_n, 12),
          number_text(c.actuator_lag_s, 12),
          c.noise,
          number_text(c.noise_scale, 12),
          number_text(c.duration_s, 12),
          c.adapt,
          c.experiment,
          c.trip ? number_text(c.trip->height_m, 12) : "",
          c.trip ? number_text(c.trip->speed_mps, 12) : "",
          c.trip ? number_text(c.trip->acceleration_mps2, 12) : "",
          c.trip ? number_text(c.trip->jerk_mps3, 12) : "",
          c.design_model};
}

}  // namespace elevsim
