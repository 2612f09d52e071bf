#include "cases/sweep/sweep_spec.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "cases/case_pipeline.h"
#include "cases/control_option_rows.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "common/range_text.h"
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

// the file, parsed, with no table or key but [sweep] and [grid]
toml::table parse_sweep_file(const std::string& file) {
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
  return doc;
}

// [sweep]: the cases' default duration, the warm-up, a trip
SweepSpec sweep_settings(toml::table& doc, const std::string& file) {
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
  return spec;
}

// [grid], with no key but the known ones, and a trip's keys only with a trip
const toml::table& grid_table(toml::table& doc, const std::string& file, const SweepSpec& spec) {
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
  return *g;
}

// the [grid]'s lists, each key's default where it is missing, in the cases'
// order (the last varies fastest)
struct GridLists {
  std::vector<std::string> loads;
  std::vector<double> masses, speeds;
  std::vector<std::string> rails;
  std::vector<double> trip_heights, trip_speeds, trip_accelerations, trip_jerks;  // with [sweep] trip
  std::vector<uint64_t> seeds;
  std::vector<std::string> controllers;
  std::vector<double> limits, lags;
  std::vector<std::string> noises;
  std::vector<double> noise_scales, durations;
  std::vector<std::string> adapts, experiments;
  std::vector<std::optional<TripSpec>> trips;  // the trip_* lists' combinations; one none without a trip
  std::vector<std::string> design_models;
};

GridLists grid_lists(const toml::table& g, const std::string& file, const SweepSpec& spec) {
  GridLists l;
  l.loads = list<std::string>(g, file, "load", {"light"});
  l.masses = list<double>(g, file, "mass_kg", {0.0});
  l.speeds = list<double>(g, file, "speed_mps", {4.0});
  l.rails = list<std::string>(g, file, "rail", {spec.trip ? kDefaultShaftRail : "white"});
  const TripSpec base = spec.trip.value_or(TripSpec{});
  l.trip_heights = list<double>(g, file, "trip_height_m", {base.height_m});
  l.trip_speeds = list<double>(g, file, "trip_speed_mps", {base.speed_mps});
  l.trip_accelerations = list<double>(g, file, "trip_acceleration_mps2", {base.acceleration_mps2});
  l.trip_jerks = list<double>(g, file, "trip_jerk_mps3", {base.jerk_mps3});
  l.seeds = list<uint64_t>(g, file, "seed", {1});
  l.controllers = list<std::string>(g, file, "controller", {"passive"});
  l.limits = list<double>(g, file, "force_limit_n", {0.0});
  l.lags = list<double>(g, file, "actuator_lag_s", {0.005});
  l.noises = list<std::string>(g, file, "noise", {"on"});
  l.noise_scales = list<double>(g, file, "noise_scale", {1.0});
  l.durations = list<double>(g, file, "duration_s", {spec.duration_s});
  l.adapts = list<std::string>(g, file, "adapt", {"off"});
  l.experiments = list<std::string>(g, file, "experiment", {"installation"});
  l.design_models = list<std::string>(g, file, "design_model", {"identified"});
  return l;
}

