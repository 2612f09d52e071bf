// elevsim ride: ride-quality report of a recorded acceleration (CSV).
#include <cstdio>
#include <iostream>
#include <optional>

#include "analysis/atomic_output.h"
#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "cases/ride_study.h"
#include "common/input_error.h"

namespace elevsim {

namespace {

struct RideArgs {
  RideRequest request;  // the record, its weighting and windows (cases/ride_study.h)
  std::string out, weighting = "wd";
  bool overwrite = false;  // --overwrite: replace a results folder that --out names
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

int run(const RideArgs& a) {
  std::unique_ptr<OutputFolder> out;
  if (!a.out.empty()) out = std::make_unique<OutputFolder>(a.out, a.overwrite);
  const RideRequest& q = a.request;
  const RideLimits limits = chosen_limits(a, q.weighting);
  const RideStudy st = ride_study(q);
  std::printf(
      "ride quality of %s, column %s (%zu samples at %.6g Hz, %s weighting%s, first %.3g s settling), "
      "limits %s:\n",
      q.data.c_str(), q.column.c_str(), st.samples, st.fs, weighting_name(q.weighting).c_str(),
      q.lowpass_hz > 0 ? (", low-pass " + std::to_string(q.lowpass_hz) + " Hz").c_str() : "", q.settle_s,
      limits.source.c_str());
  print_block("whole run (after the settling time)", st.whole, assess(st.whole, limits));
  if (st.window) print_block("window (constant speed)", *st.window, assess(*st.window, limits));
  if (out) {
    write_file_atomically(out->staged("ride.json"), ride_json(q, st, limits).dump(2) + "\n");
    if (!plot_ride(q, st, out->staged("ride.png"))) std::cerr << "elevsim: gnuplot not found: PNG figure skipped\n";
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
  sub->add_option("--data", a->request.data, "CSV file with a header row")->required();
  sub->add_option("--column", a->request.column, "column holding the acceleration (m/s^2)")->required();
  sub->add_option("--time", a->request.time_column, "time column (s); default the first column");
  sub->add_option("--dt", a->request.dt, "sample time (s), instead of a time column")->check(positive("s"));
  sub->add_option("--weighting", a->weighting, "wd (horizontal, default) or wk (vertical)")
      ->check(CLI::IsMember({"wd", "wk"}))
      ->each([a](const std::string& w) { a->request.weighting = w == "wk" ? Weighting::Wk : Weighting::Wd; });
  sub->add_option("--settle", a->request.settle_s,
                  "start of the record left out while the weighting filter settles (s)")
      ->check(non_negative("s"));
  sub->add_option("--from", a->request.from_s, "start of the constant-speed window (s from the record start)")
      ->check(non_negative("s"));
  sub->add_option("--to", a->request.to_s, "end of the constant-speed window (s)")->check(non_negative("s"));
  sub->add_option("--lowpass", a->request.lowpass_hz,
                  "optional second-order Butterworth low-pass of the weighted signal (Hz)")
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
