#pragma once
// elevsim identify's work, without flags or printing: from a training and a
// validation record (an experiment on the engine, or a recorded file), the
// subspace model (PO-MOESP and an output-error refit), the paper's Eq. (15)
// least squares at the lifting depth p as a baseline, their free-run fits on
// the validation record, for a parked or moving experiment the model completed
// for IM-SMC (its x_c and rail columns), and the paper's Table 1 (the car
// acceleration's indicators, measured and identified); and the two files
// identify writes, identification.json and identified_model.json.

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/indicators.h"
#include "analysis/welch_psd.h"
#include "controllers/identification/actuator_model_completion.h"
#include "controllers/identification/hankel_toeplitz_model.h"
#include "controllers/identification/lifted_identification.h"
#include "controllers/model/car_parameters.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

// the training and validation records, and where validation starts in `valid`
struct IdentifyRecords {
  ExperimentData train, valid;
  long eval_from = 0;    // first validation row that counts for the fit
  long table1_from = 0;  // first validation row of Table 1
  nlohmann::json validation;
  std::string describe;
  double car_mass_kg = 0, car_inertia_kgm2 = 0;  // the engine car's (0 for recorded data)
  std::optional<CarParameters> car;              // the engine car's (the analytic structure for parked and moving)
  double record_sample_time_s = 0.001;           // the samples each identification sample averages (s)
  int decimation = 1;                            // how many of them (1: point samples of a record)
  std::string sensors;                           // installation: the sensor set it read through
};

struct IdentifySettings {
  RealisationOptions realisation;  // its order (0: from the singular values) and Hankel block rows
  std::string p = "auto";          // the lifting depth: an integer, or auto (the baseline's best validation fit)
  Experiment experiment = Experiment::Exact;  // the records' experiment (Exact for a recorded file)
  bool recorded = false;                      // the records are a file's (--data), not the engine's
  std::string load;                           // what the model describes: the engine's load, or "recorded: FILE"
};

struct IdentifyStudy {
  Realisation real;
  std::vector<Mode> modes;  // of the identified model (Hz, damping)
  int p = 0;
  HankelToeplitzModel ls;                   // Eq. (15) at p
  HankelToeplitzModel lifted;               // the subspace model lifted to p
  Eigen::MatrixXd y_sub;                    // the subspace model's free run on the validation record
  Eigen::VectorXd fit_sub, fit_ls;          // free-run fits on the validation record (%)
  std::optional<CompletedModel> completed;  // parked, moving, installation: the model IM-SMC takes
  double tilt_direct_residual = 0;          // installation: CarOutputs::tilt_direct_residual
  Eigen::VectorXd fit_completed;            // its fit with the true rail and x_c (%)
  int table1_column = 0;                    // a_com when there is one, else the first output
  WelchOptions welch;                       // Table 1's PSD: elevsim run's 4.096 s segments
  Indicator measured, identified;           // Table 1
};

// the study on the records; an InputError for records identification cannot
// use (named by its flag: --p, --experiment); `progress` is told 0.9 and 1
IdentifyStudy identify_records(const IdentifyRecords& rec, const IdentifySettings& s,
                               const std::function<void(double)>& progress = {});

// identification.json: the experiment, the model's order, modes and fits, the
// baseline's, Table 1 and the completion
nlohmann::json identification_json(const IdentifyStudy& st, const IdentifyRecords& rec, const IdentifySettings& s);
// identified_model.json (the format load_identified_model reads): the
// completed model for a parked or moving experiment, else the identified one,
// and its Hankel-Toeplitz matrices at p
nlohmann::json identified_model_file_json(const IdentifyStudy& st, const IdentifyRecords& rec,
                                          const IdentifySettings& s);

// column c of M from row `from` on
std::vector<double> column_values(const Eigen::MatrixXd& M, int c, long from = 0);

}  // namespace elevsim
