#pragma once
// A part of a controller that a genetic algorithm tunes before the controller
// runs, or that a file gives instead: GA-LQR's weights, GA-SMC's parameters,
// ga-skyhook's gains. A controller's registry entry points at its part
// (ControllerEntry::tuned); the preparation (cases/controller_preparation) and
// the commands read its key, file, flag and report keys from here and call its
// functions, so that a new tuned law declares its part beside its tuning and
// adds nothing to cases/ or apps/.

#include <Eigen/Dense>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "controllers/model/car_parameters.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/ga_search.h"

namespace elevsim {

struct ControllerSetup;  // controllers/controller_registry.h

// what a tuning works on: the car, the closed loop's model, the training record
// (one row per control period, [x_r1..4 (m), v_r1..4 (m/s)]) and the GA's budget
struct TuningInputs {
  const CarParameters& car;
  const DesignModel& model;
  const Eigen::MatrixXd& rail;
  const GaOptions& ga;
};

struct TuningOutcome {
  int evaluations = 0;
  double cost = 0;       // J of the tuned part (m/s^2)
  double hand_cost = 0;  // J of the hand-set starting point (m/s^2)
};

struct TunedPart {
  // the part's name: the results JSON's key ("weights"), the preparation's file
  // field "<key>_file" and its report "<key>_from"
  std::string key;
  std::string label;          // "GA-LQR": its progress bar reads "GA-LQR tuning (light)"
  std::string flag;           // the file's flag, "--weights"
  std::string file_name;      // what a run writes for reuse, "ga_lqr_weights.json"
  std::string file_help;      // the flag's help: which controller reads it, the format and units
  std::string file_noun;      // "weights": a build error names "(weights FILE)"
  std::string training_key;   // the results JSON's key of the tuning's record, "training"
  std::string hand_cost_key;  // that record's key of the hand-set point's cost, "hand_weights_cost_m_s2"
  // the GA's closed loop: the setup's design basis (controllers/model/design_basis.h),
  // or always the analytic car
  bool on_design_basis = true;

  // tunes the part on `in` from the setup's hand values and sets it in `setup`
  std::function<TuningOutcome(const TuningInputs& in, ControllerSetup& setup)> tune;
  // the part as its file's JSON (what load reads back)
  std::function<nlohmann::json(const ControllerSetup& setup)> json;
  // sets the file's part in `setup` (the hand values fill what the file does
  // not hold); a bad file is an InputError naming the file and the key
  std::function<void(const std::string& file, ControllerSetup& setup)> load;

  std::string file_field() const { return key + "_file"; }
};

}  // namespace elevsim
