// elevsim identify: the Hankel-Toeplitz model of the car from an excitation
// experiment on the engine model, validated on a fresh run.
#include <cstdio>
#include <iostream>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"
#include "analysis/decimation.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "cases/identify_figures.h"
#include "cases/identify_records.h"
#include "cases/identify_study.h"
#include "common/input_error.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

namespace {

struct IdentifyArgs {
  IdentifyRequest request;  // the records: the engine's experiment or a file (cases/identify_records.h)
  std::string p = "auto";
  int order = 0;
  int block_rows = 20;
  std::string out = "elevsim-identify";
  bool overwrite = false;  // --overwrite: replace a results folder (file) that --out names
};

// the engine's experiment, its opening line first
IdentifyRecords engine_run(IdentifyRequest& r, ProgressBar& bar) {
  const EngineModel engine = load_engine(r.car);
  const ExperimentEntry& ex = chosen_experiment(r);
  std::printf(
      "elevsim identify: %s car, %s experiment%s, %s excitation %.0f N, %g s at dt %g s, inputs %s, sensor "
      "noise x%g\n",
      r.car.load.load.c_str(), ex.name,
      ex.through_sensors ? (" through the " + r.exp.sensors.set + " sensors").c_str() : "", r.exp.excite.c_str(),
      r.exp.amplitude_n, r.exp.duration_s, r.exp.dt, r.inputs.c_str(), r.exp.noise_scale);
  return engine_records(engine, r, ex, [&bar](double f) { bar.update(f); });
}

// a recorded file, and the line that says what was read
IdentifyRecords data_run(const IdentifyRequest& r) {
  IdentifyRecords rec = data_records(r);
  const nlohmann::json& v = rec.validation;
  const int m = v["decimation"]["factor"].get<int>();
  std::printf("elevsim identify: %s, %zu samples at %g s (%s)", r.data.c_str(), v["record_samples"].get<size_t>(),
              v["record_sample_time_s"].get<double>(), v["record_sample_time_from"].get<std::string>().c_str());
  if (m > 1)
    std::printf(", block means of %d: %ld samples at dt %g s", m, v["samples_total"].get<long>(), rec.valid.dt);
  std::printf(", inputs %s, outputs %s, holdout %g\n", r.inputs.c_str(), r.data_outputs.c_str(), r.holdout);
  return rec;
}

void print_study(const IdentifyStudy& st, const IdentifyRecords& rec) {
  const int n = static_cast<int>(st.real.model.A.rows());
  const Eigen::VectorXd& sv = st.real.singular_values;
  const std::vector<std::string>& outputs = rec.train.output_names;
  std::printf("  model order %d (singular values %.3g %.3g ... %.3g | %.3g), p = %d\n", n, sv(0), sv(1), sv(n - 1),
              sv(n), st.p);
  std::printf("  modes (Hz, damping):");
  for (const Mode& m : st.modes) std::printf(" %.4g (%.3g)", m.frequency_hz, m.zeta);
  std::printf("\n");
  std::printf("  free-run fit on %s, %%:\n  %-12s %12s %14s\n", rec.describe.c_str(), "output", "identified",
              "Eq.15 baseline");
  for (size_t o = 0; o < outputs.size(); ++o)
    std::printf("  %-12s %12.2f %14.2f\n", outputs[o].c_str(), st.fit_sub(o), st.fit_ls(o));
  if (st.completed) {
    std::printf(
        "  completed for im-smc (x_c and the rail columns from the analytic structure; T's residual %.3g), "
        "fit with the true rail and x_c, %%:",
        st.completed->rail_map_residual);
    for (size_t o = 0; o < st.completed->outputs.size(); ++o)
      std::printf(" %s %.2f", st.completed->outputs[o].c_str(), st.fit_completed(o));
    std::printf("\n");
  }
  std::printf("  Table 1, %s (FP per Hz):\n  %-14s %10s %10s %12s %10s %14s\n", outputs[st.table1_column].c_str(), "",
              "Max", "Rms", "FB (Hz)", "FP", "FP at (Hz)");
  for (const auto& [name, ind] : {std::pair{"measured", st.measured}, std::pair{"identified", st.identified}})
    std::printf("  %-14s %10.4g %10.4g %5.2f-%5.2f %10.4g %14.2f\n", name, ind.max, ind.rms, ind.band_lo_hz,
                ind.band_hi_hz, ind.fp, ind.fp_hz);
}

int run(IdentifyArgs a) {
  OutputFolder out(a.out, a.overwrite);
  ProgressBar bar("identification");
  const IdentifyRecords rec = a.request.data.empty() ? engine_run(a.request, bar) : data_run(a.request);
  bar.update(0.7);
  IdentifySettings s;
  s.realisation.order = a.order;
  s.realisation.hankel_blocks = a.block_rows;
  s.p = a.p;
  s.recorded = !a.request.data.empty();
  s.experiment = a.request.exp.experiment;
  s.load = a.request.data.empty() ? a.request.car.load.load : "recorded: " + a.request.data;
  const IdentifyStudy st = identify_records(rec, s, [&](double f) { bar.update(f); });
  write_file_atomically(out.staged("identification.json"), identification_json(st, rec, s).dump(2) + "\n");
  write_file_atomically(out.staged("identified_model.json"), identified_model_file_json(st, rec, s).dump() + "\n");
  if (!plot_fig4(st, rec, out)) std::cerr << "elevsim: gnuplot not found: PNG figure skipped\n";
  out.commit();
  print_study(st, rec);
  std::printf("wrote %s/{identification.json, identified_model.json, fig4_acceleration.png}\n", a.out.c_str());
  return 0;
}

// the engine's experiment: which, through which sensors, and its excitation
void add_experiment_options(CLI::App& sub, const std::shared_ptr<IdentifyArgs>& a) {
  sub.add_option(
         "--experiment", a->request.experiment,
         "the experiment: " + experiment_names() +
             ". exact: inputs u and "
             "the exact rail xr, outputs with x_c; parked: the car at a landing, inputs u, outputs theta, a_com, "
             "theta_ddot (what a car measures); moving: the same while the car travels, the rail unmeasured; "
             "installation: the parked car read only through --sensors, zeroed at rest (inputs the force sensors, "
             "outputs the accelerometers, the rate gyro, the gaps; theta and a_com derived from the model)")
      ->capture_default_str();
  sub.add_option("--sensors", a->request.sensors,
                 "installation: the sensor set it reads through: " + sensor_set_names() +
                     " (their noise times --noise-scale; docs/control.md \"Sensor sets\")")
      ->check(CLI::IsMember({"ideal", "typical", "low-cost"}))
      ->each([a](const std::string&) { a->request.sensors_given = true; })
      ->capture_default_str();
  sub.add_option("--sensor-bias", a->request.sensor_bias,
                 "installation: on adds the set's sensor offsets (drawn from the seed), which the experiment zeroes "
                 "at rest; off: none")
      ->check(CLI::IsMember({"on", "off"}))
      ->each([a](const std::string&) { a->request.sensors_given = true; })
      ->type_name("TEXT")
      ->default_str("on");
  sub.add_option("--excite", a->request.exp.excite,
                 "actuator excitation: prbs (+-amplitude, 20 ms holds) or multisine "
                 "(0.2-40 Hz)")
      ->check(CLI::IsMember({"prbs", "multisine"}))
      ->capture_default_str();
  sub.add_option("--amplitude", a->request.exp.amplitude_n,
                 "excitation amplitude per actuator (N), inside the force limit")
      ->capture_default_str();
}

// --data: a recorded CSV instead of the engine, its columns and its validation part
void add_record_options(CLI::App& sub, IdentifyArgs& a) {
  sub.add_option("--data", a.request.data,
                 "identify from a recorded CSV instead of the engine (header row of column "
                 "names; time in the first column unless --time names it; --sample-time for a record "
                 "without one)");
  sub.add_option("--outputs", a.request.data_outputs, "with --data: the output columns, comma-separated");
  char uniform[160];
  std::snprintf(uniform, sizeof uniform,
                "with --data: the time column (s), strictly increasing, every step within "
                "%g%% of the first",
                100 * kUniformStepTolerance);
  sub.add_option("--time", a.request.time_column, uniform);
  sub.add_option("--sample-time", a.request.sample_time_s,
                 "with --data: the sample time (s) of a record without a time "
                 "column (every column is then data)")
      ->check(positive("s"));
  sub.add_option("--holdout", a.request.holdout, "with --data: the last fraction of the record kept for validation")
      ->capture_default_str();
}

}  // namespace

