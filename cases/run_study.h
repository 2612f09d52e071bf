#pragma once
// elevsim run's results, without flags or printing: metrics.json of a run's
// case, with the online identification's record when one watched the law.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/csv_table.h"
#include "cases/case_pipeline.h"
#include "controllers/identification/online_identifier.h"

namespace elevsim {

// --online-id on: the identifier's options with its sample time dt_s as whole
// control periods of the case; an InputError naming {online_id_dt_s} or
// {online_id_memory_s} for a sample time or memory the case cannot hold
OnlineIdentifierOptions online_identifier_at(OnlineIdentifierOptions o, double dt_s, const CaseDescription& c);
// --load-change at time_s: the other load case's car body from then on; none
// for a negative time; an InputError naming {load_change} for a time outside
// the run or a car of its own mass or inertia
LoadChange load_change_at(double time_s, const CaseDescription& c);

// the RMS of the record's column c from `from` s on (0 for none)
double rms_from(const Table& ts, const std::string& c, double from);

// metrics.json's online_identification: the identifier's settings, and over
// the indicator window its one-step prediction errors against the engine's outputs
nlohmann::json online_identification_json(const OnlineIdentifier& online, const Table& ts, double from);

// metrics.json: the indicators, the controller and its preparation (its
// notes once each, `notes`), the car,
// the rail and the control settings
nlohmann::json run_metrics(const CaseResult& r, const CaseDescription& c, const EngineModel& engine,
                           const OnlineIdentifier* online, const std::vector<std::string>& notes);

}  // namespace elevsim
