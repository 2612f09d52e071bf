#pragma once
// elevsim ride's study of a recorded acceleration, without flags or printing:
// the record read, Wd- or Wk-weighted once from its start, measured after the
// settling time and in an optional constant-speed window (ISO 18738-1 peak to
// peak values, ISO 2631-1 weighted RMS, VDV and MTVV), assessed against limits.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/frequency_weighting.h"
#include "analysis/ride_limits.h"
#include "analysis/ride_quality.h"

namespace elevsim {

struct RideRequest {
  std::string data, column, time_column;  // the CSV, its acceleration column (m/s^2), its time column (s)
  double dt = 0;                          // sample time (s) instead of a time column; 0: from the column
  double settle_s = 0;                    // start of the record left out while the weighting settles (s)
  double from_s = -1, to_s = -1;          // constant-speed window (s); negative: none
  double lowpass_hz = 0;                  // analysis low-pass of the weighted signal (Hz); 0: none
  Weighting weighting = Weighting::Wd;
};

struct RideStudy {
  double dt = 0, fs = 0;         // the record's sample time (s) and rate (Hz)
  size_t samples = 0, skip = 0;  // the record's samples, and those of the settling time
  std::vector<double> weighted;  // the whole record, weighted (and low-passed), m/s^2
  RideQuality whole;             // after the settling time
  std::optional<RideQuality> window;
};

// throws InputError naming the field ({settle_s}, {lowpass_hz}, {from_s}, ...) for a record or window it cannot measure
RideStudy ride_study(const RideRequest& r);
// ride.json: the whole run's and the window's indicators and assessments, the settings, the units
nlohmann::json ride_json(const RideRequest& r, const RideStudy& st, const RideLimits& limits);
// ride.png: the weighted acceleration with lines at +-max pk-pk / 2, and its
// spectrum after the settling time; false without gnuplot
bool plot_ride(const RideRequest& r, const RideStudy& st, const std::filesystem::path& png);

}  // namespace elevsim
