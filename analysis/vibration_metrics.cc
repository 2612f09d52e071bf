#include "analysis/vibration_metrics.h"

#include <algorithm>
#include <cmath>

#include "analysis/ride_limits.h"
#include "analysis/ride_quality.h"
#include "common/input_error.h"

namespace elevsim {

const std::vector<MetricSource>& metric_sources() {
  static const std::vector<MetricSource> s = {
      {"acceleration", "a_com", "m/s^2", "m_s2", "m2_s4_per_hz", true},
      {"displacement", "x_c", "m", "m", "m2_per_hz", true},
      {"angle", "theta", "rad", "rad", "rad2_per_hz", true},
      {"angular_acceleration", "theta_ddot", "rad/s^2", "rad_s2", "rad2_s4_per_hz", true},
      {"floor_acceleration", "a_floor", "m/s^2", "m_s2", "m2_s4_per_hz", false},
  };
  return s;
}

nlohmann::json indicator_units_json() {
  nlohmann::json u = nlohmann::json::object();
  for (const MetricSource* m : centre_of_mass_metrics()) u[m->key] = m->unit;
  return u;
}

std::vector<const MetricSource*> centre_of_mass_metrics() {
  std::vector<const MetricSource*> v;
  for (const auto& m : metric_sources())
    if (m.at_centre_of_mass) v.push_back(&m);
  return v;
}

nlohmann::json vibration_metrics(const Table& ts, const MetricsOptions& opt) {
  const auto& t = ts.column("t");
  if (t.size() < 2) throw InputError("a time series needs at least 2 samples");
  const double dt = t[1] - t[0];
  const double fs = 1.0 / dt;
  size_t first = 0;
  while (first < t.size() && t[first] < t.front() + opt.warmup_s - 1e-9) ++first;
  if (t.size() - first < 16)
    throw InputError::about_fields("the run is too short: " + std::to_string(opt.warmup_s) +
                                   " s of warm-up leave fewer than 16 samples (lengthen {duration_s})");
  nlohmann::json j;
  j["window_s"] = {t[first], t.back()};
  j["sample_rate_hz"] = fs;
  j["warmup_s"] = opt.warmup_s;
  j["welch"] = {{"segment_samples", opt.welch.segment}, {"overlap", opt.welch.overlap}, {"window", "hann"}};
  nlohmann::json units;
  for (const auto& src : metric_sources()) {
    const auto& c = ts.column(src.column);
    std::vector<double> w(c.begin() + first, c.end());
    j[src.key] = to_json(compute_indicator(w, fs, opt.welch));
    units[src.key] = {{"max", src.unit},
                      {"rms", src.unit},
                      {"fp", std::string("(") + src.unit + ")^2/Hz"},
                      {"fp_hz", "Hz"},
                      {"band_hz", "Hz"}};
  }
  j["units"] = units;

  // ISO 18738-1 / ISO 2631-1 ride quality of the lateral acceleration (Wd),
  // weighted over the whole record, measured over the window
  if (fs <= 250) throw InputError::about_fields("{sample_rate_hz} must be above 250 Hz for the ISO 2631-1 weighting");
  nlohmann::json rq;
  for (const auto& [key, column] : {std::pair{"floor", "a_floor"}, std::pair{"com", "a_com"}}) {
    const RideQuality r = ride_quality(ts.column(column), fs, Weighting::Wd, first);
    rq[key] = to_json(r, Weighting::Wd);
    rq[key]["assessment"] = assess(r, gb10058_horizontal());
  }
  j["ride_quality"] = rq;
  units["ride_quality"] = {
      {"max_pk_pk", "m/s^2"}, {"a95_pk_pk", "m/s^2"}, {"wd_rms", "m/s^2"}, {"vdv", "m/s^1.75"}, {"mtvv", "m/s^2"}};
  j["units"] = units;
  return j;
}

nlohmann::json actuator_metrics(const Table& ts, double warmup_s) {
  const auto& t = ts.column("t");
  double fmax = 0, ss = 0, p = 0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < warmup_s) continue;
    for (int i = 1; i <= 4; ++i) {
      const double u = ts.column("u" + std::to_string(i))[k];
      fmax = std::max(fmax, std::abs(u));
      ss += u * u;
    }
    p += ts.column("power")[k];
    ++n;
  }
  return {{"force", {{"max", fmax}, {"rms", std::sqrt(ss / std::max<long>(1, 4 * n))}}},
          {"power_w", p / std::max<long>(1, n)}};
}

}  // namespace elevsim
