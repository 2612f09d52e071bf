#include "analysis/ride_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace elevsim {

PeakToPeak peak_to_peak(const std::vector<double>& x) {
  // half-cycles: runs of samples of one sign; zeros belong to the run they are in
  std::vector<double> peaks;
  double peak = 0;
  int sign = 0;
  for (double v : x) {
    const int s = v > 0 ? 1 : (v < 0 ? -1 : sign);
    if (s != sign && sign != 0) {
      peaks.push_back(peak);
      peak = 0;
    }
    sign = s;
    if (std::abs(v) > std::abs(peak)) peak = v;
  }
  // the last run is cut by the end of the record: not a complete half-cycle
  PeakToPeak r;
  std::vector<double> pp;
  for (size_t i = 1; i < peaks.size(); ++i) pp.push_back(std::abs(peaks[i]) + std::abs(peaks[i - 1]));
  // the first run is cut by the start of the record too
  if (!pp.empty()) pp.erase(pp.begin());
  r.count = pp.size();
  if (pp.empty()) return r;
  std::sort(pp.begin(), pp.end());
  r.max = pp.back();
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * pp.size()));  // nearest rank, 1-based
  r.a95 = pp[std::max<size_t>(rank, 1) - 1];
  return r;
}

double vibration_dose_value(const std::vector<double>& aw, double fs_hz) {
  double s = 0;
  for (double v : aw) s += v * v * v * v;
  return std::pow(s / fs_hz, 0.25);
}

double mtvv(const std::vector<double>& aw, double fs_hz, double window_s) {
  const size_t n = static_cast<size_t>(std::lround(window_s * fs_hz));
  if (n == 0 || aw.size() < n) throw std::invalid_argument("MTVV needs a record longer than its window");
  double sum = 0, best = 0;
  for (size_t i = 0; i < aw.size(); ++i) {
    sum += aw[i] * aw[i];
    if (i >= n) sum -= aw[i - n] * aw[i - n];
    if (i + 1 >= n) best = std::max(best, sum / n);
  }
  return std::sqrt(best);
}

RideQuality ride_quality(const std::vector<double>& a, double fs_hz, Weighting w, size_t skip) {
  const std::vector<double> full = WeightingFilter(w, fs_hz).apply(a);
  if (skip >= full.size()) throw std::invalid_argument("ride_quality: nothing left after the settling time");
  return measure_weighted(std::vector<double>(full.begin() + skip, full.end()), fs_hz);
}

RideQuality measure_weighted(const std::vector<double>& aw, double fs_hz) {
  RideQuality r;
  r.pk = peak_to_peak(aw);
  double s = 0;
  for (double v : aw) s += v * v;
  r.rms = std::sqrt(s / aw.size());
  r.vdv = vibration_dose_value(aw, fs_hz);
  r.mtvv = mtvv(aw, fs_hz);
  return r;
}

nlohmann::json to_json(const RideQuality& r, Weighting w) {
  return {{"weighting", weighting_name(w)},
          {"max_pk_pk", r.pk.max},
          {"a95_pk_pk", r.pk.a95},
          {w == Weighting::Wd ? "wd_rms" : "wk_rms", r.rms},
          {"vdv", r.vdv},
          {"mtvv", r.mtvv}};
}

}  // namespace elevsim
