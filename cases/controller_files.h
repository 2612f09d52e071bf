#pragma once
// The files a controller's preparation reads and writes:
//   identified_model.json ("format": "elevsim-identified-model-1"): IM-SMC's
//     identified state-space model, inputs u1..u4 (N), xr1..xr4 (m), its
//     sample time dt_s (s) and the car it describes (car_mass_kg, car_inertia_kgm2);
//   ga_lqr_weights.json ("format": "elevsim-lqr-weights-1"): GA-LQR's weights;
//   ga_smc_parameters.json ("format": "elevsim-smc-parameters-1"): GA-SMC's
//     parameters, the keys of smc_tuned_parameters() in the units of --smc;
//   ga_skyhook_gains.json ("format": "elevsim-skyhook-gains-1"): ga-skyhook's
//     gains, every key of skyhook_gains() in its unit ("units" names them).
// A bad file is an InputError naming the file and the key.

#include <nlohmann/json.hpp>
#include <string>

#include "controllers/controller_registry.h"

namespace elevsim {

ControllerSetup& load_identified_model(const std::string& file, ControllerSetup& setup);
ControllerSetup& load_identified_model_json(const nlohmann::json& j, const std::string& file, ControllerSetup& setup);
// setup.identified as an identified_model.json that load_identified_model reads back
nlohmann::json identified_model_json(const ControllerSetup& setup, const std::string& load);

LqrWeights load_lqr_weights(const std::string& file);
nlohmann::json lqr_weights_json(const LqrWeights& w);

nlohmann::json smc_parameters_json(const ImSmcOptions& o);
// the file's parameters set on `hand`; the other options stay
ImSmcOptions load_smc_parameters(const std::string& file, ImSmcOptions hand);

nlohmann::json skyhook_gains_json(const SkyhookOptions& o);
// the file's gains set on `hand`; the other options stay
SkyhookOptions load_skyhook_gains(const std::string& file, SkyhookOptions hand);

// a matrix as a JSON array of rows
nlohmann::json matrix_json(const Eigen::MatrixXd& M);

}  // namespace elevsim
