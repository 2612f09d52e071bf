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
#include "cases/controller_files.h"
#include "common/input_error.h"
#include "controllers/actuator_model_completion.h"
#include "controllers/lifted_identification.h"
#include "controllers/modal_analysis.h"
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
};

// the training and validation records, and where validation starts in `valid`
struct Records {
  ExperimentData train, valid;
  long eval_from = 0;    // first validation row that counts for the fit
  long table1_from = 0;  // first validation row of Table 1
  nlohmann::json validation;
  std::string describe;
  double car_mass_kg = 0, car_inertia_kgm2 = 0;  // the engine car's (0 for recorded data)
  std::optional<CarParameters> car;              // the engine car's (the analytic structure for parked and moving)
  double record_sample_time_s = 0.001;           // the samples each identification sample averages (s)
  int decimation = 1;                            // how many of them (1: point samples of a record)
};

nlohmann::json fits(const Eigen::VectorXd& f, const std::vector<std::string>& names) {
  nlohmann::json j;
  for (size_t i = 0; i < names.size(); ++i) j[names[i]] = f(i);
  return j;
}

std::vector<double> col(const Eigen::MatrixXd& M, int c, long from = 0) {
  std::vector<double> v(M.rows() - from);
  for (long k = from; k < M.rows(); ++k) v[k - from] = M(k, c);
  return v;
}

