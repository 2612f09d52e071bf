#include "cases/run_figures.h"

#include <algorithm>
#include <cstdio>

#include "analysis/gnuplot.h"
#include "analysis/welch_psd.h"

namespace elevsim {

bool plot_run(const Table& ts, const MetricsOptions& mo, OutputFolder& out, const std::string& title) {
  const auto& t = ts.column("t");
  std::vector<Panel> time_panels, freq_panels;
  for (const auto& src : metric_sources()) {
    time_panels.push_back({std::string(src.key) + " - " + title,
                           "t (s)",
                           std::string(src.column) + " (" + src.unit + ")",
                           false,
                           false,
                           std::nullopt,
                           {{src.column, t, ts.column(src.column)}}});
    const auto& c = ts.column(src.column);
    size_t first = 0;
    while (first < t.size() && t[first] < mo.warmup_s) ++first;
    const Spectrum s = welch_psd(std::vector<double>(c.begin() + first, c.end()), 1.0 / (t[1] - t[0]), mo.welch);
    freq_panels.push_back({std::string(src.key) + " PSD (Welch, steady window) - " + title,
                           "f (Hz)",
                           "PSD ((" + std::string(src.unit) + ")^2/Hz)",
                           false,
                           true,
                           std::make_pair(0.0, 40.0),
                           {{src.column, s.f_hz, s.psd}}});
    double peak = 0;  // the largest value up to 40 Hz: the axis spans 6 decades below it, as compare's
    for (size_t i = 0; i < s.f_hz.size() && s.f_hz[i] <= 40.0; ++i) peak = std::max(peak, s.psd[i]);
    if (peak > 0) freq_panels.back().yrange = std::make_pair(peak * 1e-6, peak * 2);
  }
  return plot_png(time_panels, out.staged("timeseries.png"), 1100, 260) &&
         plot_png(freq_panels, out.staged("spectrum.png"), 1100, 260);
}

// --adapt on: the estimates against the car's true mass and inertia
void plot_adaptation(const Table& ts, const EngineModel& engine, const LoadChange& change, const std::string& title,
                     OutputFolder& out) {
  const auto& t = ts.column("t");
  std::vector<double> m(t.size()), I(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    const bool after = change.time_s >= 0 && t[k] >= change.time_s;
    m[k] = after ? change.mass_kg : engine.parameters().m_c;
    I[k] = after ? change.inertia_kgm2 : engine.parameters().I_c;
  }
  const std::vector<Panel> panels = {{"car mass: online estimate (adaptation) and the engine car's\n" + title,
                                      "t (s)",
                                      "m_c (kg)",
                                      false,
                                      false,
                                      std::nullopt,
                                      {{"estimate", t, ts.column("m_c_estimate")}, {"engine car", t, m}}},
                                     {"car tilt inertia: online estimate and the engine car's",
                                      "t (s)",
                                      "I_c (kg m^2)",
                                      false,
                                      false,
                                      std::nullopt,
                                      {{"estimate", t, ts.column("I_c_estimate")}, {"engine car", t, I}}}};
  plot_png(panels, out.staged("adaptation.png"), 1100, 300);
}

// --online-id on: the one-step prediction errors of the online identification
void plot_online_identification(const Table& ts, const LoadChange& change, const std::string& title,
                                OutputFolder& out) {
  const auto& t = ts.column("t");
  char note[64] = "";
  if (change.time_s >= 0) std::snprintf(note, sizeof note, " (load change at %.2f s)", change.time_s);
  const std::vector<Panel> panels = {
      {std::string("online identification: one-step prediction error of x_c''") + note + "\n" + title,
       "t (s)",
       "error (m/s^2)",
       false,
       false,
       std::nullopt,
       {{"rls_error_xddot_c", t, ts.column("rls_error_xddot_c")}}},
      {"online identification: one-step prediction error of theta''",
       "t (s)",
       "error (rad/s^2)",
       false,
       false,
       std::nullopt,
       {{"rls_error_theta_ddot", t, ts.column("rls_error_theta_ddot")}}}};
  plot_png(panels, out.staged("online_identification.png"), 1100, 300);
}

}  // namespace elevsim
