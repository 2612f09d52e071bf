#pragma once
// elevsim trip's work, without flags or printing: the ride report's times of a
// trip, trip.json and metrics.json of a trip's case, and with a learned rail map
// the trip back the other way with im-smc-map on it.

#include <nlohmann/json.hpp>

#include "analysis/trip_report.h"
#include "cases/case_pipeline.h"
#include "cases/controller_preparation.h"
#include "plugin/learned_rail_map.h"
#include "plugin/shaft_rails.h"

namespace elevsim {

// sections of the joints terms (m): their spacing on the left rail; 0 without joints
double joint_length(const ShaftRails& s);

// the report's trip times of a profile
TripTimes trip_times(const TripProfile& trip);

// the trip back the other way with im-smc-map on the map learned
// on this one (registered by height, no error added), and its ride report
nlohmann::json next_trip_on_learned_map(const EngineModel& engine, const CaseDescription& up,
                                        const HeightDrivenRail& rail, const RailMapEstimate& learned,
                                        const TripReportOptions& ro, SharedPreparation& shared, const CaseHooks& hooks);

// trip.json's learned_map (--learn-map): the learned map's error against the
// shaft's rails per rail and band, what it was learned from, and the trip back on it
nlohmann::json learned_map_report(const EngineModel& engine, const CaseDescription& up, const HeightDrivenRail& rail,
                                  const RailMapEstimate& learned, const TripReportOptions& ro,
                                  SharedPreparation& shared, const CaseHooks& hooks);

// trip.json: the trip, its ride report, the car, the rail and its joints, the
// controller and its preparation (its notes once each, `notes`)
nlohmann::json trip_json(const CaseDescription& c, const CaseResult& r, const EngineModel& engine,
                         const HeightDrivenRail& rail, const TripReportOptions& ro,
                         const std::vector<std::string>& notes);

// metrics.json: the indicators of the whole record, with its conditions and the columns' units
nlohmann::json trip_metrics(const CaseDescription& c, const CaseResult& r, const HeightDrivenRail& rail);

}  // namespace elevsim
