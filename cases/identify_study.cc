#include "cases/identify_study.h"

#include <algorithm>
#include <cmath>

#include "cases/car_identification.h"
#include "cases/controller_files.h"
#include "common/input_error.h"
#include "controllers/estimators/load_correction.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

namespace {

nlohmann::json fits(const Eigen::VectorXd& f, const std::vector<std::string>& names) {
  nlohmann::json j;
  for (size_t i = 0; i < names.size(); ++i) j[names[i]] = f(i);
  return j;
}

Eigen::MatrixXd from_row(const Eigen::MatrixXd& M, long k) { return M.bottomRows(M.rows() - k); }

// the experiment's model could not be given the car's outputs or be completed for im-smc
InputError not_completed(const ExperimentEntry& ex, const char* why) {
  return InputError(std::string("--experiment ") + ex.name +
                    ": the identified model cannot be completed for im-smc: " + why);
}

// the anti-bias estimator: PO-MOESP + output-error refit, and for an
// installation the car's outputs from the sensors (cases/car_identification.h,
// as the preparation)
CarModel subspace_model(const ExperimentData& train, const RealisationOptions& o, const ExperimentEntry& ex) {
  CarModelOptions mo;
  mo.realisation = o;
  mo.from_sensors = ex.through_sensors;
  try {
    return identify_car_model(train, mo);
  } catch (const IdentificationError& e) {
    throw InputError(e.what());
  } catch (const CarOutputsError& e) {
    throw not_completed(ex, e.what());
  }
}

// the paper's Eq. (15) at p
HankelToeplitzModel eq15_model(const ExperimentData& train, int p) {
  try {
    return identify_lifted_ls(train.F, train.Y, train.input_names, {p, 0.0});
  } catch (const IdentificationError& e) {
    throw InputError(e.what());
  }
}

// p: the given one (at least p_min), or auto: the baseline's best mean validation fit over p_min..10
int lifting_depth(const IdentifyRecords& rec, const std::string& given, int n) {
  const int ny = static_cast<int>(rec.train.Y.cols()), p_min = (n + ny - 1) / ny;
  if (given == "auto") {
    int p = 0;
    double best = -1e300;
    for (int q = p_min; q <= std::max(p_min, 10); ++q) {
      const Eigen::VectorXd f = fit_percent(from_row(rec.valid.Y, rec.eval_from),
                                            from_row(eq15_model(rec.train, q).simulate(rec.valid.F), rec.eval_from));
      const double score = f.allFinite() ? f.mean() : -1e300;
      if (score > best) {
        best = score;
        p = q;
      }
    }
    return p;
  }
  int p = 0;
  try {
    p = std::stoi(given);
  } catch (...) {
    throw InputError("--p: an integer or auto");
  }
  if (p < p_min)
    throw InputError("--p must be at least " + std::to_string(p_min) + " (p * outputs >= model order " +
                     std::to_string(n) + ")");
  return p;
}

// parked, moving: the model IM-SMC takes (x_c and the rail's columns added), checked on what the
// simulation knows and the car does not (the true rail and x_c of the validation run)
void complete(const IdentifyRecords& rec, const ExperimentEntry& ex, const CarModel& cm, IdentifyStudy& st) {
  const std::vector<std::string>& names = cm.outputs;
  st.tilt_direct_residual = cm.tilt_direct_residual;
  try {
    ModelCompletionOptions co;
    co.block_mean_subsample_s = rec.record_sample_time_s;  // the engine's experiment: block means of its record
    st.completed = complete_for_im_smc(cm.model, names, *rec.car, co);
  } catch (const std::exception& e) {
    throw not_completed(ex, e.what());
  }
  const auto& valid = rec.valid;
  Eigen::MatrixXd Fc(valid.F.rows(), 8), Yc(valid.Y.rows(), static_cast<Eigen::Index>(names.size()) + 1);
  Fc << valid.F, valid.rail_unmeasured;
  Yc.col(0) = valid.x_c_unmeasured;
  // each output of the completed model from the record, or (theta, a_com of the
  // installation) from what the simulation knows and the car does not
  for (size_t o = 0; o < names.size(); ++o) {
    const auto col = static_cast<Eigen::Index>(o) + 1;
    const int recorded = name_index(valid.output_names, names[o]);
    if (recorded >= 0)
      Yc.col(col) = valid.Y.col(recorded);
    else
      Yc.col(col) = valid.car_unmeasured.col(names[o] == "theta" ? 0 : 1);
  }
  st.fit_completed =
      fit_percent(from_row(Yc, rec.eval_from), from_row(st.completed->model.simulate(Fc), rec.eval_from));
}

const ExperimentEntry& entry_of(const IdentifySettings& s) {
  return experiment_entry(s.recorded ? Experiment::Exact : s.experiment);
}

}  // namespace