// each trip of the grid, checked as --trip checks it (the key in the message);
// one none without a trip
std::vector<std::optional<TripSpec>> grid_trips(const GridLists& l, const std::string& file, const SweepSpec& spec) {
  const TripSpec base = spec.trip.value_or(TripSpec{});
  std::vector<std::optional<TripSpec>> trips;
  for (double h : l.trip_heights)
    for (double v : l.trip_speeds)
      for (double acc : l.trip_accelerations)
        for (double j : l.trip_jerks) {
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
  return trips;
}

// a library error's {field} text after the file's own words (literal)
InputError with_prefix(const std::string& prefix, const InputError& e) {
  return InputError::about_fields(InputError::literal(prefix) + field_text_of(e));
}

// the durations of a grid without a trip (a trip's record is the trip): finite,
// and a steady window after the warm-up
void check_durations(const GridLists& l, const toml::table& g, const std::string& file, const SweepSpec& spec) {
  for (double d : spec.trip ? std::vector<double>{} : l.durations) {
    const std::string at = g.contains("duration_s") ? where(file, *g.get("duration_s")) + ": grid.duration_s: "
                                                    : file + ": sweep.duration_s " + number_text(d, 12) + ": ";
    if (!(std::isfinite(d) && d <= kMaxSweepDuration_s))
      throw InputError(at + "durations must be finite, at most 1e5 s");
    try {
      check_steady_window(d, spec.warmup_s);
    } catch (const InputError& e) {
      throw with_prefix(at + "with sweep.warmup_s " + number_text(spec.warmup_s, 12) + " s: ", e);
    }
  }
}

// every value in its range, as every command checks it (ControlOptions::validate,
// LoadCase::validate), here with the file's line
void check_grid_values(const GridLists& l, const toml::table& g, const std::string& file, const SweepSpec& spec) {
  auto check = [&](bool ok, const char* key, const std::string& what) {
    if (!ok) throw InputError(where(file, *g.get(key)) + ": grid." + key + ": " + what);
  };
  for (const auto& x : l.loads) check(x == "light" || x == "heavy", "load", "'" + x + "' is not light or heavy");
  for (double m : l.masses)
    check((m > 0 && std::isfinite(m)) || (m == 0 && !g.contains("mass_kg")), "mass_kg",
          "masses must be positive and finite (kg)");
  for (double v : l.speeds)
    check(v > 0 && v <= kMaxCarSpeed_mps, "speed_mps",
          "speeds must be " + range_text(0, kMaxCarSpeed_mps, true, "m/s"));
  for (double f : l.limits)
    check((f >= kMinForceLimit_n && f <= kMaxForceLimit_n) || (f == 0 && !g.contains("force_limit_n")), "force_limit_n",
          "limits must be " + range_text(kMinForceLimit_n, kMaxForceLimit_n, false, "N"));
  // the control options' own ranges and names (cases/control_option_rows.h)
  const ControlOptionRow &lag = control_option_row("actuator_lag_s"), &noise = control_option_row("noise"),
                         &scale = control_option_row("noise_scale"), &basis = control_option_row("design_model");
  for (double t : l.lags) check(lag.refusal(t).empty(), "actuator_lag_s", "lags " + lag.refusal(t));
  for (const auto& n : l.noises) check(noise.refusal(n).empty(), "noise", "'" + n + "' is not " + noise.choice_list());
  for (double x : l.noise_scales) check(scale.refusal(x).empty(), "noise_scale", "scales " + scale.refusal(x));
  for (const auto& r : spec.trip ? std::vector<std::string>{} : l.rails) {  // a trip's rails are the shaft's
    try {
      check_rail_spec(r);
    } catch (const InputError& e) {
      throw with_prefix(where(file, *g.get("rail")) + ": grid.rail: '" + r + "': ", e);
    }
  }
  for (const auto& a : l.adapts) check(a == "on" || a == "off", "adapt", "'" + a + "' is not on or off");
  for (const auto& e : l.experiments)
    check(std::any_of(experiment_entries().begin(), experiment_entries().end(),
                      [&](const ExperimentEntry& x) { return e == x.name; }),
          "experiment", "'" + e + "' is not " + experiment_names());
  for (const auto& b : l.design_models)
    check(basis.refusal(b).empty(), "design_model", "'" + b + "' is not " + basis.choice_list());
  check_durations(l, g, file, spec);
  for (const auto& c : l.controllers) check(is_controller(c), "controller", "unknown controller '" + c + "'");
}

// the grid's indices, one per list, in the cases' order
enum GridAxis {
  kLoad,
  kMass,
  kSpeed,
  kRail,
  kSeed,
  kController,
  kLimit,
  kLag,
  kNoise,
  kNoiseScale,
  kDuration,
  kAdapt,
  kExperiment,
  kTrip,
  kDesignModel,
  kAxes
};

std::array<size_t, kAxes> grid_sizes(const GridLists& l) {
  return {l.loads.size(),       l.masses.size(), l.speeds.size(),      l.rails.size(),  l.seeds.size(),
          l.controllers.size(), l.limits.size(), l.lags.size(),        l.noises.size(), l.noise_scales.size(),
          l.durations.size(),   l.adapts.size(), l.experiments.size(), l.trips.size(),  l.design_models.size()};
}

// a controller takes the combination: adapt, a paper experiment and the
// analytic basis only for a controller that has a use for them
bool takes(const ControllerEntry& e, const std::string& adapt, const std::string& experiment,
           const std::string& basis) {
  return (adapt == "off" || takes_option(e, "adapt")) &&
         (experiment == "installation" || e.needs_identified_model || (e.uses_design_basis && basis == "identified")) &&
         (basis == "identified" || e.uses_design_basis);
}

// the case at grid index `i`: its description (as sweep_row runs it) and its parameter values
SweepCase grid_case(long id, const GridLists& l, const std::array<size_t, kAxes>& i, const SweepSpec& spec) {
  const std::optional<TripSpec>& trip = l.trips[i[kTrip]];
  const std::string &experiment = l.experiments[i[kExperiment]], &adapt = l.adapts[i[kAdapt]];
  SweepCase c;
  c.id = id;
  CaseDescription& d = c.description;
  d.car.load.load = l.loads[i[kLoad]];
  d.car.load.mass_kg = l.masses[i[kMass]];         // 0: the load case's
  d.car.load.force_limit_n = l.limits[i[kLimit]];  // 0: the model's
  d.controller = l.controllers[i[kController]];
  d.rail.spec = l.rails[i[kRail]];
  d.rail.seed = l.seeds[i[kSeed]];
  d.rail.speed_mps = l.speeds[i[kSpeed]];
  control_option_row("noise").choose(d.control, l.noises[i[kNoise]]);
  d.control.noise_scale = l.noise_scales[i[kNoiseScale]];
  d.control.actuator_lag_s = l.lags[i[kLag]];
  d.control.law_options["adapt"] = adapt;
  // the installation is a commissioning of its own, the default; the other
  // experiments are the paper's (cases/case_options.h)
  if (experiment != "installation") {
    d.control.commissioning = Commissioning::Paper;
    d.control.experiment = experiment;
  }
  control_option_row("design_model").choose(d.control, l.design_models[i[kDesignModel]]);
  d.duration_s = l.durations[i[kDuration]];
  d.warmup_s = spec.warmup_s;
  if (trip) set_trip(d, *trip);  // its speed, and its record's length and indicators' start
  c.parameters = {std::to_string(id),
                  d.car.load.load,
                  number_text(d.car.load.mass_kg, 12),
                  number_text(d.rail.speed_mps, 12),
                  d.rail.spec,
                  std::to_string(d.rail.seed),
                  d.controller,
                  number_text(d.car.load.force_limit_n, 12),
                  number_text(d.control.actuator_lag_s, 12),
                  l.noises[i[kNoise]],
                  number_text(d.control.noise_scale, 12),
                  number_text(d.duration_s, 12),
                  adapt,
                  experiment,
                  trip ? number_text(trip->height_m, 12) : "",
                  trip ? number_text(trip->speed_mps, 12) : "",
                  trip ? number_text(trip->acceleration_mps2, 12) : "",
                  trip ? number_text(trip->jerk_mps3, 12) : "",
                  l.design_models[i[kDesignModel]]};
  return c;
}

// every combination a controller takes, numbered in the grid's order (the last list varying fastest)
std::vector<SweepCase> grid_cases(const GridLists& l, const SweepSpec& spec, const std::string& file) {
  const std::array<size_t, kAxes> n = grid_sizes(l);
  double combinations = 1;  // the cases are held in memory: bound their number
  for (size_t k : n) combinations *= k;
  if (combinations > kMaxSweepCases)
    throw InputError(file + ": the [grid] lists give " + number_text(combinations, 12) + " combinations (at most " +
                     number_text(kMaxSweepCases, 12) + "); split the sweep into several files");
  std::vector<SweepCase> cases;
  std::array<size_t, kAxes> i{};
  for (bool more = true; more;) {
    if (takes(controller_entry(l.controllers[i[kController]]), l.adapts[i[kAdapt]], l.experiments[i[kExperiment]],
              l.design_models[i[kDesignModel]]))
      cases.push_back(grid_case(static_cast<long>(cases.size()), l, i, spec));
    more = false;
    for (int k = kAxes - 1; k >= 0 && !more; --k) {
      if (++i[k] < n[k])
        more = true;
      else
        i[k] = 0;
    }
  }
  if (cases.empty())
    throw InputError(file +
                     ": the [grid] gives no case (each combination is one a controller does not take: adapt, "
                     "experiment or design_model with a controller that has no use for it)");
  return cases;
}

}  // namespace

SweepSpec read_sweep(const std::string& file) {
  toml::table doc = parse_sweep_file(file);
  SweepSpec spec = sweep_settings(doc, file);
  const toml::table& g = grid_table(doc, file, spec);
  GridLists lists = grid_lists(g, file, spec);
  check_grid_values(lists, g, file, spec);
  lists.trips = grid_trips(lists, file, spec);
  spec.cases = grid_cases(lists, spec, file);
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

}  // namespace elevsim