Command add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* sub =
      app.add_subcommand("identify",
                         "identify the Hankel-Toeplitz model of the car from an excitation experiment on the engine "
                         "model (guide-shoe actuators + rail), validated by a free run on a fresh experiment");
  add_car_options(*sub, a->request.car);
  add_rail_options(*sub, a->request.rail);
  add_experiment_options(*sub, a);
  sub->add_option("--duration", a->request.exp.duration_s, "identification experiment length (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--dt", a->request.exp.dt,
                  "identification sample time (s), a multiple of 0.001; with --data: a whole "
                  "multiple of the record's sample time, reached by block means (default there: "
                  "the record's own)")
      ->each([a](const std::string&) { a->request.dt_given = true; })
      ->capture_default_str();
  sub->add_option("--p", a->p,
                  "horizon p of the Hankel-Toeplitz model (samples), or auto (best validation fit "
                  "of the Eq. 15 baseline)")
      ->capture_default_str();
  sub->add_option("--order", a->order, "model order n (0: from the singular values)")
      ->check(whole_within(0, 200))
      ->capture_default_str();
  sub->add_flag("--gap-outputs", a->request.exp.gap_outputs,
                "also identify the roller gaps gap1..gap4 (m) as outputs, as im-smc's own identification does; "
                "--adapt on needs them (and order 12)");
  sub->add_option("--block-rows", a->block_rows, "block rows of the subspace Hankel matrices")->capture_default_str();
  sub->add_option("--inputs", a->request.inputs,
                  "model inputs: u,xr (actuator forces N and rail displacements m), u, or xr; "
                  "with --data: the input columns, comma-separated")
      ->each([a](const std::string&) { a->request.inputs_given = true; })
      ->capture_default_str();
  add_record_options(*sub, *a);
  sub->add_option("--noise-scale", a->request.exp.noise_scale,
                  "sensor noise, times the documented RMS (x_c 1e-6 m, "
                  "theta 1e-6 rad, a_com 3e-3 m/s^2, theta_ddot 3e-3 rad/s^2); installation: times the "
                  "--sensors set's densities")
      ->check(non_negative(""))
      ->capture_default_str();
  sub->add_option("--validation-seed", a->request.validation_seed, "seed of the validation run (default --seed + 1)");
  sub->add_option("--validation-duration", a->request.validation_duration_s, "validation run length (s)")
      ->capture_default_str();
  sub->add_option("--warmup", a->request.warmup_s, "start of the validation run left out of Table 1 (s)")
      ->capture_default_str();
  add_output_options(*sub, a->out, a->overwrite);
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
