#pragma once
// The records elevsim identify works on, without flags or printing: the
// engine's experiment (a training and a validation run, on their own seeds) or
// a recorded CSV (its first part trains, its last `holdout` validates), both
// reduced to block means as the identification reads them. Messages name the
// request's fields ({inputs}, {validation_seed}, ...): the command layer names
// their flags.

#include <cstdint>
#include <string>

#include "analysis/vibration_metrics.h"
#include "cases/case_options.h"
#include "cases/identify_study.h"
#include "cases/progress.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

struct IdentifyRequest {
  CarOptions car;
  RailOptions rail;
  ExperimentOptions exp;
  std::string inputs = "u,xr";       // u,xr, u or xr; a record's input columns
  std::string experiment = "exact";  // plugin/identification_experiment.h
  uint64_t validation_seed = 0;      // 0: the rail's seed + 1
  double validation_duration_s = 30;
  double warmup_s = kDefaultWarmup_s;  // the validation run's start left out of Table 1 (s)
  // a recorded CSV instead of the engine: its file, output columns, time column
  std::string data, data_outputs, time_column;
  double sample_time_s = 0;   // a record without a time column (0: not given)
  bool dt_given = false;      // exp.dt given (with a record: decimate to it)
  bool inputs_given = false;  // `inputs` given
  double holdout = 0.3;       // the record's last fraction that validates
  // installation: the sensor set it reads through, and their offsets
  std::string sensors = "typical";
  bool sensor_bias = true;  // --sensor-bias on|off: the set's offsets
  bool sensors_given = false;
};

// the experiment `r.experiment` names (a record's {sample_time_s} refused), its inputs and sensors checked against
// what it measures and set in r.exp, the validation run checked
const ExperimentEntry& chosen_experiment(IdentifyRequest& r);
// the engine's training and validation runs of the experiment chosen_experiment
// returned; `progress` is told 0.4 after the training run
IdentifyRecords engine_records(const EngineModel& engine, IdentifyRequest& r, const ExperimentEntry& ex,
                               const ProgressReport& progress = {});
// the recorded CSV r.data, its columns r.inputs and r.data_outputs
IdentifyRecords data_records(const IdentifyRequest& r);

}  // namespace elevsim
