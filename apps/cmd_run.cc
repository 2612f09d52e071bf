// elevsim run: headless simulation of the car under rail excitation.
#include <cstdio>
#include <iostream>

#include "analysis/atomic_output.h"
#include "analysis/gnuplot.h"
#include "analysis/vibration_metrics.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "apps/table_output.h"
#include "cases/case_pipeline.h"
#include "cases/controller_files.h"
#include "cases/run_figures.h"
#include "cases/run_study.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "controllers/identification/online_identifier.h"

namespace elevsim {

namespace {

struct RunArgs {
  CaseDescription description;  // the car, controller, rail, control, preparation, duration and rates
  double load_change_s = -1;
  std::string online_id = "off";  // --online-id: RLS of the lifted model in the control callback
  OnlineIdentifierOptions online;
  double online_dt_s = 0.005;
  bool online_flags_given = false;  // --online-id-p, -dt or -memory on the command line
  std::string trip;                 // --trip: a whole trip through the shaft
  std::string out = "elevsim-run";
  std::string format = "csv";  // --format: timeseries.csv or timeseries.mat
  bool overwrite = false;      // --overwrite: replace a results folder (file) that --out names
};

void print_metrics(const nlohmann::json& m) {
  std::printf("indicators at the car's centre of mass, window %.1f-%.1f s:\n", m["window_s"][0].get<double>(),
              m["window_s"][1].get<double>());
  std::printf("  %-30s %12s %12s %12s %8s  %s\n", "indicator", "max", "rms", "fp (PSD peak)", "fp_hz",
              "band_hz (90% energy)");
  for (const auto& src : metric_sources()) {
    const auto& j = m[src.key];
    const std::string label = std::string(src.key) + " (" + src.unit + ")";
    std::printf("  %-30s %12.4g %12.4g %12.4g %8.2f  %.2f-%.2f\n", label.c_str(), j["max"].get<double>(),
                j["rms"].get<double>(), j["fp"].get<double>(), j["fp_hz"].get<double>(), j["band_hz"][0].get<double>(),
                j["band_hz"][1].get<double>());
  }
  std::printf("ride quality (ISO 18738-1 / ISO 2631-1, Wd-weighted lateral acceleration, m/s^2):\n");
  std::printf("  %-30s %12s %12s %12s %12s %12s\n", "position", "max_pk_pk", "a95_pk_pk", "wd_rms", "vdv m/s^1.75",
              "mtvv");
  for (const char* where : {"floor", "com"}) {
    const auto& r = m["ride_quality"][where];
    std::printf("  %-30s %12.4g %12.4g %12.4g %12.4g %12.4g\n", where, r["max_pk_pk"].get<double>(),
                r["a95_pk_pk"].get<double>(), r["wd_rms"].get<double>(), r["vdv"].get<double>(),
                r["mtvv"].get<double>());
  }
}

// --online-id: its settings checked, the sample time as whole control periods
OnlineIdentifierOptions online_identifier_options(const RunArgs& a, const CaseDescription& c) {
  if (a.online_id != "on" && a.online_flags_given)
    throw InputError("--online-id-p, --online-id-dt and --online-id-memory need --online-id on");
  return a.online_id == "on" ? online_identifier_at(a.online, a.online_dt_s, c) : a.online;
}

// the run's checks before any preparation or simulation; the indicators check again
void check_run(const CaseDescription& c) {
  check_steady_window(c.duration_s, c.warmup_s);
  if (!(c.sample_rate_hz > 250)) throw InputError("--sample-rate must be above 250 Hz for the ISO 2631-1 weighting");
  check_controller_flags({c.controller}, c.control, "--controller");
  check_preparation_files({c.controller}, c.control, c.preparation, "--controller");
}

// the progress bar, the online identifier wrapped around the law (--online-id
// on: `online` points at it) and the run's opening lines
CaseHooks run_hooks(const RunArgs& a, const CaseDescription& c, const EngineModel& engine,
                    const OnlineIdentifierOptions& online_options, const OnlineIdentifier*& online) {
  CaseHooks hooks = progress_bar_hooks("simulating " + std::to_string(static_cast<int>(c.duration_s)) + " s");
  if (a.online_id == "on")
    hooks.watch = [&engine, &online, online_options,
                   rate = c.control.control_rate_hz](std::unique_ptr<Controller> law) {
      auto watcher = std::make_unique<OnlineIdentifier>(std::move(law), 1.0 / rate, engine.parameters().floor_height,
                                                        online_options);
      online = watcher.get();
      return std::unique_ptr<Controller>(std::move(watcher));
    };
  hooks.before_simulation = [&engine, load = c.car.load.load, change = c.load_change](const Controller& controller,
                                                                                      const RailExcitation& rail) {
    std::printf("elevsim run: %s car (m_c %.0f kg, I_c %.0f kg m^2), controller %s\n  rail: %s\n", load.c_str(),
                engine.parameters().m_c, engine.parameters().I_c, controller.name().c_str(), rail.describe().c_str());
    if (change.time_s >= 0)
      std::printf("  at t = %.2f s the car becomes %s (m_c %.0f kg, I_c %.0f kg m^2)\n", change.time_s,
                  other_load(load).c_str(), change.mass_kg, change.inertia_kgm2);
  };
  return hooks;
}

// the adaptation's and the online identification's closing lines
void print_estimates(const CaseResult& r, const OnlineIdentifier* online, double from) {
  const Table& ts = r.timeseries;
  if (r.diagnostics.contains("adaptation")) {
    const nlohmann::json& d = r.diagnostics["adaptation"];
    std::printf(
        "adaptation: m_c estimate %.0f kg, I_c estimate %.0f kg m^2 at the end (model car %.0f kg, %.0f kg m^2)\n",
        d["final_mass_estimate_kg"].get<double>(), d["final_inertia_estimate_kgm2"].get<double>(),
        d["model_car_mass_kg"].get<double>(), d["model_car_inertia_kgm2"].get<double>());
  }
  if (online)
    std::printf(
        "online identification: p %d, %.0f ms samples, memory %.2f s; one-step error rms x_c'' %.3g of %.3g "
        "m/s^2, theta'' %.3g of %.3g rad/s^2\n",
        online->options().p, 1e3 * online->sample_time_s(), online->options().memory_s,
        rms_from(ts, "rls_error_xddot_c", from), rms_from(ts, "a_com", from),
        rms_from(ts, "rls_error_theta_ddot", from), rms_from(ts, "theta_ddot", from));
}

int run(const RunArgs& a) {
  CaseDescription c = a.description;
  OutputFolder out(a.out, a.overwrite);
  const EngineModel engine = load_engine(c.car);
  check_run(c);
  const OnlineIdentifierOptions online_options = online_identifier_options(a, c);  // before any preparation
  c.load_change = load_change_at(a.load_change_s, c);
  const OnlineIdentifier* online = nullptr;
  const CaseResult r = run_case(engine, c, run_hooks(a, c, engine, online_options, online));
  const Table& ts = r.timeseries;
  const bool adapted = ts.has("m_c_estimate");  // the adaptation's estimates, recorded with the run
  print_estimates(r, online, c.warmup_s);
  const std::vector<std::string> notes = print_notes(r.prepared.notes);
  const nlohmann::json metrics = run_metrics(r, c, engine, online, notes);
  for (const auto& w : r.engine_warnings) std::fprintf(stderr, "elevsim: MuJoCo warning in the run: %s\n", w.c_str());

  const std::string table = write_table(a.format, out, "timeseries", ts, timeseries_unit);
  write_file_atomically(out.staged("metrics.json"), metrics.dump(2) + "\n");
  write_prepared_files(out, c.controller, c.control, c.preparation, r.prepared, c.car.load.load);  // for reuse
  MetricsOptions mo;
  mo.warmup_s = c.warmup_s;
  const bool controlled = !controller_entry(c.controller).baseline;
  const std::string title =
      c.car.load.load + " load, " + r.controller + "\n" + conditions_text(c.control, c.rail, controlled);
  if (!plot_run(ts, mo, out, title)) std::cerr << "elevsim: gnuplot not found: PNG figures skipped\n";
  if (adapted && gnuplot_available()) plot_adaptation(ts, engine, c.load_change, title, out);
  if (online && gnuplot_available()) plot_online_identification(ts, c.load_change, title, out);
  out.commit();
  print_metrics(metrics);
  std::printf("wrote %s/{%s, metrics.json, timeseries.png, spectrum.png%s%s}\n", a.out.c_str(), table.c_str(),
              adapted ? ", adaptation.png" : "", online ? ", online_identification.png" : "");
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run",
                                     "headless simulation of the engine model under rail excitation; writes "
                                     "DIR/timeseries.csv (SI units), DIR/metrics.json and PNG figures");
  add_car_options(*sub, a->description.car);
  add_rail_options(*sub, a->description.rail);
  add_trip_option(*sub, a->trip);
  sub->add_option("--controller", a->description.controller, controller_help())
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  sub->add_option("--duration", a->description.duration_s, "simulated time (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--warmup", a->description.warmup_s, "start of the record left out of the indicators (s)")
      ->capture_default_str();
  sub->add_option("--sample-rate", a->description.sample_rate_hz, "recording rate of timeseries.csv (Hz, above 250)")
      ->check(positive("Hz"))
      ->capture_default_str();
  add_control_options(*sub, a->description.control);
  add_preparation_file_options(*sub, a->description.preparation);
  sub->add_option("--load-change", a->load_change_s,
                  "time (s) at which the rated load is added (--load light) or taken off (--load heavy)")
      ->check(non_negative("s"));
  sub->add_option("--online-id", a->online_id,
                  "on: RLS of the lifted model (Eq. 11, first block row) in the control callback, watching the "
                  "controller: inputs the actuator force sensors and the rail from a rail map (--rail-map-*), outputs "
                  "theta, x_c'' and theta''; adds its one-step prediction errors to timeseries.csv")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  sub->add_option("--online-id-p", a->online.p, "online identification: horizon p of the lifted model (samples)")
      ->check(whole_within(1, 20, "samples"))
      ->capture_default_str();
  sub->add_option("--online-id-dt", a->online_dt_s,
                  "online identification: sample time (s), a whole number of control periods (block means)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--online-id-memory", a->online.memory_s,
                  "online identification: memory of the forgetting factor (s), lambda = 1 - dt/memory")
      ->check(positive("s"))
      ->capture_default_str();
  add_format_option(*sub, a->format, "the time series (timeseries.csv or timeseries.mat)");
  add_output_options(*sub, a->out, a->overwrite);
  return {sub, [a, sub] {
            apply_trip_option(*sub, a->trip, a->description);
            a->online_flags_given =
                sub->count("--online-id-p") + sub->count("--online-id-dt") + sub->count("--online-id-memory") > 0;
            return run(*a);
          }};
}

}  // namespace elevsim
