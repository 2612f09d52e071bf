#pragma once
// ISO 18738-1 ride values over named regions of one record (the whole motion of
// a trip, its constant-speed region): the acceleration is weighted once from the
// record's start (so the filter has settled when a region begins), optionally
// low-passed as `elevsim ride --lowpass` does, then each region is measured.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/ride_limits.h"
#include "analysis/ride_quality.h"

namespace elevsim {

struct RideRegion {
  std::string name;
  double from_s = 0, to_s = 0;  // boundaries (s from the record start)
};

struct RegionRide {
  RideRegion region;
  bool measured = false;  // false: shorter than the 1 s a measure needs
  RideQuality ride;
};

// a: acceleration (m/s^2) sampled at fs_hz from t = 0; lowpass_hz 0: none
std::vector<RegionRide> ride_over_regions(const std::vector<double>& a, double fs_hz, Weighting w, double lowpass_hz,
                                          const std::vector<RideRegion>& regions);

// {"from_s", "to_s", "measured", and when measured to_json(ride) plus "pk_pk_count" and "assessment"}
nlohmann::json to_json(const RegionRide& r, Weighting w, const RideLimits& limits);

}  // namespace elevsim
