#include "cases/compare_study.h"

#include <algorithm>
#include <thread>

#include "analysis/vibration_metrics.h"
#include "common/each_once.h"
#include "common/run_each.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

// every controller on one load's car, in turn (im-smc and im-smc-map share one identification)
void run_load(const CaseDescription& base, const std::vector<std::string>& names, int ga_threads, LoadCars& car,
              const CompareHooks& hooks) {
  CaseDescription d = base;
  d.car.load.load = car.load;
  d.preparation.ga.threads = ga_threads;  // the tunings' results do not depend on it
  SharedPreparation shared;
  for (const auto& name : names) {
    d.controller = name;
    const CaseResult r =
        run_case(*car.engine, d, hooks.each_case ? hooks.each_case(car.load + " car, " + name) : CaseHooks{}, &shared);
    ComparedCase c{name, r.timeseries, {}};
    const nlohmann::json& m = r.indicators;
    c.row = {
        {"load", car.load}, {"controller", name}, {"sensors", r.sensors_used}, {"reference_only", r.reference_only}};
    for (const MetricSource& k : metric_sources()) c.row[k.key] = m[k.key];
    c.row["ride_quality"] = m["ride_quality"];
    c.row.update(r.actuator);
    if (!r.prepared.report.empty()) car.preparation[name] = r.prepared.report;
    car.notes.insert(car.notes.end(), r.prepared.notes.begin(), r.prepared.notes.end());
    car.cases.push_back(std::move(c));
  }
  car.notes = each_once(car.notes);
  if (hooks.notes) hooks.notes(car.notes);
}

}  // namespace

void run_loads(const CaseDescription& base, const std::vector<std::string>& names, std::vector<LoadCars>& cars,
               const CompareHooks& hooks) {
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // while one load simulates (one thread), the other's GA takes the idle core too
  run_each(cars.size(), threads > 1, [&](size_t k) { run_load(base, names, threads, cars[k], hooks); });
}

nlohmann::json reductions(const std::vector<ComparedCase>& cases) {
  nlohmann::json reduction;
  const nlohmann::json& passive = cases.front().row;
  for (const auto& c : cases) {
    if (controller_entry(c.controller).baseline) continue;
    for (const MetricSource* ind : centre_of_mass_metrics())
      for (const char* stat : {"max", "rms", "fp"}) {
        const char* k = ind->key;
        const double p = passive[k][stat].get<double>(), v = c.row[k][stat].get<double>();
        reduction[c.controller][k][stat] = p > 0 ? 100.0 * (1 - v / p) : 0.0;
      }
  }
  return reduction;
}

nlohmann::json comparison_json(const CaseDescription& base, const std::vector<LoadCars>& cars,
                               const nlohmann::json& reduction, const nlohmann::json& control_settings) {
  nlohmann::json rows = nlohmann::json::array(), preparation;
  std::vector<std::string> notes;  // every load's, in load order
  for (const LoadCars& car : cars) {
    for (const auto& c : car.cases) rows.push_back(c.row);
    if (!car.preparation.is_null()) preparation[car.load] = car.preparation;
    notes.insert(notes.end(), car.notes.begin(), car.notes.end());
  }
  nlohmann::json j;
  j["rows"] = rows;
  j["reduction_percent"] = reduction;
  j["preparation"] = preparation;
  if (!notes.empty()) j["notes"] = notes;
  j["rail"] = base.rail.spec;
  j["seed"] = base.rail.seed;
  j["duration_s"] = base.duration_s;
  if (base.rail.trip) j["trip"] = trip_settings_json(*base.rail.trip);
  j["window_s"] = {base.warmup_s, base.duration_s};
  j["control"] = control_settings;
  j["units"] = indicator_units_json();
  j["units"].update(
      {{"fp", "unit^2/Hz (PSD peak)"}, {"force", "N"}, {"power_w", "W, mean of sum |u_i v_i| over the window"}});
  return j;
}

}  // namespace elevsim
