#include "cases/ride_study.h"

#include <algorithm>
#include <cmath>

#include "analysis/csv_table.h"
#include "analysis/gnuplot.h"
#include "analysis/welch_psd.h"
#include "common/input_error.h"
#include "common/number_text.h"

namespace elevsim {

namespace {
// the record's acceleration column and its sample time
std::vector<double> record_column(const RideRequest& r, double& dt) {
  bool header = false;
  const Table t = read_csv(r.data, &header);
  if (!header) throw InputError(r.data + ": the first row must name the columns");
  std::vector<double> x;
  try {
    x = t.column(r.column);
  } catch (const InputError& e) {
    throw InputError::about_fields("{column}: " + InputError::literal(r.data + ": " + e.what()));
  }
  dt = r.dt != 0 ? r.dt : uniform_sample_time(t, r.data, r.time_column);
  if (!(dt > 0)) throw InputError::about_fields("{dt} or the time column: the sample time must be positive");
  return x;
}
}  // namespace

RideStudy ride_study(const RideRequest& r) {
  RideStudy st;
  const std::vector<double> x = record_column(r, st.dt);
  st.fs = 1 / st.dt;
  st.samples = x.size();
  if (st.fs <= 250)
    throw InputError(r.data + ": sample rate " + std::to_string(st.fs) +
                     " Hz; the ISO 2631-1 weighting needs more than 250 Hz");
  st.skip = static_cast<size_t>(std::lround(r.settle_s * st.fs));
  if (st.skip + static_cast<size_t>(st.fs) >= x.size())
    throw InputError::about_fields("{settle_s} leaves less than 1 s of record");
  // weight the whole record once (the filter sees the run from its start), then measure
  st.weighted = WeightingFilter(r.weighting, st.fs).apply(x);
  if (r.lowpass_hz > 0) {
    if (r.lowpass_hz >= st.fs / 2) throw InputError::about_fields("{lowpass_hz} must be below half the sample rate");
    st.weighted = butterworth_lowpass(st.weighted, st.fs, r.lowpass_hz);
  }
  const std::vector<double>& aw = st.weighted;
  st.whole = measure_weighted(std::vector<double>(aw.begin() + st.skip, aw.end()), st.fs);
  if (r.from_s >= 0 || r.to_s >= 0) {
    const size_t i0 = static_cast<size_t>(std::lround(std::max(r.from_s, r.settle_s) * st.fs));
    const size_t i1 = r.to_s >= 0 ? std::min(x.size(), static_cast<size_t>(std::lround(r.to_s * st.fs))) : x.size();
    if (!(i1 > i0 + static_cast<size_t>(st.fs)))
      throw InputError::about_fields("{from_s}/{to_s}: the window must hold at least 1 s of record");
    st.window = measure_weighted(std::vector<double>(aw.begin() + i0, aw.begin() + i1), st.fs);
  }
  return st;
}

nlohmann::json ride_json(const RideRequest& r, const RideStudy& st, const RideLimits& limits) {
  nlohmann::json j;
  j["whole_run"] = to_json(st.whole, r.weighting);
  j["whole_run"]["assessment"] = assess(st.whole, limits);
  if (st.window) {
    j["window"] = to_json(*st.window, r.weighting);
    j["window"]["assessment"] = assess(*st.window, limits);
    j["window_s"] = {r.from_s, r.to_s};
  }
  j["lowpass_hz"] = r.lowpass_hz;
  j["data"] = r.data;
  j["column"] = r.column;
  j["sample_rate_hz"] = st.fs;
  j["settle_s"] = r.settle_s;
  j["pk_pk_count"] = st.whole.pk.count;
  j["units"] = {
      {"max_pk_pk", "m/s^2"}, {"a95_pk_pk", "m/s^2"}, {"rms", "m/s^2"}, {"vdv", "m/s^1.75"}, {"mtvv", "m/s^2"}};
  return j;
}

bool plot_ride(const RideRequest& r, const RideStudy& st, const std::filesystem::path& png) {
  const std::vector<double>& aw = st.weighted;
  const double max_pk = st.whole.pk.max;
  std::vector<double> time(aw.size()), hi(aw.size(), max_pk / 2), lo(aw.size(), -max_pk / 2);
  for (size_t i = 0; i < time.size(); ++i) time[i] = i * st.dt;
  const Spectrum s = welch_psd(std::vector<double>(aw.begin() + st.skip, aw.end()), st.fs);
  const std::string of = " - " + r.data + ", column " + r.column;  // the record the figure is of
  double peak = 0;  // the largest value up to 80 Hz: the axis spans 6 decades below it
  for (size_t i = 0; i < s.f_hz.size() && s.f_hz[i] <= 80.0; ++i) peak = std::max(peak, s.psd[i]);
  std::vector<Panel> panels = {
      {weighting_name(r.weighting) + "-weighted acceleration; lines at +-max peak-to-peak / 2" + of,
       "t (s)",
       "weighted acceleration (m/s^2)",
       false,
       false,
       std::nullopt,
       {{"weighted", time, aw}, {"+max pk-pk/2", time, hi}, {"-max pk-pk/2", time, lo}}},
      {"spectrum of the weighted acceleration (Welch)" + of,
       "f (Hz)",
       "PSD ((m/s^2)^2/Hz)",
       false,
       true,
       std::make_pair(0.0, 80.0),
       {{"PSD", s.f_hz, s.psd}}}};
  if (peak > 0) panels[1].yrange = std::make_pair(peak * 1e-6, peak * 2);
  return plot_png(panels, png);
}

}  // namespace elevsim
