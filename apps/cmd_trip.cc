// elevsim trip: a whole trip through the shaft on a jerk-limited profile, and
// its ride report (ISO 18738-1 over the motion and the constant-speed region).
#include <cstdio>
#include <iostream>

#include "analysis/atomic_output.h"
#include "analysis/trip_report.h"
#include "analysis/vibration_metrics.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "apps/table_output.h"
#include "cases/case_pipeline.h"
#include "cases/controller_files.h"
#include "cases/controller_preparation.h"
#include "cases/trip_study.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "plugin/engine_simulation.h"
#include "plugin/learned_rail_map.h"
#include "plugin/shaft_rails.h"

namespace elevsim {

namespace {

struct TripArgs {
  CarOptions car;
  std::string trip;
  std::string rail = kDefaultShaftRail;
  uint64_t seed = 1;
  std::string controller = "passive";
  double sample_rate_hz = 1000;
  double lowpass_hz = 0;
  bool learn_map = false;  // --learn-map
  ControlOptions control;
  PreparationOptions prep;
  std::string out = "elevsim-trip";
  std::string format = "csv";  // --format: timeseries.csv or timeseries.mat
  bool overwrite = false;      // --overwrite: replace a results folder (file) that --out names
};

void print_report(const nlohmann::json& r) {
  const double lowpass = r["lowpass_hz"].get<double>();
  const std::string band = lowpass > 0 ? ", low-pass " + std::to_string(lowpass) + " Hz" : "";
  std::printf(
      "ride quality (ISO 18738-1: %s-weighted lateral floor acceleration%s; limits %s: max pk-pk %.2f, "
      "A95 %.2f m/s^2):\n",
      r["weighting"].get<std::string>().c_str(), band.c_str(), r["limits"]["source"].get<std::string>().c_str(),
      r["limits"]["max_pk_pk_m_s2"].get<double>(), r["limits"]["a95_pk_pk_m_s2"].get<double>());
  std::printf("  %-16s %9s %9s %14s %14s %10s\n", "region", "from (s)", "to (s)", "max pk-pk", "A95 pk-pk", "verdict");
  for (const char* key : {"whole_motion", "constant_speed"}) {
    const auto& g = r[key];
    if (!g["measured"].get<bool>()) {
      std::printf("  %-16s %9.2f %9.2f %14s %14s %10s\n", key, g["from_s"].get<double>(), g["to_s"].get<double>(), "-",
                  "-", "(< 1 s)");
      continue;
    }
    const bool ok = g["assessment"]["max_pk_pk_ok"].get<bool>() && g["assessment"]["a95_pk_pk_ok"].get<bool>();
    std::printf("  %-16s %9.2f %9.2f %10.4f m/s2 %10.4f m/s2 %10s\n", key, g["from_s"].get<double>(),
                g["to_s"].get<double>(), g["max_pk_pk"].get<double>(), g["a95_pk_pk"].get<double>(),
                ok ? "pass" : "FAIL");
  }
  for (const auto& l : r["joint_lines"])
    std::printf("  joint line %d v/L = %.3f Hz: PSD peak at %.3f Hz, %.1f x the neighbouring median\n",
                l["harmonic"].get<int>(), l["expected_hz"].get<double>(), l["peak_hz"].get<double>(),
                l["peak_over_background"].get<double>());
}

// --learn-map: the learned map's error per rail and band, and the trip back on it
void print_learned_map(const nlohmann::json& learned) {
  for (const char* side : {"left", "right"})
    for (const auto& b : learned[side])
      std::printf("  learned map, %s rail, wavelengths %g-%g m: error %.3g m RMS of a %.3g m RMS rail (%.1f%%)\n", side,
                  b["wavelength_m"][0].get<double>(), b["wavelength_m"][1].get<double>(),
                  b["error_rms_m"].get<double>(), b["rail_rms_m"].get<double>(),
                  100 * b["relative_error"].get<double>());
  const nlohmann::json& next = learned["next_trip"];
  std::printf(
      "  the trip %s with %s on the learned map: acceleration RMS %.4g m/s^2, max pk-pk %.4g m/s^2 over "
      "the motion\n",
      next["direction"].get<std::string>().c_str(), next["controller"].get<std::string>().c_str(),
      next["acceleration"]["rms"].get<double>(), next["ride"]["whole_motion"]["max_pk_pk"].get<double>());
}

// the trip's description as a case: the car, the controller, the shaft's rails along the trip
CaseDescription trip_case(const TripArgs& a) {
  CaseDescription c;
  c.car = a.car;
  c.controller = a.controller;
  c.control = a.control;
  c.preparation = a.prep;
  c.rail.spec = a.rail;
  c.rail.seed = a.seed;
  set_trip(c, parse_trip_flag(a.trip));
  c.rail.speed_mps = c.rail.trip->speed_mps;  // the preparation's rail sweeps the shaft at the rated speed
  c.sample_rate_hz = a.sample_rate_hz;
  return c;
}

// the trip's checks before any preparation or simulation
void check_trip(const TripArgs& a) {
  if (!(a.sample_rate_hz > 250)) throw InputError("--sample-rate must be above 250 Hz for the ISO 2631-1 weighting");
  if (a.lowpass_hz > 0 && !(a.lowpass_hz < a.sample_rate_hz / 2))
    throw InputError("--lowpass must be below half of --sample-rate (Hz)");
  check_controller_flags(
      a.learn_map ? std::vector<std::string>{a.controller, the_controller_where(&ControllerEntry::uses_rail_map).name}
                  : std::vector<std::string>{a.controller},
      a.control, "--controller");
}

// the progress bar and the trip's opening lines: the car, the rail, the profile's times
CaseHooks trip_hooks(const TripArgs& a, const EngineModel& engine, const HeightDrivenRail& rail) {
  CaseHooks hooks = progress_bar_hooks("simulating the trip");
  hooks.before_simulation = [&a, &engine, &rail](const Controller& controller, const RailExcitation&) {
    const TripProfile& trip = rail.trip();
    std::printf("elevsim trip: %s car (m_c %.0f kg, I_c %.0f kg m^2), controller %s\n  rail: %s\n",
                a.car.load.load.c_str(), engine.parameters().m_c, engine.parameters().I_c, controller.name().c_str(),
                rail.describe().c_str());
    std::printf(
        "  motion %.2f-%.2f s (T = %.3f s), peak speed %.3g m/s%s, peak acceleration %.3g m/s^2, constant "
        "speed %.2f-%.2f s\n",
        trip.motion_start_s(), trip.motion_end_s(), trip.motion_time_s(), trip.peak_speed_mps(),
        trip.reaches_rated_speed() ? " (rated)" : " (below the rated speed: a short trip)",
        trip.peak_acceleration_mps2(), trip.cruise_start_s(), trip.cruise_end_s());
  };
  return hooks;
}

int run(const TripArgs& a) {
  OutputFolder out(a.out, a.overwrite);
  const CaseDescription c = trip_case(a);
  const TripSpec& spec = *c.rail.trip;
  const EngineModel engine = load_engine(a.car);
  check_trip(a);
  const auto rail = make_trip_rail(a.rail, spec, engine.parameters().h, a.seed);  // the rails the case plays back
  const TripProfile& trip = rail->trip();
  SharedPreparation shared;  // with --learn-map, the trip back's im-smc-map shares an im-smc identification
  const CaseResult r = run_case(engine, c, trip_hooks(a, engine, *rail), &shared);
  const Table& ts = r.timeseries;

  TripReportOptions ro;
  ro.lowpass_hz = a.lowpass_hz;
  ro.joint_length_m = joint_length(rail->rails());
  const std::vector<std::string> notes = print_notes(r.prepared.notes);
  nlohmann::json report = trip_json(c, r, engine, *rail, ro, notes);
  for (const auto& w : r.engine_warnings) std::fprintf(stderr, "elevsim: MuJoCo warning in the trip: %s\n", w.c_str());
  const nlohmann::json metrics = trip_metrics(c, r, *rail);
  if (a.learn_map) {  // the map the car learns from its own measurements, against the shaft's truth
    const RailMapEstimate learned = learn_rail_map(ts, engine.parameters());
    report["learned_map"] = learned_map_report(engine, c, *rail, learned, ro, shared,
                                               progress_bar_hooks("the trip back with im-smc-map on the learned map"));
    write_file_atomically(out.staged("rail_map_learned.csv"), to_csv(rail_map_table(learned)));
  }
  const std::string table = write_table(a.format, out, "timeseries", ts, timeseries_unit);
  write_file_atomically(out.staged("trip.json"), report.dump(2) + "\n");
  write_file_atomically(out.staged("metrics.json"), metrics.dump(2) + "\n");
  write_prepared_files(out, a.controller, a.control, a.prep, r.prepared, a.car.load.load);  // for reuse
  RailOptions shown;  // the shaft's rails, by the seed of this trip
  shown.spec = a.rail;
  shown.seed = a.seed;
  const std::string title = a.car.load.load + " load, " + r.controller + "\n" +
                            conditions_text(a.control, shown, !controller_entry(a.controller).baseline);
  const bool figures = plot_trip_figures(ts, trip_times(trip), {rail->rails().joints(0), rail->rails().joints(1)}, ro,
                                         title, [&](const std::string& name) { return out.staged(name); });
  if (!figures) std::cerr << "elevsim: gnuplot not found: PNG figures skipped\n";
  out.commit();
  print_report(report["ride"]);
  if (a.learn_map) print_learned_map(report["learned_map"]);
  std::printf("simulated %.2f s of trip in %.2f s wall (%.2f s CPU)\n", trip.duration_s(), r.simulation_wall_s,
              r.simulation_cpu_s);
  std::printf("wrote %s/{%s, trip.json, metrics.json%s}\n", a.out.c_str(), table.c_str(),
              figures ? ", trip_profile.png, floor_vs_height.png, constant_speed_spectrum.png, spectrogram.png" : "");
  return 0;
}

}  // namespace

Command add_trip_command(CLI::App& app) {
  auto a = std::make_shared<TripArgs>();
  CLI::App* sub = app.add_subcommand(
      "trip",
      "a whole trip through the shaft on a jerk-limited profile, each roller reading the shaft's rail at its "
      "own height; writes DIR/timeseries.csv (with z, v_z, a_z), DIR/trip.json (ISO 18738-1 over the motion "
      "and the constant-speed region, limits, rail-joint lines), DIR/metrics.json and PNG figures");
  add_car_options(*sub, a->car);
  sub->add_option("--trip", a->trip, kTripSpecHelp)->required();
  sub->add_option("--rail", a->rail,
                  std::string("the shaft's rails as a map over height, terms summed with '+': psd, joints, csv:FILE "
                              "(first row at the bottom roller of the car at the bottom landing) or none (see "
                              "elevsim run --help; white noise is a signal in time and is refused)"))
      ->capture_default_str();
  sub->add_option("--seed", a->seed,
                  "seed of the shaft's rails (the same shaft on every trip, up or down) and of "
                  "the sensor noise")
      ->check(seed_value())
      ->capture_default_str();
  sub->add_option("--controller", a->controller, controller_help())
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  sub->add_option("--sample-rate", a->sample_rate_hz, "recording rate of timeseries.csv (Hz, above 250)")
      ->check(positive("Hz"))
      ->capture_default_str();
  sub->add_option("--lowpass", a->lowpass_hz,
                  "optional second-order Butterworth low-pass of the Wd-weighted floor "
                  "acceleration before the peak-to-peak analysis (Hz; default none)")
      ->check(positive("Hz"));
  add_control_options(*sub, a->control);
  add_preparation_file_options(*sub, a->prep);
  sub->add_flag("--learn-map", a->learn_map,
                "also learn the rail map from the car's measurements (gaps, tilt, accelerometer, forces, through the "
                "analytic car): DIR/rail_map_learned.csv (height_m, left_m, right_m) and its error against the shaft "
                "per wavelength band in trip.json's learned_map; then the trip back the other way with im-smc-map "
                "reading that map (registered by height, no error added), its ride report in learned_map.next_trip");
  add_format_option(*sub, a->format, "the time series (timeseries.csv or timeseries.mat)");
  add_output_options(*sub, a->out, a->overwrite);
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
