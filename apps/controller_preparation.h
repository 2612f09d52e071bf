#pragma once
// What a controller needs before it can run, done the way the paper does it:
//   ga-lqr: LQR weights tuned by the GA on a training rail record (seed + 1000),
//           or loaded from a weights file (--weights);
//   im-smc: a model identified on the car first (the default identification
//           experiment, seed + 2000), or loaded from identified_model.json
//           (--identified);
//   ga-smc: that model, and IM-SMC's parameters tuned by the GA with GA-LQR's
//           budget on GA-LQR's training rail (seed + 1000), or loaded from a
//           parameters file (--smc-parameters).
// The training and identification seeds are never the evaluation seed.

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>

#include "analysis/csv_table.h"
#include "apps/common_options.h"
#include "plugin/engine_simulation.h"
#include "controllers/ga_lqr_tuning.h"

namespace elevsim {

struct PreparationOptions {
  std::string identified_file;  // --identified
  std::string weights_file;     // --weights
  std::string smc_parameters_file;  // --smc-parameters
  GaOptions ga;
  double training_duration_s = 20;  // GA training record (s)
};

// report: what was done (tuned weights, identification fit) for the results JSON
ControllerSetup prepare_controller(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                                   const RailOptions& rail, const PreparationOptions& prep, nlohmann::json& report);

// ga-smc: IM-SMC's parameters on the identified setup s, tuned (the report gets
// "smc_parameters" and "smc_training") or loaded from prep.smc_parameters_file
void prepare_smc_parameters(const EngineModel& engine, const RailOptions& rail, const PreparationOptions& prep,
                         ControllerSetup& s, nlohmann::json& report);

// prepare_controller for several controllers on one car: im-smc and im-smc-map
// share one identification (and its report)
class SharedPreparation {
 public:
  ControllerSetup prepare(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                          const RailOptions& rail, const PreparationOptions& prep, nlohmann::json& report);

 private:
  std::optional<ControllerSetup> smc_;
  nlohmann::json smc_report_;
};

// make_controller with the errors of a bad setup (an identified model it cannot
// use, weights that do not stabilise) as InputError naming the file
std::unique_ptr<Controller> build_controller(const std::string& name, const EngineModel& engine,
                                             const ControllerSetup& setup, const PreparationOptions& prep);

// simulate_engine with the host options of a run (noise seeded from `seed`);
// a progress bar with that label when it is not empty
Table simulate_controller(const EngineModel& engine, Controller* controller, const RailExcitation& rail,
                          const ControlOptions& control, uint64_t seed, double duration_s,
                          const std::string& progress_label, double sample_rate_hz = 1000,
                          const std::function<void(SimulationOptions&)>& customize = {});

// files (throw InputError naming the file and key)
ControllerSetup& load_identified_model(const std::string& file, ControllerSetup& setup);
ControllerSetup& load_identified_model_json(const nlohmann::json& j, const std::string& file, ControllerSetup& setup);
LqrWeights load_lqr_weights(const std::string& file);
nlohmann::json lqr_weights_json(const LqrWeights& w);
// ga-smc's tuned parameters (the keys of smc_tuned_parameters(), in the units of
// --smc); loading sets them on `hand`, the other options stay
nlohmann::json smc_parameters_json(const ImSmcOptions& o);
ImSmcOptions load_smc_parameters(const std::string& file, ImSmcOptions hand);
// a matrix as a JSON array of rows
nlohmann::json matrix_json(const Eigen::MatrixXd& M);
// setup.identified as an identified_model.json that --identified loads back
nlohmann::json identified_model_json(const ControllerSetup& setup, const std::string& load);

}  // namespace elevsim
