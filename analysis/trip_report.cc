#include "analysis/trip_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/gnuplot.h"
#include "analysis/ride_regions.h"
#include "analysis/spectrogram.h"
#include "analysis/welch_psd.h"
#include "common/input_error.h"

namespace elevsim {

namespace {

double sample_rate(const Table& ts) {
  const auto& t = ts.column("t");
  if (t.size() < 3 || !(t[1] > t[0])) throw InputError("trip report: the record needs 3 or more uniform samples");
  return 1.0 / (t[1] - t[0]);
}

// vertical marks at xs from lo to hi: two impulse series (gnuplot impulses start at 0)
std::vector<Series> marks(const std::vector<double>& xs, double lo, double hi, const std::string& title,
                          const std::string& colour) {
  Series up{title, xs, std::vector<double>(xs.size(), hi), "impulses lc rgb '" + colour + "'"};
  Series down{"", xs, std::vector<double>(xs.size(), lo), "impulses lc rgb '" + colour + "'"};
  return {up, down};
}

void append(std::vector<Series>& to, std::vector<Series> more) {
  for (auto& s : more) to.push_back(std::move(s));
}

}  // namespace

std::vector<JointLine> joint_lines(const std::vector<double>& x, double fs_hz, double from_s, double to_s,
                                   double speed_mps, double length_m, int harmonics, int welch_segment) {
  std::vector<JointLine> lines;
  if (!(length_m > 0) || !(speed_mps > 0)) return lines;
  const size_t i0 = static_cast<size_t>(std::lround(std::max(0.0, from_s) * fs_hz));
  const size_t i1 = std::min(x.size(), static_cast<size_t>(std::lround(std::max(0.0, to_s) * fs_hz)));
  if (i1 < i0 + 64) return lines;
  WelchOptions wo;
  wo.segment = welch_segment;
  const Spectrum s = welch_psd(std::vector<double>(x.begin() + i0, x.begin() + i1), fs_hz, wo);
  const double df = s.df();
  for (int k = 1; k <= harmonics; ++k) {
    JointLine l;
    l.harmonic = k;
    l.expected_hz = k * speed_mps / length_m;
    const double half = std::max(2 * df, 0.05 * l.expected_hz);
    std::vector<double> around;
    for (size_t b = 0; b < s.f_hz.size(); ++b) {
      const double f = s.f_hz[b], d = std::abs(f - l.expected_hz);
      if (d <= half && s.psd[b] > l.peak_psd) {
        l.peak_psd = s.psd[b];
        l.peak_hz = f;
      }
      if (f >= 0.5 * l.expected_hz && f <= 1.5 * l.expected_hz && d > 2 * half) around.push_back(s.psd[b]);
    }
    if (!around.empty()) {
      std::nth_element(around.begin(), around.begin() + around.size() / 2, around.end());
      l.background_psd = around[around.size() / 2];
    }
    lines.push_back(l);
  }
  return lines;
}

nlohmann::json trip_ride_report(const Table& ts, const TripTimes& times, const TripReportOptions& opt) {
  const double fs = sample_rate(ts);
  if (fs <= 250) throw InputError("trip report: the ISO 2631-1 weighting needs a record above 250 Hz");
  const std::vector<double>& a = ts.column(opt.column);
  const std::vector<RideRegion> regions = {{"whole_motion", times.motion_start_s, times.motion_end_s},
                                           {"constant_speed", times.cruise_start_s, times.cruise_end_s}};
  const auto rides = ride_over_regions(a, fs, Weighting::Wd, opt.lowpass_hz, regions);
  nlohmann::json j;
  for (const auto& r : rides) j[r.region.name] = to_json(r, Weighting::Wd, opt.limits);
  j["column"] = opt.column;
  j["weighting"] = weighting_name(Weighting::Wd);
  j["lowpass_hz"] = opt.lowpass_hz;
  j["limits"] = {{"source", opt.limits.source},
                 {"max_pk_pk_m_s2", opt.limits.max_pk_pk},
                 {"a95_pk_pk_m_s2", opt.limits.a95_pk_pk}};
  nlohmann::json lines = nlohmann::json::array();
  for (const JointLine& l : joint_lines(a, fs, times.cruise_start_s, times.cruise_end_s, times.cruise_speed_mps,
                                        opt.joint_length_m, opt.harmonics, opt.welch_segment))
    lines.push_back({{"harmonic", l.harmonic},
                     {"expected_hz", l.expected_hz},
                     {"peak_hz", l.peak_hz},
                     {"peak_psd_m2_s4_per_hz", l.peak_psd},
                     {"background_psd_m2_s4_per_hz", l.background_psd},
                     {"peak_over_background", l.background_psd > 0 ? l.peak_psd / l.background_psd : 0.0}});
  j["joint_lines"] = lines;
  j["joint_length_m"] = opt.joint_length_m;
  return j;
}

bool plot_trip_figures(const Table& ts, const TripTimes& times, const std::vector<std::vector<double>>& joints,
                       const TripReportOptions& opt, const std::string& title,
                       const std::function<std::filesystem::path(const std::string&)>& staged) {
  if (!gnuplot_available()) return false;
  const double fs = sample_rate(ts);
  const auto &t = ts.column("t"), &z = ts.column("z"), &v = ts.column("v_z"), &az = ts.column("a_z");
  const auto& a = ts.column(opt.column);
  const double V = times.cruise_speed_mps;
  double amax = 0, acc_max = 0;
  for (double x : a) amax = std::max(amax, std::abs(x));
  for (double x : az) acc_max = std::max(acc_max, std::abs(x));
  const std::vector<double> bounds = {times.motion_start_s, times.cruise_start_s, times.cruise_end_s,
                                      times.motion_end_s};

  // speed and acceleration against time, the region boundaries marked
  std::vector<Panel> profile = {
      {"speed profile - " + title, "t (s)", "v_z (m/s)", false, false, std::nullopt, {{"v_z", t, v}}},
      {"acceleration profile", "t (s)", "a_z (m/s^2)", false, false, std::nullopt, {{"a_z", t, az}}}};
  append(profile[0].series, marks(bounds, -1.1 * V, 1.1 * V, "motion start, cruise start/end, motion end", "#888888"));
  append(profile[1].series, marks(bounds, -1.1 * acc_max, 1.1 * acc_max, "", "#888888"));
  plot_png(profile, staged("trip_profile.png"), 1100, 300);

  // floor acceleration against height over the motion, joints marked
  std::vector<double> zm, am;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= times.motion_start_s && t[k] <= times.motion_end_s) zm.push_back(z[k]), am.push_back(a[k]);
  const char* colours[2] = {"#D55E00", "#009E73"};  // the figures' palette (Okabe and Ito): vermillion, bluish green
  const char* names[2] = {"joints, left rail", "joints, right rail"};
  std::vector<Panel> height = {
      {"lateral floor acceleration against the car's height - " + title,
       "z (m, car centre above the bottom landing)",
       opt.column + " (m/s^2)",
       false,
       false,
       std::nullopt,
       {}},
      {"the same, 20 m at constant speed", "z (m)", opt.column + " (m/s^2)", false, false, std::nullopt, {}}};
  for (auto& p : height)
    for (size_t r = 0; r < joints.size() && r < 2; ++r)
      append(p.series,
             marks(joints[r], -1.05 * amax * (r ? 0.9 : 1), 1.05 * amax * (r ? 0.9 : 1), names[r], colours[r]));
  for (auto& p : height) p.series.insert(p.series.begin(), Series{opt.column, zm, am, "lines lc rgb '#0072B2'"});
  const double zmid = 0.5 * (ts.column("z")[std::min(t.size() - 1, static_cast<size_t>(times.cruise_start_s * fs))] +
                             ts.column("z")[std::min(t.size() - 1, static_cast<size_t>(times.cruise_end_s * fs))]);
  height[1].xrange = std::make_pair(zmid - 10, zmid + 10);
  plot_png(height, staged("floor_vs_height.png"), 1100, 340);

