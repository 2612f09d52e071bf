// elevsim identify: the Hankel-Toeplitz model of the car from an excitation
// experiment on the engine model, validated on a fresh run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "analysis/atomic_output.h"
#include "analysis/csv_table.h"
#include "analysis/decimation.h"
#include "analysis/gnuplot.h"
#include "analysis/indicators.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "cases/identify_study.h"
#include "common/input_error.h"
#include "controllers/identification/actuator_model_completion.h"
#include "controllers/identification/lifted_identification.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

namespace {

struct IdentifyArgs {
  CarOptions car;
  RailOptions rail;
  ExperimentOptions exp;
  std::string inputs = "u,xr";
  std::string experiment = "exact";  // --experiment (plugin/identification_experiment.h)
  std::string p = "auto";
  int order = 0;
  int block_rows = 20;
  uint64_t validation_seed = 0;  // 0: seed + 1
  double validation_duration_s = 30;
  double warmup_s = kDefaultWarmup_s;
  std::string out = "elevsim-identify";
  bool overwrite = false;  // --overwrite: replace a results folder (file) that --out names
  // recorded data instead of the engine
  std::string data, data_outputs, time_column;
  double sample_time_s = 0;   // --sample-time: a record without a time column (0: not given)
  bool dt_given = false;      // --dt on the command line (with --data: decimate to it)
  bool inputs_given = false;  // --inputs on the command line
  double holdout = 0.3;
  // installation: the sensor set it reads through, and their offsets
  std::string sensors = "typical", sensor_bias = "on";
  bool sensors_given = false;
};

IdentifyRecords engine_records(IdentifyArgs& a, ProgressBar& bar) {
  const EngineModel engine = load_engine(a.car);
  a.exp.experiment = parse_experiment(a.experiment);
  const ExperimentEntry& ex = experiment_entry(a.exp.experiment);
  if (!ex.rail_measured) {
    if (a.inputs_given && a.inputs != "u")
      throw InputError("--inputs " + a.inputs + ": the " + ex.name +
                       " experiment's inputs are the forces u alone "
                       "(the rail is " +
                       (ex.rail_moves ? "not measured" : "still") + ")");
    a.inputs = "u";
  }
  if (a.inputs != "u,xr" && a.inputs != "xr,u" && a.inputs != "u" && a.inputs != "xr")
    throw InputError("--inputs: use u,xr (forces and rail, default), u or xr");
  if (a.sensors_given && !ex.through_sensors)
    throw InputError("--sensors and --sensor-bias are for --experiment installation (the " + std::string(ex.name) +
                     " experiment records the signals of its own, documented in --noise-scale)");
  if (ex.through_sensors) {
    const SensorSet& set = sensor_set(a.sensors);
    a.exp.sensors.set = set.name;
    static_cast<SensorDensities&>(a.exp.sensors.noise) = set.density.scaled(a.exp.noise_scale);
    a.exp.sensors.noise.on = a.exp.noise_scale > 0;
    a.exp.sensors.noise.bias = a.sensor_bias == "on" ? set.bias : SensorBias{};
    a.exp.sensors.response = set.response;
  }
  a.exp.forces = a.inputs.find('u') != std::string::npos;
  a.exp.rail = a.inputs.find("xr") != std::string::npos;
  const uint64_t vseed = a.validation_seed ? a.validation_seed : a.rail.seed + 1;
  if (vseed == a.rail.seed) throw InputError("--validation-seed must differ from --seed");
  if (!(a.warmup_s >= 0 && a.warmup_s + 5 < a.validation_duration_s))
    throw InputError("--validation-duration must exceed --warmup by at least 5 s");

  std::printf(
      "elevsim identify: %s car, %s experiment%s, %s excitation %.0f N, %g s at dt %g s, inputs %s, sensor "
      "noise x%g\n",
      a.car.load.load.c_str(), ex.name,
      ex.through_sensors ? (" through the " + a.exp.sensors.set + " sensors").c_str() : "", a.exp.excite.c_str(),
      a.exp.amplitude_n, a.exp.duration_s, a.exp.dt, a.inputs.c_str(), a.exp.noise_scale);
  IdentifyRecords r;
  r.car = engine.parameters();
  r.car_mass_kg = engine.parameters().m_c;
  r.car_inertia_kgm2 = engine.parameters().I_c;
  const auto rail_train = build_rail(a.rail, engine, a.exp.duration_s);
  a.exp.seed = a.rail.seed;
  r.train = run_identification_experiment(engine, *rail_train, a.exp);
  bar.update(0.4);
  RailOptions vr = a.rail;
  vr.seed = vseed;
  ExperimentOptions ve = a.exp;
  ve.seed = vseed;
  ve.duration_s = a.validation_duration_s;
  const auto rail_valid = build_rail(vr, engine, ve.duration_s);
  r.valid = run_identification_experiment(engine, *rail_valid, ve);
  r.table1_from = std::lround(a.warmup_s / r.valid.dt);
  r.validation = {{"seed", vseed}, {"duration_s", a.validation_duration_s}, {"warmup_s", a.warmup_s}};
  r.describe = "the " + a.car.load.load + " car's validation run (experiment " + ex.name + ", rail " + a.rail.spec +
               ", seed " + std::to_string(vseed) +
               (ex.through_sensors ? ", sensors " + a.exp.sensors.set : std::string(", its own signals")) + ")";
  if (ex.through_sensors) {
    r.sensors = a.exp.sensors.set;
    r.validation["sensors"] = {{"set", r.sensors}, {"noise_scale", a.exp.noise_scale}, {"offsets", a.sensor_bias}};
  } else {
    r.validation["sensor_noise_rms"] = {{"x_c_m", kSensorNoiseRms[0] * a.exp.noise_scale},
                                        {"theta_rad", kSensorNoiseRms[1] * a.exp.noise_scale},
                                        {"a_com_m_s2", kSensorNoiseRms[2] * a.exp.noise_scale},
                                        {"theta_ddot_rad_s2", kSensorNoiseRms[3] * a.exp.noise_scale}};
  }
  return r;
}

std::vector<std::string> names_list(const std::string& s, const char* flag) {
  std::vector<std::string> v;
  size_t b = 0;
  while (b <= s.size()) {
    const size_t e = std::min(s.find(',', b), s.size());
    if (e == b) throw InputError(std::string(flag) + ": an empty column name in '" + s + "'");
    v.push_back(s.substr(b, e - b));
    b = e + 1;
  }
  return v;
}

// The record's sample time: its time column's (--time, else the first column),
// or --sample-time for a record without one. Never --dt.
struct TimeBase {
  double ts = 0;  // the record's sample time (s)
  int m = 1;      // block means of m samples give the identification sample time m ts
  std::string source;
};

TimeBase time_base(const IdentifyArgs& a, const Table& t) {
  TimeBase b;
  if (a.sample_time_s > 0) {
    if (!a.time_column.empty())
      throw InputError("--sample-time is for a record without a time column; --time names one (" + a.time_column +
                       "): give one or the other");
    b.ts = a.sample_time_s;
    b.source = "--sample-time";
  } else {
    const std::string tc = a.time_column.empty() ? t.names.at(0) : a.time_column;
    if (!t.has(tc)) throw InputError("--time: " + a.data + " has no column '" + tc + "'");
    b.ts = record_sample_time(t.column(tc), t.lines, a.data, tc);
    b.source = "time column '" + tc + "'";
  }
  if (!a.dt_given) return b;
  if (!(a.exp.dt > 0)) throw InputError("--dt must be positive (s)");
  b.m = whole_multiple(a.exp.dt, b.ts);
  char msg[400];
  if (a.exp.dt < b.ts * (1 - kWholeMultipleTolerance)) {
    std::snprintf(msg, sizeof msg,
                  "--dt %g s is shorter than the sample time of %s, %.9g s (%s): --dt decimates, "
                  "it does not set the sample time%s",
                  a.exp.dt, a.data.c_str(), b.ts, b.source.c_str(),
                  a.sample_time_s > 0 ? "" : " (a record without a time column takes --sample-time)");
    throw InputError(msg);
  }
  if (b.m == 0) {
    std::snprintf(msg, sizeof msg,
                  "--dt %g s is not a whole multiple of the sample time of %s, %.9g s (%s; "
                  "nearest: %.9g or %.9g s)",
                  a.exp.dt, a.data.c_str(), b.ts, b.source.c_str(), std::floor(a.exp.dt / b.ts) * b.ts,
                  std::ceil(a.exp.dt / b.ts) * b.ts);
    throw InputError(msg);
  }
  return b;
}

// a record's columns as identification can use them: finite values within
// 1e12 of the units recorded, and no output that is constant (nothing to fit)
void check_record_columns(const ExperimentData& d, const std::string& file) {
  auto check = [&](const Eigen::MatrixXd& M, const std::vector<std::string>& names, const char* flag, bool outputs) {
    for (long j = 0; j < M.cols(); ++j) {
      const auto c = M.col(j);
      if (!c.allFinite() || c.cwiseAbs().maxCoeff() > 1e12)
        throw InputError(std::string(flag) + ": column '" + names[j] + "' of " + file +
                         " holds values beyond 1e12 (in its own units): not a measurement");
      if (outputs && c.maxCoeff() == c.minCoeff())
        throw InputError(std::string(flag) + ": column '" + names[j] + "' of " + file +
                         " is constant: an output with nothing to fit");
    }
  };
  check(d.F, d.input_names, "--inputs", false);
  check(d.Y, d.output_names, "--outputs", true);
}

// a recorded CSV: the first part trains, the last `holdout` validates; the
// identified model runs free over the whole record and is scored on the holdout
IdentifyRecords data_records(const IdentifyArgs& a) {
  if (a.experiment != IdentifyArgs{}.experiment)
    throw InputError(
        "--experiment is for the engine experiment; a record's inputs and outputs are its columns "
        "(--inputs, --outputs)");
  if (!a.inputs_given || a.data_outputs.empty())
    throw InputError("--data needs --inputs COLS and --outputs COLS (comma-separated column names)");
  if (!(a.holdout > 0 && a.holdout < 1)) throw InputError("--holdout must be in (0, 1)");
  bool header = false;
  const Table t = read_csv(a.data, &header);
  if (!header) throw InputError(a.data + ": the first row must name the columns");
  const TimeBase tb = time_base(a, t);
  const double dt = tb.m * tb.ts;
  IdentifyRecords r;
  auto fill = [&](const std::vector<std::string>& cols, const char* flag, Eigen::MatrixXd& M,
                  std::vector<std::string>& names) {
    M.resize(t.rows(), cols.size());
    for (size_t j = 0; j < cols.size(); ++j) {
      if (!t.has(cols[j])) throw InputError(std::string(flag) + ": " + a.data + " has no column '" + cols[j] + "'");
      const auto& c = t.column(cols[j]);
      for (size_t k = 0; k < c.size(); ++k) M(k, j) = c[k];
      names.push_back(cols[j]);
    }
  };
  ExperimentData all;
  all.dt = dt;
  const std::vector<std::string> ins = names_list(a.inputs, "--inputs"), outs = names_list(a.data_outputs, "--outputs");
  for (const auto& o : outs)
    if (std::find(ins.begin(), ins.end(), o) != ins.end())
      throw InputError("--outputs: column '" + o + "' of " + a.data +
                       " is named in --inputs too: a column is one or the other");
  fill(ins, "--inputs", all.F, all.input_names);
  fill(outs, "--outputs", all.Y, all.output_names);
  check_record_columns(all, a.data);
  // as the engine's experiment reduces its record: inputs and outputs alike by block means
  all.F = block_means(all.F, tb.m);
  all.Y = block_means(all.Y, tb.m);
  all.output_units.assign(all.output_names.size(), "as recorded");
  const long n = all.F.rows(), split = std::lround(n * (1 - a.holdout));
  if (split < 200 || n - split < 100)
    throw InputError(a.data + ": " + std::to_string(n) + " samples" +
                     (tb.m > 1 ? " after decimation by " + std::to_string(tb.m) : std::string()) +
                     " are too few (at least 200 to train and 100 to validate with --holdout " +
                     std::to_string(a.holdout) + ")");
  r.train.dt = dt;
  r.train.F = all.F.topRows(split);
  r.train.Y = all.Y.topRows(split);
  r.train.input_names = all.input_names;
  r.train.output_names = all.output_names;
  r.train.output_units = all.output_units;
  r.valid = all;
  r.eval_from = r.table1_from = split;
  r.record_sample_time_s = tb.ts;
  r.decimation = tb.m;
  r.validation = {{"data", a.data},
                  {"holdout", a.holdout},
                  {"validation_from_s", split * dt},
                  {"samples_total", n},
                  {"record_samples", t.rows()},
                  {"record_sample_time_s", tb.ts},
                  {"record_sample_time_from", tb.source},
                  {"decimation", {{"factor", tb.m}, {"method", tb.m > 1 ? "block_mean" : "none"}}}};
  r.describe = "the last " + std::to_string(static_cast<int>(std::lround(100 * a.holdout))) + "% of " + a.data;
  std::printf("elevsim identify: %s, %zu samples at %g s (%s)", a.data.c_str(), t.rows(), tb.ts, tb.source.c_str());
  if (tb.m > 1) std::printf(", block means of %d: %ld samples at dt %g s", tb.m, n, dt);
  std::printf(", inputs %s, outputs %s, holdout %g\n", a.inputs.c_str(), a.data_outputs.c_str(), a.holdout);
  return r;
}

// fig4_acceleration.png: the car acceleration of the validation record and the
// identified model's free run, in time and frequency (the paper's Fig. 4)
void plot_fig4(const IdentifyStudy& st, const IdentifyRecords& rec, OutputFolder& out) {
  const ExperimentData& valid = rec.valid;
  const int ia = st.table1_column;
  const long first = rec.table1_from;
  const std::string& name = rec.train.output_names[ia];
  // the output's unit on both axes: "m/s^2", and its PSD's (m/s^2)^2/Hz; a
  // record's columns carry none ("as recorded")
  const std::string unit = ia < static_cast<int>(rec.train.output_units.size()) ? rec.train.output_units[ia] : "";
  const bool known = !unit.empty() && unit != "as recorded";
  const std::string y_label = known ? name + " (" + unit + ")" : name + " (as recorded)";
  const std::string psd_label =
      known ? "PSD of " + name + " ((" + unit + ")^2/Hz)" : "PSD of " + name + " (its unit^2/Hz, as recorded)";
  std::vector<double> t(valid.F.rows());
  for (size_t k = 0; k < t.size(); ++k) t[k] = k * valid.dt;
  const Spectrum sm = welch_psd(column_values(valid.Y, ia, first), 1 / valid.dt, st.welch);
  const Spectrum si = welch_psd(column_values(st.y_sub, ia, first), 1 / valid.dt, st.welch);
  const bool drawn = plot_png(
      {{name + " on " + rec.describe + ": measured and identified model, free run",
        "t (s)",
        y_label,
        false,
        false,
        std::make_pair(first * valid.dt, first * valid.dt + 5.0),
        {{"measured", t, column_values(valid.Y, ia)}, {"identified", t, column_values(st.y_sub, ia), "lines dt 2"}}},
       {"frequency domain (Welch PSD)",
        "f (Hz)",
        psd_label,
        false,
        true,
        std::make_pair(0.0, 40.0),
        {{"measured", sm.f_hz, sm.psd}, {"identified", si.f_hz, si.psd, "lines dt 2"}}}},
      out.staged("fig4_acceleration.png"));
  if (!drawn) std::cerr << "elevsim: gnuplot not found: PNG figure skipped\n";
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
  if (a.data.empty() && a.sample_time_s > 0) throw InputError("--sample-time is for a record (--data)");
  const IdentifyRecords rec = a.data.empty() ? engine_records(a, bar) : data_records(a);
  bar.update(0.7);
  IdentifySettings s;
  s.realisation.order = a.order;
  s.realisation.hankel_blocks = a.block_rows;
  s.p = a.p;
  s.recorded = !a.data.empty();
  s.experiment = a.exp.experiment;
  s.load = a.data.empty() ? a.car.load.load : "recorded: " + a.data;
  const IdentifyStudy st = identify_records(rec, s, [&](double f) { bar.update(f); });
  write_file_atomically(out.staged("identification.json"), identification_json(st, rec, s).dump(2) + "\n");
  write_file_atomically(out.staged("identified_model.json"), identified_model_file_json(st, rec, s).dump() + "\n");
  plot_fig4(st, rec, out);
  out.commit();
  print_study(st, rec);
  std::printf("wrote %s/{identification.json, identified_model.json, fig4_acceleration.png}\n", a.out.c_str());
  return 0;
}

// the engine's experiment: which, through which sensors, and its excitation
void add_experiment_options(CLI::App& sub, const std::shared_ptr<IdentifyArgs>& a) {
  sub.add_option(
         "--experiment", a->experiment,
         "the experiment: " + experiment_names() +
             ". exact: inputs u and "
             "the exact rail xr, outputs with x_c; parked: the car at a landing, inputs u, outputs theta, a_com, "
             "theta_ddot (what a car measures); moving: the same while the car travels, the rail unmeasured; "
             "installation: the parked car read only through --sensors, zeroed at rest (inputs the force sensors, "
             "outputs the accelerometers, the rate gyro, the gaps; theta and a_com derived from the model)")
      ->capture_default_str();
  sub.add_option("--sensors", a->sensors,
                 "installation: the sensor set it reads through: " + sensor_set_names() +
                     " (their noise times --noise-scale; docs/control.md \"Sensor sets\")")
      ->check(CLI::IsMember({"ideal", "typical", "low-cost"}))
      ->each([a](const std::string&) { a->sensors_given = true; })
      ->capture_default_str();
  sub.add_option("--sensor-bias", a->sensor_bias,
                 "installation: on adds the set's sensor offsets (drawn from the seed), which the experiment zeroes "
                 "at rest; off: none")
      ->check(CLI::IsMember({"on", "off"}))
      ->each([a](const std::string&) { a->sensors_given = true; })
      ->capture_default_str();
  sub.add_option("--excite", a->exp.excite,
                 "actuator excitation: prbs (+-amplitude, 20 ms holds) or multisine "
                 "(0.2-40 Hz)")
      ->check(CLI::IsMember({"prbs", "multisine"}))
      ->capture_default_str();
  sub.add_option("--amplitude", a->exp.amplitude_n, "excitation amplitude per actuator (N), inside the force limit")
      ->capture_default_str();
}

// --data: a recorded CSV instead of the engine, its columns and its validation part
void add_record_options(CLI::App& sub, IdentifyArgs& a) {
  sub.add_option("--data", a.data,
                 "identify from a recorded CSV instead of the engine (header row of column "
                 "names; time in the first column unless --time names it; --sample-time for a record "
                 "without one)");
  sub.add_option("--outputs", a.data_outputs, "with --data: the output columns, comma-separated");
  char uniform[160];
  std::snprintf(uniform, sizeof uniform,
                "with --data: the time column (s), strictly increasing, every step within "
                "%g%% of the first",
                100 * kUniformStepTolerance);
  sub.add_option("--time", a.time_column, uniform);
  sub.add_option("--sample-time", a.sample_time_s,
                 "with --data: the sample time (s) of a record without a time "
                 "column (every column is then data)")
      ->check(positive("s"));
  sub.add_option("--holdout", a.holdout, "with --data: the last fraction of the record kept for validation")
      ->capture_default_str();
}

}  // namespace

