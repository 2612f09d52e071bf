#pragma once
// The rail map a car learns on a trip (controllers/estimators/rail_map_estimator) from
// its recorded measurements, and how good it is against the shaft's true
// rails, per wavelength band. The truth enters only the comparison.

#include <nlohmann/json.hpp>

#include "analysis/csv_table.h"
#include "controllers/estimators/rail_map_estimator.h"
#include "plugin/shaft_rails.h"

namespace elevsim {

// ts: a trip's record with t, z, v_z, a_com_sensor, theta, gap1..4, u1..u4
RailMapEstimate learn_rail_map(const Table& ts, const CarParameters& p);

// {"bands": [{"wavelength_m": [lo, hi], "rail_rms_m", "error_rms_m", "relative_error"}] per rail,
//  "heights_m": [from, to], "grid_m"}
nlohmann::json rail_map_error(const RailMapEstimate& e, const ShaftRails& truth);

// height_m, left_m, right_m over the heights where both rails were seen
Table rail_map_table(const RailMapEstimate& e);

// the learned map as a map of a shaft like `shaft` (its height and roller
// heights), for im-smc-map on a later trip through it: registered by height,
// the learned values between grid points by cubic Hermite interpolation, the
// nearest seen value beyond the heights seen. Throws InputError when fewer
// than two heights were seen.
std::shared_ptr<const ShaftRails> learned_shaft_rails(const RailMapEstimate& e, const ShaftRails& shaft);

}  // namespace elevsim
