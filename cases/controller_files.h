#pragma once
// The identified model's file, which a preparation reads and writes:
//   identified_model.json ("format": "elevsim-identified-model-1"): IM-SMC's
//     identified state-space model, inputs u1..u4 (N), xr1..xr4 (m), its
//     sample time dt_s (s) and the car it describes (car_mass_kg, car_inertia_kgm2).
// A bad file is an InputError naming the file and the key. The tuned parts'
// files (weights, parameters, gains) are their kinds' own
// (controllers/tuning/tuned_part.h, beside each tuning).

#include <nlohmann/json.hpp>
#include <string>

#include "controllers/controller_registry.h"

namespace elevsim {

ControllerSetup& load_identified_model(const std::string& file, ControllerSetup& setup);
ControllerSetup& load_identified_model_json(const nlohmann::json& j, const std::string& file, ControllerSetup& setup);
// setup.identified as an identified_model.json that load_identified_model reads back
nlohmann::json identified_model_json(const ControllerSetup& setup, const std::string& load);

// a matrix as a JSON array of rows
nlohmann::json matrix_json(const Eigen::MatrixXd& M);

}  // namespace elevsim
