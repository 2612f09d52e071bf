// elevsim ride: ride-quality report of a recorded acceleration (CSV).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"
#include "analysis/gnuplot.h"
#include "analysis/ride_limits.h"
#include "analysis/ride_quality.h"
#include "analysis/welch_psd.h"
#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/input_error.h"

namespace elevsim {

namespace {

struct RideArgs {
  std::string data, column, time_column, out, weighting = "wd";
  bool overwrite = false;  // --overwrite: replace a results folder that --out names
  double dt = 0, settle_s = 0;
  double from_s = -1, to_s = -1;  // constant-speed window (s), optional
  double lowpass_hz = 0;          // optional analysis low-pass (Hz)
  std::string limits = "gb10058";
  double limit_max = 0, limit_a95 = 0;
};

void print_block(const char* title, const RideQuality& r, const nlohmann::json& verdict) {
  std::printf("  %s:\n", title);
  std::printf("    max peak-to-peak  %10.4g m/s^2   limit %.3g: %s   (ISO 18738-1, %zu values)\n", r.pk.max,
              verdict["max_pk_pk_limit"].get<double>(), verdict["max_pk_pk_ok"].get<bool>() ? "pass" : "FAIL",
              r.pk.count);
  std::printf("    A95 peak-to-peak  %10.4g m/s^2   limit %.3g: %s\n", r.pk.a95,
              verdict["a95_pk_pk_limit"].get<double>(), verdict["a95_pk_pk_ok"].get<bool>() ? "pass" : "FAIL");
  std::printf("    weighted RMS      %10.4g m/s^2   (ISO 2631-1)\n", r.rms);
  std::printf("    VDV               %10.4g m/s^1.75\n", r.vdv);
  std::printf("    MTVV (1 s)        %10.4g m/s^2\n", r.mtvv);
}

// the limits the run is assessed against: GB/T 10058's for the weighting, or --limits custom
RideLimits chosen_limits(const RideArgs& a, Weighting w) {
  RideLimits limits = w == Weighting::Wd ? gb10058_horizontal() : gb10058_vertical();
  if (a.limits == "custom") limits = {"custom (--limit-max-pk-pk, --limit-a95)", 0, 0};
  if (a.limit_max > 0) limits.max_pk_pk = a.limit_max;
  if (a.limit_a95 > 0) limits.a95_pk_pk = a.limit_a95;
  if (a.limits == "custom" && !(limits.max_pk_pk > 0 && limits.a95_pk_pk > 0))
    throw InputError("--limits custom needs --limit-max-pk-pk and --limit-a95 (m/s^2)");
  return limits;
}

// ride.json: the whole run's and the window's indicators and assessments, the settings, the units
nlohmann::json ride_json(const RideArgs& a, Weighting w, double fs, const RideQuality& r,
                         const std::optional<RideQuality>& window, const RideLimits& limits) {
  nlohmann::json j;
  j["whole_run"] = to_json(r, w);
  j["whole_run"]["assessment"] = assess(r, limits);
  if (window) {
    j["window"] = to_json(*window, w);
    j["window"]["assessment"] = assess(*window, limits);
    j["window_s"] = {a.from_s, a.to_s};
  }
  j["lowpass_hz"] = a.lowpass_hz;
  j["data"] = a.data;
  j["column"] = a.column;
  j["sample_rate_hz"] = fs;
  j["settle_s"] = a.settle_s;
  j["pk_pk_count"] = r.pk.count;
  j["units"] = {
      {"max_pk_pk", "m/s^2"}, {"a95_pk_pk", "m/s^2"}, {"rms", "m/s^2"}, {"vdv", "m/s^1.75"}, {"mtvv", "m/s^2"}};
  return j;
}

// ride.png: the weighted acceleration with lines at +-max pk-pk / 2, and its
// spectrum after the settling time (`skip` samples); false without gnuplot
bool plot_ride(const RideArgs& a, Weighting w, double fs, double dt, size_t skip, const std::vector<double>& aw,
               const RideQuality& r, const std::filesystem::path& png) {
  std::vector<double> time(aw.size()), hi(aw.size(), r.pk.max / 2), lo(aw.size(), -r.pk.max / 2);
  for (size_t i = 0; i < time.size(); ++i) time[i] = i * dt;
  const Spectrum s = welch_psd(std::vector<double>(aw.begin() + skip, aw.end()), fs);
  const std::string of = " - " + a.data + ", column " + a.column;  // the record the figure is of
  double peak = 0;  // the largest value up to 80 Hz: the axis spans 6 decades below it
  for (size_t i = 0; i < s.f_hz.size() && s.f_hz[i] <= 80.0; ++i) peak = std::max(peak, s.psd[i]);
  std::vector<Panel> panels = {{weighting_name(w) + "-weighted acceleration; lines at +-max peak-to-peak / 2" + of,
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

int run(const RideArgs& a) {
  std::unique_ptr<OutputFolder> out;
  if (!a.out.empty()) out = std::make_unique<OutputFolder>(a.out, a.overwrite);
  bool header = false;
  const Table t = read_csv(a.data, &header);
  if (!header) throw InputError(a.data + ": the first row must name the columns");
  std::vector<double> x;
  try {
    x = t.column(a.column);
  } catch (const InputError& e) {
    throw InputError("--column: " + a.data + ": " + e.what());
  }
  const double dt = a.dt != 0 ? a.dt : uniform_sample_time(t, a.data, a.time_column);
  if (!(dt > 0)) throw InputError("--dt or the time column: the sample time must be positive");
  const double fs = 1 / dt;
  if (fs <= 250)
    throw InputError(a.data + ": sample rate " + std::to_string(fs) +
                     " Hz; the ISO 2631-1 weighting needs more than 250 Hz");
  const Weighting w = a.weighting == "wk" ? Weighting::Wk : Weighting::Wd;
  const size_t skip = static_cast<size_t>(std::lround(a.settle_s * fs));
  if (skip + static_cast<size_t>(fs) >= x.size()) throw InputError("--settle leaves less than 1 s of record");
  const RideLimits limits = chosen_limits(a, w);

  // weight the whole record once (the filter sees the run from its start), then measure
  std::vector<double> aw = WeightingFilter(w, fs).apply(x);
  if (a.lowpass_hz > 0) {
    if (a.lowpass_hz >= fs / 2) throw InputError("--lowpass must be below half the sample rate");
    aw = butterworth_lowpass(aw, fs, a.lowpass_hz);
  }
  const RideQuality r = measure_weighted(std::vector<double>(aw.begin() + skip, aw.end()), fs);
  std::optional<RideQuality> window;
  if (a.from_s >= 0 || a.to_s >= 0) {
    const size_t i0 = static_cast<size_t>(std::lround(std::max(a.from_s, a.settle_s) * fs));
    const size_t i1 = a.to_s >= 0 ? std::min(x.size(), static_cast<size_t>(std::lround(a.to_s * fs))) : x.size();
    if (!(i1 > i0 + static_cast<size_t>(fs)))
      throw InputError("--from/--to: the window must hold at least 1 s of record");
    window = measure_weighted(std::vector<double>(aw.begin() + i0, aw.begin() + i1), fs);
  }

  std::printf(
      "ride quality of %s, column %s (%zu samples at %.6g Hz, %s weighting%s, first %.3g s settling), "
      "limits %s:\n",
      a.data.c_str(), a.column.c_str(), x.size(), fs, weighting_name(w).c_str(),
      a.lowpass_hz > 0 ? (", low-pass " + std::to_string(a.lowpass_hz) + " Hz").c_str() : "", a.settle_s,
      limits.source.c_str());
  print_block("whole run (after the settling time)", r, assess(r, limits));
  if (window) print_block("window (constant speed)", *window, assess(*window, limits));
  if (out) {
    write_file_atomically(out->staged("ride.json"), ride_json(a, w, fs, r, window, limits).dump(2) + "\n");
    if (!plot_ride(a, w, fs, dt, skip, aw, r, out->staged("ride.png")))
      std::cerr << "elevsim: gnuplot not found: PNG figure skipped\n";
    out->commit();
    std::printf("wrote %s/{ride.json, ride.png}\n", a.out.c_str());
  }
  return 0;
}

}  // namespace

Command add_ride_command(CLI::App& app) {
  auto a = std::make_shared<RideArgs>();
  CLI::App* sub = app.add_subcommand("ride",
                                     "ride-quality report of a recorded acceleration (m/s^2) from a CSV "
                                     "file: ISO 18738-1 max and A95 peak-to-peak, ISO 2631-1 weighted "
                                     "RMS, VDV and MTVV");
  sub->add_option("--data", a->data, "CSV file with a header row")->required();
  sub->add_option("--column", a->column, "column holding the acceleration (m/s^2)")->required();
  sub->add_option("--time", a->time_column, "time column (s); default the first column");
  sub->add_option("--dt", a->dt, "sample time (s), instead of a time column")->check(positive("s"));
  sub->add_option("--weighting", a->weighting, "wd (horizontal, default) or wk (vertical)")
      ->check(CLI::IsMember({"wd", "wk"}));
  sub->add_option("--settle", a->settle_s, "start of the record left out while the weighting filter settles (s)")
      ->check(non_negative("s"));
  sub->add_option("--from", a->from_s, "start of the constant-speed window (s from the record start)")
      ->check(non_negative("s"));
  sub->add_option("--to", a->to_s, "end of the constant-speed window (s)")->check(non_negative("s"));
  sub->add_option("--lowpass", a->lowpass_hz, "optional second-order Butterworth low-pass of the weighted signal (Hz)")
      ->check(positive("Hz"));
  sub->add_option("--limits", a->limits,
                  "acceptance limits: gb10058 (GB/T 10058-2009: horizontal max pk-pk 0.20, "
                  "A95 0.15 m/s^2; vertical 0.30, 0.20) or custom")
      ->check(CLI::IsMember({"gb10058", "custom"}))
      ->capture_default_str();
  sub->add_option("--limit-max-pk-pk", a->limit_max, "limit on the maximum peak-to-peak value (m/s^2)")
      ->check(positive("m/s^2"));
  sub->add_option("--limit-a95", a->limit_a95, "limit on A95 (m/s^2)")->check(positive("m/s^2"));
  sub->add_option("--out", a->out, "folder for ride.json and ride.png");
  sub->add_flag("--overwrite", a->overwrite, "replace the output if it exists (only a results folder of elevsim)");
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
