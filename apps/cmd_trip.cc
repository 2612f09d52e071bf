// elevsim trip: a whole trip through the shaft on a jerk-limited profile, and
// its ride report (ISO 18738-1 over the motion and the constant-speed region).
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>

#include "analysis/atomic_output.h"
#include "analysis/gnuplot.h"
#include "analysis/input_error.h"
#include "analysis/trip_report.h"
#include "analysis/vibration_metrics.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/progress_bar.h"
#include "cases/controller_files.h"
#include "cases/controller_preparation.h"
#include "apps/flag_checks.h"
#include "controllers/controller_registry.h"
#include "plugin/engine_simulation.h"
#include "plugin/learned_rail_map.h"
#include "plugin/shaft_rails.h"

namespace elevsim {

namespace {

// the default shaft: a random profile and joints every 5 m that kink the same way on average
constexpr const char* kDefaultTripRail = "psd+joints:kink_mean=2e-4";

struct TripArgs {
  CarOptions car;
  std::string trip;
  std::string rail = kDefaultTripRail;
  uint64_t seed = 1;
  std::string controller = "passive";
  double sample_rate_hz = 1000;
  double lowpass_hz = 0;
  bool learn_map = false;  // --learn-map
  ControlOptions control;
  PreparationOptions prep;
  std::string out = "elevsim-trip";
};

// sections of the joints terms (m): their spacing on the left rail; 0 without joints
double joint_length(const ShaftRails& s) {
  const auto& j = s.joints(0);
  return j.size() >= 2 ? (j.back() - j.front()) / (j.size() - 1) : 0.0;
}

void print_report(const nlohmann::json& r) {
  const double lowpass = r["lowpass_hz"].get<double>();
  const std::string band = lowpass > 0 ? ", low-pass " + std::to_string(lowpass) + " Hz" : "";
  std::printf("ride quality (ISO 18738-1: %s-weighted lateral floor acceleration%s; limits %s: max pk-pk %.2f, "
              "A95 %.2f m/s^2):\n",
              r["weighting"].get<std::string>().c_str(),
              band.c_str(),
              r["limits"]["source"].get<std::string>().c_str(), r["limits"]["max_pk_pk_m_s2"].get<double>(),
              r["limits"]["a95_pk_pk_m_s2"].get<double>());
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

int run(const TripArgs& a) {
  OutputFolder out(a.out);
  const TripSpec spec = parse_trip_flag(a.trip);
  const EngineModel engine = load_engine(a.car);
  if (!(a.sample_rate_hz > 250)) throw InputError("--sample-rate must be above 250 Hz for the ISO 2631-1 weighting");
  if (a.lowpass_hz > 0 && !(a.lowpass_hz < a.sample_rate_hz / 2))
    throw InputError("--lowpass must be below half of --sample-rate (Hz)");
  check_controller_flags({a.controller}, a.control, "--controller");
  const ControllerEntry& entry = controller_entry(a.controller);
  const auto rail = make_trip_rail(a.rail, spec, engine.parameters().h, a.seed);
  const TripProfile& trip = rail->trip();

  // the controller's preparation on the same kind of rail at the rated speed (its own seeds)
  RailOptions prep_rail;
  prep_rail.spec = a.rail;
  prep_rail.seed = a.seed;
  prep_rail.speed_mps = spec.speed_mps;
  const PreparedController preparation =
      prepare_controller(a.controller, engine, a.control, prep_rail, a.prep, progress_bars());
  const ControllerSetup& setup = preparation.setup;
  const nlohmann::json& prepared = preparation.report;
  std::unique_ptr<Controller> controller = build_controller(a.controller, engine, setup, a.prep);

  std::printf("elevsim trip: %s car (m_c %.0f kg, I_c %.0f kg m^2), controller %s\n  rail: %s\n",
              a.car.load.load.c_str(), engine.parameters().m_c, engine.parameters().I_c, controller->name().c_str(),
              rail->describe().c_str());
  std::printf("  motion %.2f-%.2f s (T = %.3f s), peak speed %.3g m/s%s, peak acceleration %.3g m/s^2, constant speed "
              "%.2f-%.2f s\n",
              trip.motion_start_s(), trip.motion_end_s(), trip.motion_time_s(), trip.peak_speed_mps(),
              trip.reaches_rated_speed() ? " (rated)" : " (below the rated speed: a short trip)",
              trip.peak_acceleration_mps2(), trip.cruise_start_s(), trip.cruise_end_s());

  std::vector<std::string> engine_warnings;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  SimulationOptions so;
  so.duration_s = trip.duration_s();
  so.sample_rate_hz = a.sample_rate_hz;
  so.host = host_options(a.control, a.seed);
  so.warnings = &engine_warnings;
  ProgressBar bar("simulating the trip");
  so.progress = [&](double f) { bar.update(f); };
  Table ts = simulate_engine(engine, controller.get(), *rail, so);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;  // the process's CPU time
  // the car's height, speed and acceleration along the shaft
  std::vector<double> z, vz, az;
  for (double t : ts.column("t")) {
    const TripState s = trip.at(t);
    z.push_back(s.z);
    vz.push_back(s.v);
    az.push_back(s.a);
  }
  ts.add("z", z);
  ts.add("v_z", vz);
  ts.add("a_z", az);

  const TripTimes times{trip.motion_start_s(), trip.motion_end_s(), trip.cruise_start_s(), trip.cruise_end_s(),
                        trip.peak_speed_mps()};
  TripReportOptions ro;
  ro.lowpass_hz = a.lowpass_hz;
  ro.joint_length_m = joint_length(rail->rails());
  nlohmann::json report;
  report["format"] = "elevsim-trip-report-1";
  report["trip"] = {{"height_m", spec.height_m},
                    {"rated_speed_mps", spec.speed_mps},
                    {"acceleration_limit_mps2", spec.acceleration_mps2},
                    {"jerk_limit_mps3", spec.jerk_mps3},
                    {"direction", spec.direction == TripDirection::up ? "up" : "down"},
                    {"dwell_s", spec.dwell_s},
                    {"trip_time_s", trip.motion_time_s()},
                    {"record_s", trip.duration_s()},
                    {"peak_speed_mps", trip.peak_speed_mps()},
                    {"peak_acceleration_mps2", trip.peak_acceleration_mps2()},
                    {"reaches_rated_speed", trip.reaches_rated_speed()},
                    {"motion_s", {trip.motion_start_s(), trip.motion_end_s()}},
                    {"constant_speed_s", {trip.cruise_start_s(), trip.cruise_end_s()}},
                    {"start_height_m", trip.start_height_m()},
                    {"end_height_m", trip.end_height_m()}};
  report["ride"] = trip_ride_report(ts, times, ro);
  report["controller"] = controller->name();
  report["load"] = a.car.load.load;
  report["car_mass_kg"] = engine.parameters().m_c;
  report["car_inertia_kgm2"] = engine.parameters().I_c;
  report["rail"] = rail->describe();
  report["rail_spec"] = a.rail;
  report["seed"] = a.seed;
  report["rail_joints_m"] = {{"left", rail->rails().joints(0)}, {"right", rail->rails().joints(1)}};
  report["simulation_wall_s"] = wall_s;
  report["simulation_cpu_s"] = cpu_s;
  report["engine_warnings"] = engine_warnings;
  if (!prepared.empty()) report["controller_preparation"] = prepared;
  report["control"] = control_settings_json(a.control, engine);
  for (const auto& w : engine_warnings) std::fprintf(stderr, "elevsim: MuJoCo warning in the trip: %s\n", w.c_str());

  MetricsOptions mo;
  mo.warmup_s = trip.motion_start_s();
  nlohmann::json metrics = vibration_metrics(ts, mo);
  metrics["controller"] = controller->name();
  metrics["load"] = a.car.load.load;
  metrics["rail"] = rail->describe();
  metrics["seed"] = a.seed;
  nlohmann::json cols;
  for (const auto& c : ts.names) cols[c] = c == "z" ? "m" : c == "v_z" ? "m/s" : timeseries_unit(c);
  metrics["timeseries_units"] = cols;

  if (a.learn_map) {  // the map the car learns from its own measurements, against the shaft's truth
    const RailMapEstimate learned = learn_rail_map(ts, engine.parameters());
    report["learned_map"] = rail_map_error(learned, rail->rails());
    report["learned_map"]["from"] = "gaps, tilt, centre accelerometer, actuator forces (noise-free record)";
    write_file_atomically(out.staged("rail_map_learned.csv"), to_csv(rail_map_table(learned)));
  }
  write_file_atomically(out.staged("timeseries.csv"), to_csv(ts));
  write_file_atomically(out.staged("trip.json"), report.dump(2) + "\n");
  write_file_atomically(out.staged("metrics.json"), metrics.dump(2) + "\n");
  if (needs_identified_model(entry, design_basis(a.control)) && a.prep.identified_file.empty())
    write_file_atomically(out.staged("identified_model.json"), identified_model_json(setup, a.car.load.load).dump() + "\n");
  if (entry.needs_tuned_lqr_weights && a.prep.weights_file.empty())
    write_file_atomically(out.staged("ga_lqr_weights.json"), prepared["weights"].dump(2) + "\n");
  if (entry.needs_tuned_smc_parameters && a.prep.smc_parameters_file.empty())
    write_file_atomically(out.staged("ga_smc_parameters.json"), prepared["smc_parameters"].dump(2) + "\n");
  const std::string title = a.car.load.load + " load, " + controller->name() + ", seed " + std::to_string(a.seed);
  const bool figures =
      plot_trip_figures(ts, times, {rail->rails().joints(0), rail->rails().joints(1)}, ro, title,
                        [&](const std::string& name) { return out.staged(name); });
  if (!figures) std::cerr << "elevsim: gnuplot not found: PNG figures skipped\n";
  out.commit();
  print_report(report["ride"]);
  if (a.learn_map)
    for (const char* side : {"left", "right"})
      for (const auto& b : report["learned_map"][side])
        std::printf("  learned map, %s rail, wavelengths %g-%g m: error %.3g m RMS of a %.3g m RMS rail (%.1f%%)\n",
                    side, b["wavelength_m"][0].get<double>(), b["wavelength_m"][1].get<double>(),
                    b["error_rms_m"].get<double>(), b["rail_rms_m"].get<double>(),
                    100 * b["relative_error"].get<double>());
  std::printf("simulated %.2f s of trip in %.2f s wall (%.2f s CPU)\n", trip.duration_s(), wall_s, cpu_s);
  std::printf("wrote %s/{timeseries.csv, trip.json, metrics.json%s}\n", a.out.c_str(),
              figures ? ", trip_profile.png, floor_vs_height.png, constant_speed_spectrum.png, spectrogram.png" : "");
  return 0;
}

}  // namespace

Command add_trip_command(CLI::App& app) {
  auto a = std::make_shared<TripArgs>();
  CLI::App* sub = app.add_subcommand(
      "trip", "a whole trip through the shaft on a jerk-limited profile, each roller reading the shaft's rail at its "
              "own height; writes DIR/timeseries.csv (with z, v_z, a_z), DIR/trip.json (ISO 18738-1 over the motion "
              "and the constant-speed region, limits, rail-joint lines), DIR/metrics.json and PNG figures");
  add_car_options(*sub, a->car);
  sub->add_option("--trip", a->trip, kTripSpecHelp)->required();
  sub->add_option("--rail", a->rail,
                  std::string("the shaft's rails as a map over height, terms summed with '+': psd, joints, csv:FILE "
                              "(first row at the bottom roller of the car at the bottom landing) or none (see "
                              "elevsim run --help; white noise is a signal in time and is refused)"))
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the shaft's rails (the same shaft on every trip, up or down) and of "
                                     "the sensor noise")
      ->check(non_negative(""))
      ->capture_default_str();
  sub->add_option("--controller", a->controller, controller_help())
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  sub->add_option("--sample-rate", a->sample_rate_hz, "recording rate of timeseries.csv (Hz, above 250)")
      ->check(positive("Hz"))
      ->capture_default_str();
  sub->add_option("--lowpass", a->lowpass_hz, "optional second-order Butterworth low-pass of the Wd-weighted floor "
                                              "acceleration before the peak-to-peak analysis (Hz; default none)")
      ->check(positive("Hz"));
  add_control_options(*sub, a->control);
  sub->add_option("--identified", a->prep.identified_file,
                  "im-smc and the controllers on --design-model identified: identified_model.json written by elevsim identify (default: identify the car first)")
      ->check(CLI::ExistingFile);
  sub->add_option("--weights", a->prep.weights_file,
                  "ga-lqr: LQR weights file (ga_lqr_weights.json; default: tune them first)")
      ->check(CLI::ExistingFile);
  sub->add_flag("--learn-map", a->learn_map,
               "also learn the rail map from the car's measurements (gaps, tilt, accelerometer, forces, through the "
               "analytic car): DIR/rail_map_learned.csv (height_m, left_m, right_m) and its error against the shaft "
               "per wavelength band in trip.json's learned_map");
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
