#pragma once
// Cross-check of the analytic 6-DOF model (controllers/) against the engine
// model: modes from mjd_transitionFD against the eigenvalues of A, and the time
// response of both to the same rail excitation.

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/csv_table.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace elevsim {

struct CrosscheckOptions {
  double duration_s = 10;                                          // time response length (s)
  std::vector<double> amplitude_scales{1, 10, 30, 100, 200, 400};  // rail scale factors
};

struct AmplitudePoint {
  double scale;               // rail profile multiplied by this
  double theta_max_rad;       // largest engine tilt reached (rad)
  double x_max_m;             // largest engine car displacement (m)
  double acceleration_nrmse;  // RMS(a_engine - a_analytic) / RMS(a_engine)
};

struct CrosscheckResult {
  std::vector<Mode> analytic, engine;
  std::string engine_modes_method;  // how the engine was linearised
  double acceleration_nrmse = 0;    // at scale 1
  Table response;                   // t, a_engine, a_analytic at scale 1
  Table large;                      // the same at the largest scale
  std::vector<AmplitudePoint> sweep;
};

// modes only (fast); the time response needs a rail. method, if given, says
// how the engine was linearised
std::vector<Mode> engine_modes(const EngineModel& engine, std::string* method = nullptr);
std::vector<Mode> analytic_modes(const EngineModel& engine);

CrosscheckResult run_crosscheck(const EngineModel& engine, const RailExcitation& rail, const CrosscheckOptions& opt);

nlohmann::json to_json(const CrosscheckResult& r, const EngineModel& engine);

}  // namespace elevsim
