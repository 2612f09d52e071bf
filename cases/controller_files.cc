#include "cases/controller_files.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/input_error.h"
#include "controllers/json_file.h"
#include "controllers/laws/im_smc_controller.h"

namespace elevsim {

namespace {

Eigen::MatrixXd matrix_from(const nlohmann::json& j, const std::string& file, const std::string& key) {
  if (!j.contains(key) || !j[key].is_array() || j[key].empty() || !j[key][0].is_array())
    throw InputError(file + ": state_space." + key + " must be a non-empty array of rows");
  const auto& rows = j[key];
  Eigen::MatrixXd M(rows.size(), rows[0].size());
  for (size_t r = 0; r < rows.size(); ++r) {
    if (!rows[r].is_array() || rows[r].size() != rows[0].size())
      throw InputError(file + ": state_space." + key + " row " + std::to_string(r) + " has the wrong length");
    for (size_t c = 0; c < rows[r].size(); ++c) {
      if (!rows[r][c].is_number()) throw InputError(file + ": state_space." + key + " holds a non-number");
      M(r, c) = rows[r][c].get<double>();
      if (!std::isfinite(M(r, c)) || std::abs(M(r, c)) > 1e12)
        throw InputError(file + ": state_space." + key + " row " + std::to_string(r) +
                         " holds a value that is not a finite number within 1e12");
    }
  }
  return M;
}

}  // namespace

ControllerSetup& load_identified_model(const std::string& file, ControllerSetup& setup) {
  try {
    return load_identified_model_json(read_json_file(file), file, setup);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": a key of the wrong type (" + std::string(e.what()) + ")");
  }
}

ControllerSetup& load_identified_model_json(const nlohmann::json& j, const std::string& file, ControllerSetup& setup) {
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "elevsim-identified-model-1")
    throw InputError(file + ": not an identified model (\"format\" must be \"elevsim-identified-model-1\")");
  if (!j.contains("state_space") || !j.contains("dt_s") || !j["dt_s"].is_number() || !j.contains("outputs") ||
      !j.contains("inputs"))
    throw InputError(file + ": needs the keys state_space, dt_s, inputs and outputs");
  DiscreteStateSpace ss;
  ss.A = matrix_from(j["state_space"], file, "A");
  ss.B = matrix_from(j["state_space"], file, "B");
  ss.C = matrix_from(j["state_space"], file, "C");
  ss.D = matrix_from(j["state_space"], file, "D");
  ss.dt = j["dt_s"].get<double>();
  const auto inputs = j["inputs"].get<std::vector<std::string>>();
  const std::vector<std::string> want = {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"};
  if (inputs != want)
    throw InputError(file + ": im-smc needs a model with the inputs u1..u4, xr1..xr4 (in that order)");
  const long n = ss.A.rows();
  if (ss.A.cols() != n || ss.B.rows() != n || ss.C.cols() != n || ss.D.rows() != ss.C.rows() ||
      ss.D.cols() != ss.B.cols() || ss.B.cols() != 8 || !(ss.dt > 0))
    throw InputError(file + ": state_space matrices of inconsistent sizes");
  if (!(ss.dt >= 1e-4 && ss.dt <= 0.1)) throw InputError(file + ": dt_s must be within 1e-4..0.1 (s)");
  // a car's model is stable: a spectral radius of 1 or more is a broken file, not a car
  const double radius =
      n > 0 ? Eigen::EigenSolver<Eigen::MatrixXd>(ss.A, false).eigenvalues().cwiseAbs().maxCoeff() : 0;
  if (!(radius < 1))
    throw InputError(file + ": state_space.A is unstable (spectral radius " + std::to_string(radius) +
                     "): a car's identified model has every pole inside the unit circle");
  setup.identified_outputs = j["outputs"].get<std::vector<std::string>>();
  if (static_cast<long>(setup.identified_outputs.size()) != ss.C.rows())
    throw InputError(file + ": outputs do not match the rows of C");
  setup.identified = ss;
  // elevsim identify block-averages its records; a model of point samples says so
  const std::string sampling = j.value("output_sampling", "block_mean");
  if (sampling != "block_mean" && sampling != "point")
    throw InputError(file + ": output_sampling must be \"block_mean\" or \"point\"");
  setup.identified_reading.block_mean_outputs = sampling == "block_mean";
  setup.identified_reading.block_mean_subsample_s = j.value("block_mean_subsample_s", 0.001);
  if (!(setup.identified_reading.block_mean_subsample_s > 0 &&
        setup.identified_reading.block_mean_subsample_s <= ss.dt * (1 + 1e-9)))
    throw InputError(file + ": block_mean_subsample_s must be positive and at most dt_s (s)");
  // the car the model describes, for a law that needs it (--adapt; a model from --data may not know it)
  setup.identified_reading.car_mass_kg = j.value("car_mass_kg", 0.0);
  setup.identified_reading.car_inertia_kgm2 = j.value("car_inertia_kgm2", 0.0);
  const IdentifiedNeeds& needs = setup.hand.get<IdentifiedNeeds>();
  if (needs.car_numbers && !(setup.identified_reading.car_mass_kg > 0 && setup.identified_reading.car_inertia_kgm2 > 0))
    throw InputError::about_fields(InputError::literal(file) + ": " + needs.asked_by +
                                   " needs the model car's \"car_mass_kg\" and \"car_inertia_kgm2\" (positive)");
  return setup;
}

nlohmann::json identified_model_json(const ControllerSetup& s, const std::string& load) {
  const DiscreteStateSpace& ss = *s.identified;
  return {{"format", "elevsim-identified-model-1"},
          {"dt_s", ss.dt},
          {"inputs", {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"}},
          {"outputs", s.identified_outputs},
          {"output_sampling", s.identified_reading.block_mean_outputs ? "block_mean" : "point"},
          {"block_mean_subsample_s", s.identified_reading.block_mean_subsample_s},
          {"load", load},
          {"car_mass_kg", s.identified_reading.car_mass_kg},
          {"car_inertia_kgm2", s.identified_reading.car_inertia_kgm2},
          {"state_space",
           {{"A", matrix_json(ss.A)}, {"B", matrix_json(ss.B)}, {"C", matrix_json(ss.C)}, {"D", matrix_json(ss.D)}}}};
}

nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < M.rows(); ++r) {
    std::vector<double> row(M.cols());
    for (int c = 0; c < M.cols(); ++c) row[c] = M(r, c);
    j.push_back(row);
  }
  return j;
}

}  // namespace elevsim
