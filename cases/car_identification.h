#pragma once
// The one path from an identification record to the model the laws take,
// shared by elevsim identify (cases/identify_study) and the controllers'
// preparation (cases/controller_preparation):
//  1. the subspace model of the record: PO-MOESP and the output-error refit
//     (identify_realisation); with `eq15`, the paper's Eq. (15) at p = 2 (p ny
//     >= 12) realised by Ho-Kalman at the subspace model's order instead;
//  2. for a record read through the sensors (the installation), theta and x_c''
//     as rows of the model from what the sensors give (car_outputs_from_sensors).
// What follows is the caller's: the completion for IM-SMC (x_c and the rail's
// columns, complete_for_im_smc) on the car it chooses, the drawing or the
// drawing fitted to this model.

#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/identification/lifted_identification.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

struct CarModelOptions {
  RealisationOptions realisation;  // the order (0: from the singular values) and the Hankel block rows
  bool eq15 = false;               // step 1 by the paper's Eq. (15), realised
  bool from_sensors = false;       // step 2: the record is the sensors'
};

struct CarModel {
  Realisation real;                  // step 1: the model of the record's own outputs
  DiscreteStateSpace model;          // step 2: with the car's outputs (the record's without from_sensors)
  std::vector<std::string> outputs;  // model's outputs
  double tilt_direct_residual = 0;   // step 2's CarOutputs::tilt_direct_residual
};

// step 2 could not give the model the car's outputs
struct CarOutputsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// throws step 1's IdentificationError or std::invalid_argument, and step 2's CarOutputsError
CarModel identify_car_model(const ExperimentData& d, const CarModelOptions& o);

}  // namespace elevsim
