#pragma once
// The report of a whole trip, as a lift engineer makes it from a ride-quality
// analyser's record on the car floor: ISO 18738-1 horizontal values (max and
// A95 peak-to-peak of the Wd-weighted floor acceleration) over the whole
// motion and over the constant-speed region, each region's boundaries stated,
// the limits' verdict, the rail-joint lines k v / L in the spectrum of the
// constant-speed region, and the figures (speed and acceleration profile, floor
// acceleration against height with the joints marked, spectrogram).
// Engine-free: the trip's phases come in as plain numbers.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/csv_table.h"
#include "analysis/ride_limits.h"
#include "analysis/ride_quality.h"

namespace elevsim {

// the phase boundaries of a trip (s from the record start) and its cruise speed
struct TripTimes {
  double motion_start_s = 0, motion_end_s = 0;
  double cruise_start_s = 0, cruise_end_s = 0;  // equal when the trip never cruises
  double cruise_speed_mps = 0;                  // peak speed |v_z| (m/s)
};

struct TripReportOptions {
  std::string column = "a_floor";  // lateral floor acceleration (m/s^2)
  double lowpass_hz = 0;           // optional analysis low-pass after Wd (Hz; 0: none), as `elevsim ride --lowpass`
  RideLimits limits = gb10058_horizontal();
  double joint_length_m = 0;          // L, rail section length (m); 0: no joint lines
  int harmonics = 3;                  // joint lines k v / L for k = 1..harmonics
  int welch_segment = 8192;           // samples per Welch segment of the constant-speed spectrum
  bool spectrogram_overlays = false;  // draw k v_z / L over the spectrogram (it hides the lines it predicts)
};

// one rail-joint line in the spectrum of the constant-speed region
struct JointLine {
  int harmonic = 1;           // k
  double expected_hz = 0;     // k v / L
  double peak_hz = 0;         // frequency of the PSD maximum within +-max(2 df, 5% of k v/L) of it
  double peak_psd = 0;        // ((m/s^2)^2/Hz)
  double background_psd = 0;  // median PSD over [0.5, 1.5] x expected, the peak's neighbourhood left out
};

// the PSD of `x` (sampled at fs from t = 0) over [from_s, to_s] and its lines near k v / L
std::vector<JointLine> joint_lines(const std::vector<double>& x, double fs_hz, double from_s, double to_s,
                                   double speed_mps, double length_m, int harmonics, int welch_segment = 8192);

// trip.json's ride part: {"whole_motion": {...}, "constant_speed": {...}, "limits", "weighting", "lowpass_hz",
// "joint_lines": [...]} (the table needs columns t and opt.column; uniform sampling)
nlohmann::json trip_ride_report(const Table& ts, const TripTimes& times, const TripReportOptions& opt);

// trip_profile.png, floor_vs_height.png, constant_speed_spectrum.png and
// spectrogram.png through `staged` (the table
// needs t, z, v_z, a_z and opt.column); joints: shaft heights of the joints of
// each rail (m). Returns false when gnuplot is not installed.
bool plot_trip_figures(const Table& ts, const TripTimes& times, const std::vector<std::vector<double>>& joints,
                       const TripReportOptions& opt, const std::string& title,
                       const std::function<std::filesystem::path(const std::string&)>& staged);

}  // namespace elevsim