Records engine_records(IdentifyArgs& a, ProgressBar& bar) {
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
  a.exp.forces = a.inputs.find('u') != std::string::npos;
  a.exp.rail = a.inputs.find("xr") != std::string::npos;
  const uint64_t vseed = a.validation_seed ? a.validation_seed : a.rail.seed + 1;
  if (vseed == a.rail.seed) throw InputError("--validation-seed must differ from --seed");
  if (!(a.warmup_s >= 0 && a.warmup_s + 5 < a.validation_duration_s))
    throw InputError("--validation-duration must exceed --warmup by at least 5 s");

  std::printf(
      "elevsim identify: %s car, %s experiment, %s excitation %.0f N, %g s at dt %g s, inputs %s, sensor "
      "noise x%g\n",
      a.car.load.load.c_str(), ex.name, a.exp.excite.c_str(), a.exp.amplitude_n, a.exp.duration_s, a.exp.dt,
      a.inputs.c_str(), a.exp.noise_scale);
  Records r;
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
  r.describe = "the validation run (seed " + std::to_string(vseed) + ")";
  r.validation["sensor_noise_rms"] = {{"x_c_m", kSensorNoiseRms[0] * a.exp.noise_scale},
                                      {"theta_rad", kSensorNoiseRms[1] * a.exp.noise_scale},
                                      {"a_com_m_s2", kSensorNoiseRms[2] * a.exp.noise_scale},
                                      {"theta_ddot_rad_s2", kSensorNoiseRms[3] * a.exp.noise_scale}};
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
Records data_records(const IdentifyArgs& a) {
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
  Records r;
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
  // as the engine's experiment reduces its record: the outputs' block means, the
  // inputs' too or (--input-means interval) their means over each sample interval
  all.F = a.exp.input_means == ExperimentOptions::InputMeans::Interval ? interval_means(all.F, tb.m)
                                                                       : block_means(all.F, tb.m);
  all.Y = block_means(all.Y, tb.m).topRows(all.F.rows());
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

Eigen::MatrixXd from_row(const Eigen::MatrixXd& M, long k) { return M.bottomRows(M.rows() - k); }

int run(IdentifyArgs a) {
  OutputFolder out(a.out, a.overwrite);
  ProgressBar bar("identification");
  if (a.data.empty() && a.sample_time_s > 0) throw InputError("--sample-time is for a record (--data)");
  const Records rec = a.data.empty() ? engine_records(a, bar) : data_records(a);
  const ExperimentData& train = rec.train;
  const ExperimentData& valid = rec.valid;
  bar.update(0.7);

  // anti-bias estimator: PO-MOESP + output-error refit
  RealisationOptions ro;
  ro.order = a.order;
  ro.hankel_blocks = a.block_rows;
  Realisation real;
  try {
    real = identify_realisation(train.F, train.Y, train.dt, train.input_names, ro);
  } catch (const IdentificationError& e) {
    throw InputError(e.what());
  }
  const int n = real.model.A.rows(), ny = train.Y.cols();
  const int p_min = (n + ny - 1) / ny;

  // the paper's Eq. (15) at p (auto: best validation fit of the baseline)
  auto baseline = [&](int p) {
    try {
      return identify_lifted_ls(train.F, train.Y, train.input_names, {p, 0.0});
    } catch (const IdentificationError& e) {
      throw InputError(e.what());
    }
  };
  int p = 0;
  if (a.p == "auto") {
    double best = -1e300;
    for (int q = p_min; q <= std::max(p_min, 10); ++q) {
      const Eigen::VectorXd f =
          fit_percent(from_row(valid.Y, rec.eval_from), from_row(baseline(q).simulate(valid.F), rec.eval_from));
      const double score = f.allFinite() ? f.mean() : -1e300;
      if (score > best) {
        best = score;
        p = q;
      }
    }
  } else {
    try {
      p = std::stoi(a.p);
    } catch (...) {
      throw InputError("--p: an integer or auto");
    }
    if (p < p_min)
      throw InputError("--p must be at least " + std::to_string(p_min) + " (p * outputs >= model order " +
                       std::to_string(n) + ")");
  }
  const HankelToeplitzModel ls = baseline(p);
  const HankelToeplitzModel lifted = HankelToeplitzModel::from_state_space(real.model, p);
  bar.update(0.9);

  const Eigen::MatrixXd y_sub = lifted.simulate(valid.F), y_ls = ls.simulate(valid.F);
  const Eigen::VectorXd fit_sub = fit_percent(from_row(valid.Y, rec.eval_from), from_row(y_sub, rec.eval_from));
  const Eigen::VectorXd fit_ls = fit_percent(from_row(valid.Y, rec.eval_from), from_row(y_ls, rec.eval_from));

  // parked, moving: the model IM-SMC takes (x_c and the rail's columns added), checked on what the
  // simulation knows and the car does not (the true rail and x_c of the validation run)
  std::optional<CompletedModel> completed;
  Eigen::VectorXd fit_completed;
  const ExperimentEntry& ex = experiment_entry(a.data.empty() ? a.exp.experiment : Experiment::Exact);
  if (!ex.rail_measured) {
    try {
      completed = complete_for_im_smc(real.model, train.output_names, *rec.car);
    } catch (const std::exception& e) {
      throw InputError(std::string("--experiment ") + ex.name +
                       ": the identified model cannot be completed for "
                       "im-smc: " +
                       e.what());
    }
    Eigen::MatrixXd Fc(valid.F.rows(), 8), Yc(valid.Y.rows(), ny + 1);
    Fc << valid.F, valid.rail_unmeasured;
    Yc << valid.x_c_unmeasured, valid.Y;
    fit_completed = fit_percent(from_row(Yc, rec.eval_from), from_row(completed->model.simulate(Fc), rec.eval_from));
  }

  // Table 1 of the paper: indicators of the car acceleration, measured and identified
  int ia = 0;  // the car acceleration: a_com when there is one, else the first output
  for (size_t o = 0; o < train.output_names.size(); ++o)
    if (train.output_names[o] == "a_com") ia = static_cast<int>(o);
  const long first = rec.table1_from;
  WelchOptions wo;
  wo.segment = static_cast<int>(std::lround(4.096 / valid.dt));  // the 4.096 s segments of elevsim run
  const Indicator measured = compute_indicator(col(valid.Y, ia, first), 1 / valid.dt, wo);
  const Indicator identified = compute_indicator(col(y_sub, ia, first), 1 / valid.dt, wo);
  bar.update(1.0);

  nlohmann::json j;
  j["experiment"] = {{"name", ex.name},
                     {"description", a.data.empty() ? ex.help : "a record (--data)"},
                     {"inputs", train.input_names},
                     {"input_means", input_means_name(a.exp.input_means)},
                     {"outputs", train.output_names},
                     {"rail", !a.data.empty()    ? "as recorded"
                              : ex.rail_measured ? "measured input"
                              : ex.rail_moves    ? "unmeasured input"
                                                 : "still"}};
  j["p"] = p;
  j["inputs"] = train.input_names;
  j["outputs"] = train.output_names;
  j["output_units"] = train.output_units;
  j["samples"] = train.F.rows();
  j["dt_s"] = train.dt;
  j["model_order"] = n;
  j["singular_values"] = std::vector<double>(
      real.singular_values.data(), real.singular_values.data() + std::min<long>(20, real.singular_values.size()));
  j["reflected_poles"] = real.reflected_poles;
  const std::vector<Mode> modes = discrete_modes(real.model.A, train.dt);
  for (const Mode& m : modes) j["modes"].push_back({{"frequency_hz", m.frequency_hz}, {"zeta", m.zeta}});
  j["fit_percent"] = fits(fit_sub, train.output_names);
  j["fit_percent_eq15_baseline"] = fits(fit_ls, train.output_names);
  j["eq15_free_run_spectral_radius"] = ls.free_run_radius();
  j["method"] =
      "PO-MOESP subspace (A, C) + output-error least squares (B, D, x0), lifted to the Hankel-Toeplitz "
      "model at p; baseline: Eq. (15) least squares of the lifted model";
  j["validation"] = rec.validation;
  j["table1_column"] = train.output_names[ia];
  j["table1"] = {{"measured", to_json(measured)}, {"identified", to_json(identified)}};
  if (completed)
    j["completed_for_im_smc"] = {
        {"outputs", completed->outputs},
        {"inputs", {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"}},
        {"x_c", "the analytic model's x_c row mapped by T (C_x T = e_xc, least squares)"},
        {"rail_columns",
         "the analytic model's rail path mapped by the T that takes its actuator path onto the "
         "identified one (B_r = T Ba_r)"},
        {"rail_map_residual", completed->rail_map_residual},
        {"x_c_direct_residual", completed->x_c_direct_residual},
        {"fit_percent_with_true_rail", fits(fit_completed, completed->outputs)}};

  nlohmann::json model;
  model["format"] = "elevsim-identified-model-1";
  model["dt_s"] = train.dt;
  model["p"] = p;
  // parked, moving: state_space is the completed model (what --identified gives im-smc); the identified
  // actuator path alone is identified_state_space
  const DiscreteStateSpace& written = completed ? completed->model : real.model;
  model["experiment"] = ex.name;
  model["inputs"] = completed ? j["completed_for_im_smc"]["inputs"] : nlohmann::json(train.input_names);
  model["outputs"] = completed ? completed->outputs : train.output_names;
  model["load"] = a.data.empty() ? a.car.load.load : "recorded: " + a.data;
  // the engine experiment averages 1 ms samples over each dt, a record decimated by --dt its own samples; a
  // record at its own sample time is taken as point samples
  const bool block_mean = a.data.empty() || rec.decimation > 1;
  model["output_sampling"] = block_mean ? "block_mean" : "point";
  if (block_mean) model["block_mean_subsample_s"] = rec.record_sample_time_s;
  if (a.data.empty()) {
    model["car_mass_kg"] = rec.car_mass_kg;  // the car the model describes (for --adapt)
    model["car_inertia_kgm2"] = rec.car_inertia_kgm2;
  }
  model["state_space"] = {{"A", matrix_json(written.A)},
                          {"B", matrix_json(written.B)},
                          {"C", matrix_json(written.C)},
                          {"D", matrix_json(written.D)}};
  if (completed)
    model["identified_state_space"] = {{"inputs", train.input_names},    {"outputs", train.output_names},
                                       {"A", matrix_json(real.model.A)}, {"B", matrix_json(real.model.B)},
                                       {"C", matrix_json(real.model.C)}, {"D", matrix_json(real.model.D)}};
  const HankelToeplitzModel written_lifted = completed ? HankelToeplitzModel::from_state_space(written, p) : lifted;
  model["hankel_toeplitz"] = {{"Theta", matrix_json(written_lifted.Theta())},
                              {"Xi", matrix_json(written_lifted.Xi())},
                              {"Dp", matrix_json(written_lifted.Dp())}};

  write_file_atomically(out.staged("identification.json"), j.dump(2) + "\n");
  write_file_atomically(out.staged("identified_model.json"), model.dump() + "\n");
  std::vector<double> t(valid.F.rows());
  for (size_t k = 0; k < t.size(); ++k) t[k] = k * valid.dt;
  const Spectrum sm = welch_psd(col(valid.Y, ia, first), 1 / valid.dt, wo);
  const Spectrum si = welch_psd(col(y_sub, ia, first), 1 / valid.dt, wo);
  const bool drawn =
      plot_png({{train.output_names[ia] + " on " + rec.describe + ": measured and identified model, free run",
                 "t (s)",
                 train.output_names[ia],
                 false,
                 false,
                 std::make_pair(first * valid.dt, first * valid.dt + 5.0),
                 {{"measured", t, col(valid.Y, ia)}, {"identified", t, col(y_sub, ia), "lines dt 2"}}},
                {"frequency domain (Welch PSD)",
                 "f (Hz)",
                 "PSD of " + train.output_names[ia] + " (unit^2/Hz)",
                 false,
                 true,
                 std::make_pair(0.0, 40.0),
                 {{"measured", sm.f_hz, sm.psd}, {"identified", si.f_hz, si.psd, "lines dt 2"}}}},
               out.staged("fig4_acceleration.png"));
  if (!drawn) std::cerr << "elevsim: gnuplot not found: PNG figure skipped\n";
  out.commit();

  std::printf("  model order %d (singular values %.3g %.3g ... %.3g | %.3g), p = %d\n", n, real.singular_values(0),
              real.singular_values(1), real.singular_values(n - 1), real.singular_values(n), p);
  std::printf("  modes (Hz, damping):");
  for (const Mode& m : modes) std::printf(" %.4g (%.3g)", m.frequency_hz, m.zeta);
  std::printf("\n");
  std::printf("  free-run fit on %s, %%:\n  %-12s %12s %14s\n", rec.describe.c_str(), "output", "identified",
              "Eq.15 baseline");
  for (int o = 0; o < ny; ++o)
    std::printf("  %-12s %12.2f %14.2f\n", train.output_names[o].c_str(), fit_sub(o), fit_ls(o));
  if (completed) {
    std::printf(
        "  completed for im-smc (x_c and the rail columns from the analytic structure; T's residual %.3g), "
        "fit with the true rail and x_c, %%:",
        completed->rail_map_residual);
    for (size_t o = 0; o < completed->outputs.size(); ++o)
      std::printf(" %s %.2f", completed->outputs[o].c_str(), fit_completed(o));
    std::printf("\n");
  }
  std::printf("  Table 1, %s (FP per Hz):\n  %-14s %10s %10s %12s %10s %14s\n", train.output_names[ia].c_str(), "",
              "Max", "Rms", "FB (Hz)", "FP", "FP at (Hz)");
  for (const auto& [name, ind] : {std::pair{"measured", measured}, std::pair{"identified", identified}})
    std::printf("  %-14s %10.4g %10.4g %5.2f-%5.2f %10.4g %14.2f\n", name, ind.max, ind.rms, ind.band_lo_hz,
                ind.band_hi_hz, ind.fp, ind.fp_hz);
  std::printf("wrote %s/{identification.json, identified_model.json, fig4_acceleration.png}\n", a.out.c_str());
  return 0;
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
  sub->add_option(
         "--experiment", a->experiment,
         "the experiment: " + experiment_names() +
             ". exact: inputs u and "
             "the exact rail xr, outputs with x_c; parked: the car at a landing, inputs u, outputs theta, a_com, "
             "theta_ddot (what a car measures); moving: the same while the car travels, the rail unmeasured")
      ->capture_default_str();
  sub->add_option("--excite", a->exp.excite,
                  "actuator excitation: prbs (+-amplitude, 20 ms holds) or multisine "
                  "(0.2-40 Hz)")
      ->check(CLI::IsMember({"prbs", "multisine"}))
      ->capture_default_str();
  sub->add_option("--amplitude", a->exp.amplitude_n, "excitation amplitude per actuator (N), inside the force limit")
      ->capture_default_str();
  sub->add_option("--duration", a->exp.duration_s, "identification experiment length (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--dt", a->exp.dt,
                  "identification sample time (s), a multiple of 0.001; with --data: a whole "
                  "multiple of the record's sample time, reached by block means (default there: "
                  "the record's own)")
      ->each([a](const std::string&) { a->dt_given = true; })
      ->capture_default_str();
  sub->add_option_function<std::string>(
         "--input-means", [a](const std::string& v) { a->exp.input_means = parse_input_means(v); },
         "each sample's input: block (the mean of its record samples, as the outputs; the default) or interval "
         "(the input's mean over the sample interval, what the model's hold assumes of a force or rail that is "
         "not held: its force and rail columns come closer to the car, docs/identification.md)")
      ->check(CLI::IsMember({"block", "interval"}))
      ->default_str("block");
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
  sub->add_option("--data", a->data,
                  "identify from a recorded CSV instead of the engine (header row of column "
                  "names; time in the first column unless --time names it; --sample-time for a record "
                  "without one)");
  sub->add_option("--outputs", a->data_outputs, "with --data: the output columns, comma-separated");
  char uniform[160];
  std::snprintf(uniform, sizeof uniform,
                "with --data: the time column (s), strictly increasing, every step within "
                "%g%% of the first",
                100 * kUniformStepTolerance);
  sub->add_option("--time", a->time_column, uniform);
  sub->add_option("--sample-time", a->sample_time_s,
                  "with --data: the sample time (s) of a record without a time "
                  "column (every column is then data)")
      ->check(positive("s"));
  sub->add_option("--holdout", a->holdout, "with --data: the last fraction of the record kept for validation")
      ->capture_default_str();
  sub->add_option("--noise-scale", a->exp.noise_scale,
                  "sensor noise, times the documented RMS (x_c 1e-6 m, "
                  "theta 1e-6 rad, a_com 3e-3 m/s^2, theta_ddot 3e-3 rad/s^2)")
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
