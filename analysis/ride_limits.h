#pragma once
// Acceptance limits for the ride-quality peak-to-peak values, configurable; the
// default set is named after its source.

#include <nlohmann/json.hpp>
#include <string>

#include "analysis/ride_quality.h"

namespace elevsim {

struct RideLimits {
  std::string source;    // where the numbers come from
  double max_pk_pk = 0;  // limit on the maximum peak-to-peak value (m/s^2)
  double a95_pk_pk = 0;  // limit on A95 (m/s^2)
};

// GB/T 10058-2009 (lift technical conditions), horizontal vibration:
// maximum peak-to-peak <= 0.20 m/s^2, A95 <= 0.15 m/s^2
RideLimits gb10058_horizontal();
// the same standard, vertical vibration: 0.30 and 0.20 m/s^2
RideLimits gb10058_vertical();

// {"source", "max_pk_pk_limit", "a95_pk_pk_limit", "max_pk_pk_ok", "a95_pk_pk_ok"}
nlohmann::json assess(const RideQuality& r, const RideLimits& l);

}  // namespace elevsim