  // spectrum of the constant-speed region, the joint lines k V / L marked
  const size_t c0 = static_cast<size_t>(std::lround(times.cruise_start_s * fs));
  const size_t c1 = std::min(a.size(), static_cast<size_t>(std::lround(times.cruise_end_s * fs)));
  if (c1 > c0 + 1024) {
    WelchOptions wo;
    wo.segment = opt.welch_segment;
    const Spectrum sp = welch_psd(std::vector<double>(a.begin() + c0, a.begin() + c1), fs, wo);
    double top = 0;
    for (size_t k = 0; k < sp.f_hz.size(); ++k)
      if (sp.f_hz[k] <= 20) top = std::max(top, sp.psd[k]);
    char head[200];
    std::snprintf(head, sizeof head,
                  "PSD of %s at constant speed (%.2f-%.2f s, V = %.3g m/s; Welch, %d-sample Hann segments) - ",
                  opt.column.c_str(), times.cruise_start_s, times.cruise_end_s, V, opt.welch_segment);
    Panel p{head + title,
            "f (Hz)",
            "PSD ((m/s^2)^2/Hz)",
            false,
            true,
            std::make_pair(0.0, 20.0),
            {{"PSD", sp.f_hz, sp.psd}}};
    if (opt.joint_length_m > 0) {
      std::vector<double> fk;
      for (int k = 1; k <= opt.harmonics; ++k) fk.push_back(k * V / opt.joint_length_m);
      char label[80];
      std::snprintf(label, sizeof label, "k V / L, k = 1..%d (L = %g m)", opt.harmonics, opt.joint_length_m);
      p.series.push_back({label, fk, std::vector<double>(fk.size(), 3 * top), "impulses lc rgb '#888888' dt 2"});
    }
    if (top > 0) p.yrange = std::make_pair(top * 1e-6, top * 4);  // 6 decades below the peak, the marks' 3x in view
    plot_png({p}, staged("constant_speed_spectrum.png"), 1100, 380);
  }

