#include "cases/run_study.h"

#include <cmath>
#include <string>

#include "analysis/vibration_metrics.h"
#include "cases/case_options.h"
#include "common/input_error.h"
#include "plugin/engine_simulation.h"

namespace elevsim {

double rms_from(const Table& ts, const std::string& c, double from) {
  const auto& t = ts.column("t");
  const auto& v = ts.column(c);
  double s = 0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= from) s += v[k] * v[k], ++n;
  return n ? std::sqrt(s / n) : 0.0;
}

// metrics.json's online_identification: the identifier's settings, and over
// the indicator window its one-step prediction errors against the engine's outputs
nlohmann::json online_identification_json(const OnlineIdentifier& online, const Table& ts, double from) {
  return {{"p", online.options().p},
          {"sample_time_s", online.sample_time_s()},
          {"memory_s", online.options().memory_s},
          {"forgetting_factor", online.forgetting_factor()},
          {"regressors", online.regressors()},
          {"updates", online.updates()},
          {"inputs", {"u1", "u2", "u3", "u4", "xr1 (rail map)", "xr2 (rail map)", "xr3 (rail map)", "xr4 (rail map)"}},
          {"outputs", {"theta", "x_c_ddot", "theta_ddot"}},
          // over the indicator window: the one-step prediction error and the output it predicts
          {"prediction_error_rms",
           {{"theta_rad", rms_from(ts, "rls_error_theta", from)},
            {"x_c_ddot_m_s2", rms_from(ts, "rls_error_xddot_c", from)},
            {"theta_ddot_rad_s2", rms_from(ts, "rls_error_theta_ddot", from)}}},
          // of the engine's true outputs; the errors are against the sensors' block means, noise included
          {"engine_output_rms",
           {{"theta_rad", rms_from(ts, "theta", from)},
            {"x_c_ddot_m_s2", rms_from(ts, "a_com", from)},
            {"theta_ddot_rad_s2", rms_from(ts, "theta_ddot", from)}}},
          {"covariance_trace", online.covariance_trace()}};
}

// metrics.json: the indicators, the controller and its preparation (its
// notes once each, `notes`), the car,
// the rail and the control settings
nlohmann::json run_metrics(const CaseResult& r, const CaseDescription& c, const EngineModel& engine,
                           const OnlineIdentifier* online, const std::vector<std::string>& notes) {
  const Table& ts = r.timeseries;
  const LoadChange& change = c.load_change;
  nlohmann::json metrics = r.indicators;
  metrics["controller"] = r.controller;
  metrics["controller_sensors"] = r.sensors_used;
  if (!r.prepared.report.empty()) metrics["controller_preparation"] = r.prepared.report;
  if (!r.prepared.notes.empty()) metrics["notes"] = notes;
  metrics["load"] = c.car.load.load;
  metrics["car_mass_kg"] = engine.parameters().m_c;
  metrics["car_inertia_kgm2"] = engine.parameters().I_c;
  if (change.time_s >= 0)
    metrics["load_change"] = {
        {"time_s", change.time_s}, {"car_mass_kg", change.mass_kg}, {"car_inertia_kgm2", change.inertia_kgm2}};
  metrics.update(r.diagnostics);
  if (online) metrics["online_identification"] = online_identification_json(*online, ts, c.warmup_s);
  metrics["engine_warnings"] = r.engine_warnings;
  metrics["rail"] = r.rail;
  metrics["seed"] = c.rail.seed;
  if (c.rail.trip)
    metrics["trip"] = trip_settings_json(*c.rail.trip);
  else
    metrics["speed_mps"] = c.rail.speed_mps;
  metrics["model"] = engine.source();
  metrics["control"] = control_settings_json(c.control, engine);
  nlohmann::json cols;
  for (const auto& name : ts.names) cols[name] = timeseries_unit(name);
  metrics["timeseries_units"] = cols;
  return metrics;
}

OnlineIdentifierOptions online_identifier_at(OnlineIdentifierOptions o, double dt_s, const CaseDescription& c) {
  const double period = 1.0 / c.control.control_rate_hz;
  const double ratio = dt_s / period;
  if (!(ratio >= 1 && ratio <= 1e4 && std::abs(ratio - std::round(ratio)) < 1e-9))
    throw InputError::about_fields("{online_id_dt_s} must be a whole number of control periods (" +
                                   std::to_string(period) + " s), at most 10 000 of them");
  o.decimation = static_cast<int>(std::lround(ratio));
  if (!((o.p + 2) * dt_s <= c.duration_s))
    throw InputError::about_fields("{online_id_dt_s}: the run must hold p + 2 samples ({duration_s})");
  if (!(o.memory_s > dt_s)) throw InputError::about_fields("{online_id_memory_s} must exceed {online_id_dt_s} (s)");
  return o;
}

LoadChange load_change_at(double time_s, const CaseDescription& c) {
  if (time_s < 0) return {};
  if (!(time_s < c.duration_s)) throw InputError::about_fields("{load_change} must be inside [0, {duration_s}) (s)");
  if (c.car.load.mass_kg != 0 || c.car.load.inertia_kgm2 != 0)
    throw InputError::about_fields(
        "{load_change} switches between {load} light and heavy: it does not combine with {mass_kg} or "
        "{inertia_kgm2}");
  return load_change_to_other_load(c.car, time_s);
}

}  // namespace elevsim
