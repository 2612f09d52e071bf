#include "cases/case_pipeline.h"

#include "analysis/vibration_metrics.h"

namespace elevsim {

namespace {

double rail_duration_s(const CaseDescription& c) { return c.duration_s + c.rail_margin_s; }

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
  so.duration_s = c.duration_s;
  so.sample_rate_hz = c.sample_rate_hz;
  so.host = host_options(c.control, c.rail.seed);
  if (!hooks.simulation_label.empty() && hooks.progress) so.progress = hooks.progress(hooks.simulation_label);
  so.load_change = c.load_change;
  so.warnings = &r.engine_warnings;
  for (DiagnosticColumn& d : controller->diagnostic_columns()) so.extra.push_back({d.name, std::move(d.value)});
  r.timeseries = simulate_engine(plant, controller.get(), rail, so);

  if (const std::string key = controller->diagnostics_key(); !key.empty()) {
    nlohmann::json values = nlohmann::json::object();
    for (const DiagnosticValue& v : controller->diagnostic_values()) values[v.key] = v.value;
    r.diagnostics[key] = values;
  }
  if (c.with_metrics) {
    MetricsOptions mo;
    mo.warmup_s = c.warmup_s;
    r.indicators = vibration_metrics(r.timeseries, mo);
    r.actuator = actuator_metrics(r.timeseries, c.warmup_s);
  }
  r.final_controller = std::move(controller);
  return r;
}

}  // namespace

CaseResult run_case(const CaseDescription& c, const CaseHooks& hooks) {
  const EngineModel engine = load_engine(c.car);
  return run_case(engine, c, hooks);
}

CaseResult run_case(const EngineModel& engine, const CaseDescription& c, const CaseHooks& hooks,
                    SharedPreparation* shared) {
  // the rail first: a bad rail is refused before a long preparation
  const auto rail = build_rail(c.rail, engine, rail_duration_s(c));
  PreparedController prepared =
      shared ? shared->prepare(c.controller, engine, c.control, c.rail, c.preparation, hooks.progress)
             : prepare_controller(c.controller, engine, c.control, c.rail, c.preparation, hooks.progress);
  return simulate_prepared(engine, engine, c, std::move(prepared), *rail, hooks);
}

CaseResult run_prepared_case(const EngineModel& plant, const EngineModel& design, const CaseDescription& c,
                             const PreparedController& prepared, const CaseHooks& hooks) {
  const auto rail = build_rail(c.rail, design, rail_duration_s(c));
  return simulate_prepared(plant, design, c, prepared, *rail, hooks);
}

std::string describe_case_rail(const EngineModel& engine, const CaseDescription& c) {
  return build_rail(c.rail, engine, rail_duration_s(c))->describe();
}

}  // namespace elevsim
