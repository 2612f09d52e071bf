#include "cases/trip_study.h"

#include "controllers/controller_registry.h"

namespace elevsim {

// sections of the joints terms (m): their spacing on the left rail; 0 without joints
double joint_length(const ShaftRails& s) {
  const auto& j = s.joints(0);
  return j.size() >= 2 ? (j.back() - j.front()) / (j.size() - 1) : 0.0;
}

// the report's trip times of a profile
TripTimes trip_times(const TripProfile& trip) {
  return {trip.motion_start_s(), trip.motion_end_s(), trip.cruise_start_s(), trip.cruise_end_s(),
          trip.peak_speed_mps()};
}

// the trip back the other way with im-smc-map on the map learned
// on this one (registered by height, no error added), and its ride report
nlohmann::json next_trip_on_learned_map(const EngineModel& engine, const CaseDescription& up,
                                        const HeightDrivenRail& rail, const RailMapEstimate& learned,
                                        const TripReportOptions& ro, SharedPreparation& shared,
                                        const CaseHooks& hooks) {
  CaseDescription down = up;
  down.controller = the_controller_where(&ControllerEntry::uses_rail_map).name;
  TripSpec spec = *up.rail.trip;
  spec.direction = spec.direction == TripDirection::up ? TripDirection::down : TripDirection::up;
  set_trip(down, spec);
  down.rail.map = learned_shaft_rails(learned, rail.rails());
  const CaseResult r = run_case(engine, down, hooks, &shared);
  const nlohmann::json ride = trip_ride_report(r.timeseries, trip_times(TripProfile(spec)), ro);
  return {{"controller", r.controller},
          {"direction", spec.direction == TripDirection::up ? "up" : "down"},
          {"rail_map", down.rail.map->describe() + ", registered by height, no error added"},
          {"ride", {{"whole_motion", ride["whole_motion"]}, {"constant_speed", ride["constant_speed"]}}},
          {"acceleration", r.indicators["acceleration"]},
          {"force", r.actuator["force"]},
          {"simulation_wall_s", r.simulation_wall_s}};
}

// trip.json: the trip, its ride report, the car, the rail and its joints, the
// controller and its preparation
nlohmann::json trip_json(const CaseDescription& c, const CaseResult& r, const EngineModel& engine,
                         const HeightDrivenRail& rail, const TripReportOptions& ro,
                         const std::vector<std::string>& notes) {
  const TripSpec& spec = *c.rail.trip;
  nlohmann::json report;
  report["format"] = "elevsim-trip-report-1";
  report["trip"] = trip_settings_json(spec);
  report["ride"] = trip_ride_report(r.timeseries, trip_times(rail.trip()), ro);
  report["controller"] = r.controller;
  report["load"] = c.car.load.load;
  report["car_mass_kg"] = engine.parameters().m_c;
  report["car_inertia_kgm2"] = engine.parameters().I_c;
  report["rail"] = rail.describe();
  report["rail_spec"] = c.rail.spec;
  report["seed"] = c.rail.seed;
  report["rail_joints_m"] = {{"left", rail.rails().joints(0)}, {"right", rail.rails().joints(1)}};
  report["simulation_wall_s"] = r.simulation_wall_s;
  report["simulation_cpu_s"] = r.simulation_cpu_s;
  report["engine_warnings"] = r.engine_warnings;
  if (!r.prepared.report.empty()) report["controller_preparation"] = r.prepared.report;
  if (!notes.empty()) report["notes"] = notes;
  report["control"] = control_settings_json(c.control, engine);
  return report;
}

// metrics.json: the indicators of the whole record, with its conditions and the columns' units
nlohmann::json trip_metrics(const CaseDescription& c, const CaseResult& r, const HeightDrivenRail& rail) {
  nlohmann::json metrics = r.indicators;
  metrics["controller"] = r.controller;
  metrics["load"] = c.car.load.load;
  metrics["rail"] = rail.describe();
  metrics["seed"] = c.rail.seed;
  nlohmann::json cols;
  for (const auto& name : r.timeseries.names) cols[name] = timeseries_unit(name);
  metrics["timeseries_units"] = cols;
  return metrics;
}

nlohmann::json learned_map_report(const EngineModel& engine, const CaseDescription& up, const HeightDrivenRail& rail,
                                  const RailMapEstimate& learned, const TripReportOptions& ro,
                                  SharedPreparation& shared, const CaseHooks& hooks) {
  nlohmann::json j = rail_map_error(learned, rail.rails());
  j["from"] = "gaps, tilt, centre accelerometer, actuator forces (noise-free record)";
  j["next_trip"] = next_trip_on_learned_map(engine, up, rail, learned, ro, shared, hooks);
  return j;
}

}  // namespace elevsim