Command add_identify_command(CLI::App& app) {
  auto a = std::make_shared<IdentifyArgs>();
  CLI::App* sub =
      app.add_subcommand("identify",
                         "identify the Hankel-Toeplitz model of the car from an excitation experiment on the engine "
                         "model (guide-shoe actuators + rail), validated by a free run on a fresh experiment");
  add_car_options(*sub, a->car);
  add_rail_options(*sub, a->rail);
  add_experiment_options(*sub, a);
  sub->add_option("--duration", a->exp.duration_s, "identification experiment length (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--dt", a->exp.dt,
                  "identification sample time (s), a multiple of 0.001; with --data: a whole "
                  "multiple of the record's sample time, reached by block means (default there: "
                  "the record's own)")
      ->each([a](const std::string&) { a->dt_given = true; })
      ->capture_default_str();
  sub->add_option("--p", a->p,
                  "horizon p of the Hankel-Toeplitz model (samples), or auto (best validation fit "
                  "of the Eq. 15 baseline)")
      ->capture_default_str();
  sub->add_option("--order", a->order, "model order n (0: from the singular values)")
      ->check(whole_within(0, 200))
      ->capture_default_str();
  sub->add_flag("--gap-outputs", a->exp.gap_outputs,
                "also identify the roller gaps gap1..gap4 (m) as outputs, as im-smc's own identification does; "
                "--adapt on needs them (and order 12)");
  sub->add_option("--block-rows", a->block_rows, "block rows of the subspace Hankel matrices")->capture_default_str();
  sub->add_option("--inputs", a->inputs,
                  "model inputs: u,xr (actuator forces N and rail displacements m), u, or xr; "
                  "with --data: the input columns, comma-separated")
      ->each([a](const std::string&) { a->inputs_given = true; })
      ->capture_default_str();
  add_record_options(*sub, *a);
  sub->add_option("--noise-scale", a->exp.noise_scale,
                  "sensor noise, times the documented RMS (x_c 1e-6 m, "
                  "theta 1e-6 rad, a_com 3e-3 m/s^2, theta_ddot 3e-3 rad/s^2); installation: times the "
                  "--sensors set's densities")
      ->check(non_negative(""))
      ->capture_default_str();
  sub->add_option("--validation-seed", a->validation_seed, "seed of the validation run (default --seed + 1)");
  sub->add_option("--validation-duration", a->validation_duration_s, "validation run length (s)")
      ->capture_default_str();
  sub->add_option("--warmup", a->warmup_s, "start of the validation run left out of Table 1 (s)")
      ->capture_default_str();
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--overwrite", a->overwrite, "replace the output if it exists (only a results folder of elevsim)");
  return {sub, [a] { return run(*a); }};
}

}  // namespace elevsim
