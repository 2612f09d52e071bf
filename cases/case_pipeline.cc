#include "cases/case_pipeline.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <sstream>

#include "analysis/ride_quality.h"
#include "analysis/vibration_metrics.h"
#include "common/input_error.h"

namespace elevsim {

namespace {

double rail_duration_s(const CaseDescription& c) { return record_duration_s(c) + c.rail_margin_s; }

// build -> simulate -> metrics on a rail built already
CaseResult simulate_prepared(const EngineModel& plant, const EngineModel& design, const CaseDescription& c,
                             PreparedController prepared, const RailExcitation& rail, const CaseHooks& hooks) {
  CaseResult r;
  r.prepared = std::move(prepared);
  std::unique_ptr<Controller> controller = build_controller(c.controller, design, r.prepared.setup, c.preparation);
  if (hooks.watch) controller = hooks.watch(std::move(controller));
  r.controller = controller->name();
  r.sensors_used = controller->sensors_used();
  r.reference_only = controller->uses_truth();
  r.rail = rail.describe();
  if (hooks.before_simulation) hooks.before_simulation(*controller, rail);

  SimulationOptions so;
  so.duration_s = record_duration_s(c);
  so.sample_rate_hz = c.sample_rate_hz;
  so.host = host_options(c.control, c.rail.seed);
  if (!hooks.simulation_label.empty() && hooks.progress) so.progress = hooks.progress(hooks.simulation_label);
  so.load_change = c.load_change;
  so.warnings = &r.engine_warnings;
  for (DiagnosticColumn& d : controller->diagnostic_columns()) so.extra.push_back({d.name, std::move(d.value)});
  const auto map = build_rail_map(c.rail);  // im-smc-map's own map of the shaft, when given
  if (map) so.host.rail_map = {0, 0, so.host.rail_map.seed, map.get()};
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  r.timeseries = simulate_engine(plant, controller.get(), rail, so);
  r.simulation_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.simulation_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if (c.rail.trip) add_trip_columns(r.timeseries, TripProfile(*c.rail.trip));

  if (const std::string key = controller->diagnostics_key(); !key.empty()) {
    nlohmann::json values = nlohmann::json::object();
    for (const DiagnosticValue& v : controller->diagnostic_values()) values[v.key] = v.value;
    r.diagnostics[key] = values;
  }
  if (c.with_metrics) {
    MetricsOptions mo;
    mo.warmup_s = indicator_start_s(c);
    r.indicators = vibration_metrics(r.timeseries, mo);
    r.actuator = actuator_metrics(r.timeseries, mo.warmup_s);
  }
  r.final_controller = std::move(controller);
  return r;
}

}  // namespace

void add_trip_columns(Table& ts, const TripProfile& trip) {
  std::vector<double> z, vz, az;
  for (double t : ts.column("t")) {
    const TripState s = trip.at(t);
    z.push_back(s.z);
    vz.push_back(s.v);
    az.push_back(s.a);
  }
  ts.add("z", z);
  ts.add("v_z", vz);
  ts.add("a_z", az);
}

void set_trip(CaseDescription& c, const TripSpec& trip) {
  const TripProfile profile(trip);
  c.rail.trip = trip;
  c.rail.speed_mps = trip.speed_mps;  // what the preparation sweeps the shaft at
  c.duration_s = profile.duration_s();
  c.warmup_s = profile.motion_start_s();
}

double record_duration_s(const CaseDescription& c) {
  return c.rail.trip ? TripProfile(*c.rail.trip).duration_s() : c.duration_s;
}

double indicator_start_s(const CaseDescription& c) {
  return c.rail.trip ? TripProfile(*c.rail.trip).motion_start_s() : c.warmup_s;
}

CaseResult run_case(const CaseDescription& c, const CaseHooks& hooks) {
  const EngineModel engine = load_engine(c.car);
  return run_case(engine, c, hooks);
}

void check_steady_window(double duration_s, double warmup_s) {
  auto number = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  if (!(warmup_s >= 0 && warmup_s < duration_s))
    throw InputError::about_fields("{warmup_s} " + number(warmup_s) + " s must be in [0, {duration_s} " +
                                   number(duration_s) + " s)");
  if (!(duration_s - warmup_s >= kMtvvWindow_s - 1e-9))
    throw InputError::about_fields("{warmup_s} " + number(warmup_s) + " s and {duration_s} " + number(duration_s) +
                                   " s leave a steady window of " + number(duration_s - warmup_s) +
                                   " s: the indicators need at least " + number(kMtvvWindow_s) +
                                   " s (the MTVV's running window)");
}

void CaseDescription::validate() const {
  const double d = record_duration_s(*this);
  if (!(d > 0) || !std::isfinite(d)) throw InputError::about_fields("{duration_s} must be a positive number (s)");
  if (with_metrics) check_steady_window(d, indicator_start_s(*this));
  control.validate();
  if (!(control.delay_s < d))
    throw InputError::about_fields("{delay_s} must be shorter than the record ({duration_s})");
}

CaseResult run_case(const EngineModel& engine, const CaseDescription& c, const CaseHooks& hooks,
                    SharedPreparation* shared) {
  c.validate();  // before the rail and the preparation
  check_control_rate(c.control, engine.timestep());
  // the rail first: a bad rail is refused before a long preparation
  const auto rail = build_rail(c.rail, engine, rail_duration_s(c));
  const RailOptions prep_rail = preparation_rail(c.rail);
  PreparedController prepared =
      shared ? shared->prepare(c.controller, engine, c.control, prep_rail, c.preparation, hooks.progress)
             : prepare_controller(c.controller, engine, c.control, prep_rail, c.preparation, hooks.progress);
  return simulate_prepared(engine, engine, c, std::move(prepared), *rail, hooks);
}

CaseResult run_prepared_case(const EngineModel& plant, const EngineModel& design, const CaseDescription& c,
                             const PreparedController& prepared, const CaseHooks& hooks) {
  c.validate();
  const auto rail = build_rail(c.rail, design, rail_duration_s(c));
  return simulate_prepared(plant, design, c, prepared, *rail, hooks);
}

std::string describe_case_rail(const EngineModel& engine, const CaseDescription& c) {
  return build_rail(c.rail, engine, rail_duration_s(c))->describe();
}

}  // namespace elevsim
