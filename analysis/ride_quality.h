#pragma once
// Ride quality as lift engineers measure it:
//  - ISO 18738-1 peak-to-peak analysis of the frequency-weighted horizontal
//    acceleration: the peak of each half-cycle between successive zero
//    crossings; a peak-to-peak value is the sum of the magnitudes of two
//    adjacent (opposite-sign) peaks; reported are their maximum and A95, the
//    value that 95% of the peak-to-peak values do not exceed (nearest rank);
//  - ISO 2631-1: weighted RMS, VDV = (integral a_w^4 dt)^(1/4) and MTVV, the
//    largest 1 s running RMS.

#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/frequency_weighting.h"

namespace elevsim {

struct PeakToPeak {
  double max = 0;  // largest peak-to-peak value (signal unit)
  double a95 = 0;  // 95th percentile of the peak-to-peak values (signal unit)
  size_t count = 0;
};

// x is analysed as given (weight it first)
PeakToPeak peak_to_peak(const std::vector<double>& x);

struct RideQuality {
  PeakToPeak pk;    // of the weighted acceleration (m/s^2)
  double rms = 0;   // weighted RMS (m/s^2)
  double vdv = 0;   // vibration dose value (m/s^1.75)
  double mtvv = 0;  // maximum transient vibration value, 1 s running RMS (m/s^2)
};

double vibration_dose_value(const std::vector<double>& aw, double fs_hz);
inline constexpr double kMtvvWindow_s = 1.0;  // ISO 2631-1's running window (s)
double mtvv(const std::vector<double>& aw, double fs_hz, double window_s = kMtvvWindow_s);

// all measures of an already weighted acceleration aw (m/s^2)
RideQuality measure_weighted(const std::vector<double>& aw, double fs_hz);

// weights acceleration a (m/s^2, sampled at fs) with w, then all measures; the
// first `skip` samples are left out of the measures (filter settling)
RideQuality ride_quality(const std::vector<double>& a, double fs_hz, Weighting w, size_t skip = 0);

// {"max_pk_pk", "a95_pk_pk", "wd_rms" (or "wk_rms"), "vdv", "mtvv"}
nlohmann::json to_json(const RideQuality& r, Weighting w);

}  // namespace elevsim