  // spectrogram of the floor acceleration with the lines k v_z / L
  const int frame = static_cast<int>(std::lround(4.096 * fs)), step = static_cast<int>(std::lround(0.128 * fs));
  if (a.size() >= static_cast<size_t>(frame)) {
    const Spectrogram sg = spectrogram(a, fs, frame, step);
    HeatMap hm;
    hm.title = "spectrogram of the lateral floor acceleration (4.1 s Hann frames) - " + title;
    hm.xlabel = "t (s)";
    hm.ylabel = "f (Hz)";
    hm.cblabel = "PSD (dB re 1 (m/s^2)^2/Hz)";
    hm.x = sg.t_s;
    hm.y = sg.f_hz;
    double top = -400;
    for (const auto& col : sg.psd) {
      std::vector<double> db(col.size());
      for (size_t k = 0; k < col.size(); ++k) {
        db[k] = 10 * std::log10(std::max(col[k], 1e-40));
        if (sg.f_hz[k] <= 12) top = std::max(top, db[k]);
      }
      hm.z.push_back(db);
    }
    hm.yrange = std::make_pair(0.0, 12.0);
    hm.zrange = std::make_pair(top - 60, top);
    if (opt.joint_length_m > 0 && opt.spectrogram_overlays)
      for (int k = 1; k <= opt.harmonics; ++k) {
        std::vector<double> tt, ff;
        for (size_t i = 0; i < t.size(); i += 50)
          tt.push_back(t[i]), ff.push_back(k * std::abs(v[i]) / opt.joint_length_m);
        char label[64];
        std::snprintf(label, sizeof label, "%d v_z / L (L = %g m)", k, opt.joint_length_m);
        hm.overlays.push_back({label, tt, ff, "lines dt 2 lw 1 lc rgb '#9ecae1'"});
      }
    plot_heatmap_png(hm, staged("spectrogram.png"));
  }
  return true;
}

}  // namespace elevsim