std::vector<double> column_values(const Eigen::MatrixXd& M, int c, long from) {
  std::vector<double> v(M.rows() - from);
  for (long k = from; k < M.rows(); ++k) v[k - from] = M(k, c);
  return v;
}

IdentifyStudy identify_records(const IdentifyRecords& rec, const IdentifySettings& s,
                               const std::function<void(double)>& progress) {
  const ExperimentData& train = rec.train;
  const ExperimentData& valid = rec.valid;
  IdentifyStudy st;
  const ExperimentEntry& ex = entry_of(s);
  const CarModel cm = subspace_model(train, s.realisation, ex);
  st.real = cm.real;
  st.modes = discrete_modes(st.real.model.A, train.dt);
  st.p = lifting_depth(rec, s.p, static_cast<int>(st.real.model.A.rows()));
  st.ls = eq15_model(train, st.p);
  st.lifted = HankelToeplitzModel::from_state_space(st.real.model, st.p);
  if (progress) progress(0.9);

  st.y_sub = st.lifted.simulate(valid.F);
  st.fit_sub = fit_percent(from_row(valid.Y, rec.eval_from), from_row(st.y_sub, rec.eval_from));
  st.fit_ls = fit_percent(from_row(valid.Y, rec.eval_from), from_row(st.ls.simulate(valid.F), rec.eval_from));
  if (!ex.rail_measured) complete(rec, ex, cm, st);

  // Table 1 of the paper: indicators of the car acceleration, measured and identified
  for (size_t o = 0; o < train.output_names.size(); ++o)
    if (train.output_names[o] == "a_com") st.table1_column = static_cast<int>(o);
  const long first = rec.table1_from;
  st.welch.segment = static_cast<int>(std::lround(4.096 / valid.dt));  // the 4.096 s segments of elevsim run
  st.measured = compute_indicator(column_values(valid.Y, st.table1_column, first), 1 / valid.dt, st.welch);
  st.identified = compute_indicator(column_values(st.y_sub, st.table1_column, first), 1 / valid.dt, st.welch);
  if (progress) progress(1.0);
  return st;
}

nlohmann::json identification_json(const IdentifyStudy& st, const IdentifyRecords& rec, const IdentifySettings& s) {
  const ExperimentData& train = rec.train;
  const ExperimentEntry& ex = entry_of(s);
  nlohmann::json j;
  j["experiment"] = {{"name", ex.name},
                     {"description", s.recorded ? "a record (--data)" : ex.help},
                     {"inputs", train.input_names},
                     {"outputs", train.output_names},
                     {"rail", s.recorded         ? "as recorded"
                              : ex.rail_measured ? "measured input"
                              : ex.rail_moves    ? "unmeasured input"
                                                 : "still"}};
  j["p"] = st.p;
  j["inputs"] = train.input_names;
  j["outputs"] = train.output_names;
  j["output_units"] = train.output_units;
  j["samples"] = train.F.rows();
  j["dt_s"] = train.dt;
  j["model_order"] = st.real.model.A.rows();
  const Eigen::VectorXd& sv = st.real.singular_values;
  j["singular_values"] = std::vector<double>(sv.data(), sv.data() + std::min<long>(20, sv.size()));
  j["reflected_poles"] = st.real.reflected_poles;
  for (const Mode& m : st.modes) j["modes"].push_back({{"frequency_hz", m.frequency_hz}, {"zeta", m.zeta}});
  j["fit_percent"] = fits(st.fit_sub, train.output_names);
  j["fit_percent_eq15_baseline"] = fits(st.fit_ls, train.output_names);
  j["eq15_free_run_spectral_radius"] = st.ls.free_run_radius();
  j["method"] =
      "PO-MOESP subspace (A, C) + output-error least squares (B, D, x0), lifted to the Hankel-Toeplitz "
      "model at p; baseline: Eq. (15) least squares of the lifted model";
  j["validation"] = rec.validation;
  j["table1_column"] = train.output_names[st.table1_column];
  j["table1"] = {{"measured", to_json(st.measured)}, {"identified", to_json(st.identified)}};
  if (st.completed)
    j["completed_for_im_smc"] = {
        {"outputs", st.completed->outputs},
        {"inputs", {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"}},
        {"x_c", "the analytic model's x_c row mapped by T (C_x T = e_xc, least squares)"},
        {"rail_columns",
         "the analytic model's rail path mapped by the T that takes its actuator path onto the "
         "identified one (B_r = T Ba_r)"},
        {"rail_map_residual", st.completed->rail_map_residual},
        {"x_c_direct_residual", st.completed->x_c_direct_residual},
        {"fit_percent_with_true_rail", fits(st.fit_completed, st.completed->outputs)}};
  if (st.completed && ex.through_sensors) {
    j["completed_for_im_smc"]["derived_outputs"] = {"theta", "a_com"};
    j["completed_for_im_smc"]["tilt_direct_residual"] = st.tilt_direct_residual;
    j["experiment"]["sensors"] = rec.sensors;
  }
  return j;
}

nlohmann::json identified_model_file_json(const IdentifyStudy& st, const IdentifyRecords& rec,
                                          const IdentifySettings& s) {
  const ExperimentData& train = rec.train;
  nlohmann::json model;
  model["format"] = "elevsim-identified-model-1";
  model["dt_s"] = train.dt;
  model["p"] = st.p;
  // parked, moving: state_space is the completed model (what --identified gives im-smc); the identified
  // actuator path alone is identified_state_space
  const DiscreteStateSpace& written = st.completed ? st.completed->model : st.real.model;
  model["experiment"] = entry_of(s).name;
  if (!rec.sensors.empty()) model["sensors"] = rec.sensors;  // installation: what it read through
  model["inputs"] = st.completed ? nlohmann::json({"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"})
                                 : nlohmann::json(train.input_names);
  model["outputs"] = st.completed ? st.completed->outputs : train.output_names;
  model["load"] = s.load;
  // the engine experiment averages 1 ms samples over each dt, a record decimated by --dt its own samples; a
  // record at its own sample time is taken as point samples
  const bool block_mean = !s.recorded || rec.decimation > 1;
  model["output_sampling"] = block_mean ? "block_mean" : "point";
  if (block_mean) model["block_mean_subsample_s"] = rec.record_sample_time_s;
  if (!s.recorded) {
    model["car_mass_kg"] = rec.car_mass_kg;  // the car the model describes (for --adapt)
    model["car_inertia_kgm2"] = rec.car_inertia_kgm2;
  }
  model["state_space"] = {{"A", matrix_json(written.A)},
                          {"B", matrix_json(written.B)},
                          {"C", matrix_json(written.C)},
                          {"D", matrix_json(written.D)}};
  const DiscreteStateSpace& id = st.real.model;
  if (st.completed)
    model["identified_state_space"] = {{"inputs", train.input_names}, {"outputs", train.output_names},
                                       {"A", matrix_json(id.A)},      {"B", matrix_json(id.B)},
                                       {"C", matrix_json(id.C)},      {"D", matrix_json(id.D)}};
  const HankelToeplitzModel written_lifted =
      st.completed ? HankelToeplitzModel::from_state_space(written, st.p) : st.lifted;
  model["hankel_toeplitz"] = {{"Theta", matrix_json(written_lifted.Theta())},
                              {"Xi", matrix_json(written_lifted.Xi())},
                              {"Dp", matrix_json(written_lifted.Dp())}};
  return model;
}

}  // namespace elevsim
