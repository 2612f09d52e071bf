#include "apps/controller_preparation.h"

#include <cstdio>
#include <fstream>

#include "analysis/input_error.h"
#include "apps/progress_bar.h"
#include "controllers/actuator_model_completion.h"
#include "controllers/control_design_model.h"
#include "controllers/lifted_identification.h"
#include "controllers/lifted_realisation.h"
#include "plugin/engine_simulation.h"
#include "plugin/identification_experiment.h"

namespace elevsim {

namespace {

const char* const kPerfKeys[kPerformance] = {"acceleration", "velocity", "displacement",
                                             "angular_acceleration", "angular_velocity", "angle"};

nlohmann::json read_json(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, out_of_range (a number beyond double)
    throw InputError(file + ": not JSON (" + e.what() + ")");
  }
}

Eigen::MatrixXd matrix_from(const nlohmann::json& j, const std::string& file, const std::string& key) {
  if (!j.contains(key) || !j[key].is_array() || j[key].empty() || !j[key][0].is_array())
    throw InputError(file + ": state_space." + key + " must be a non-empty array of rows");
  const auto& rows = j[key];
  Eigen::MatrixXd M(rows.size(), rows[0].size());
  for (size_t r = 0; r < rows.size(); ++r) {
    if (!rows[r].is_array() || rows[r].size() != rows[0].size())
      throw InputError(file + ": state_space." + key + " row " + std::to_string(r) + " has the wrong length");
    for (size_t c = 0; c < rows[r].size(); ++c) {
      if (!rows[r][c].is_number()) throw InputError(file + ": state_space." + key + " holds a non-number");
      M(r, c) = rows[r][c].get<double>();
    }
  }
  return M;
}

Eigen::MatrixXd training_rail(const RailOptions& rail, const EngineModel& engine, double duration_s, double dt) {
  const auto r = build_rail(rail, engine, duration_s);
  const long n = std::lround(duration_s / dt);
  Eigen::MatrixXd R(n, 8);
  RailSample s;
  for (long k = 0; k < n; ++k) {
    r->at(k * dt, s);
    for (int i = 0; i < 4; ++i) {
      R(k, i) = s.x[i];
      R(k, 4 + i) = s.v[i];
    }
  }
  return R;
}

}  // namespace

ControllerSetup& load_identified_model(const std::string& file, ControllerSetup& setup) {
  try {
    return load_identified_model_json(read_json(file), file, setup);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": a key of the wrong type (" + std::string(e.what()) + ")");
  }
}

ControllerSetup& load_identified_model_json(const nlohmann::json& j, const std::string& file, ControllerSetup& setup) {
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "elevsim-identified-model-1")
    throw InputError(file + ": not an identified model (\"format\" must be \"elevsim-identified-model-1\")");
  if (!j.contains("state_space") || !j.contains("dt_s") || !j["dt_s"].is_number() || !j.contains("outputs") ||
      !j.contains("inputs"))
    throw InputError(file + ": needs the keys state_space, dt_s, inputs and outputs");
  DiscreteStateSpace ss;
  ss.A = matrix_from(j["state_space"], file, "A");
  ss.B = matrix_from(j["state_space"], file, "B");
  ss.C = matrix_from(j["state_space"], file, "C");
  ss.D = matrix_from(j["state_space"], file, "D");
  ss.dt = j["dt_s"].get<double>();
  const auto inputs = j["inputs"].get<std::vector<std::string>>();
  const std::vector<std::string> want = {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"};
  if (inputs != want) throw InputError(file + ": im-smc needs a model with the inputs u1..u4, xr1..xr4 (in that order)");
  const long n = ss.A.rows();
  if (ss.A.cols() != n || ss.B.rows() != n || ss.C.cols() != n || ss.D.rows() != ss.C.rows() ||
      ss.D.cols() != ss.B.cols() || ss.B.cols() != 8 || !(ss.dt > 0))
    throw InputError(file + ": state_space matrices of inconsistent sizes");
  setup.identified_outputs = j["outputs"].get<std::vector<std::string>>();
  if (static_cast<long>(setup.identified_outputs.size()) != ss.C.rows())
    throw InputError(file + ": outputs do not match the rows of C");
  setup.identified = ss;
  // elevsim identify block-averages its records; a model of point samples says so
  const std::string sampling = j.value("output_sampling", "block_mean");
  if (sampling != "block_mean" && sampling != "point")
    throw InputError(file + ": output_sampling must be \"block_mean\" or \"point\"");
  setup.smc.block_mean_outputs = sampling == "block_mean";
  setup.smc.block_mean_subsample_s = j.value("block_mean_subsample_s", 0.001);
  // the car the model describes, for --adapt (a model from --data may not know it)
  setup.smc.model_mass_kg = j.value("car_mass_kg", 0.0);
  setup.smc.model_inertia_kgm2 = j.value("car_inertia_kgm2", 0.0);
  if (setup.smc.adapt && !(setup.smc.model_mass_kg > 0 && setup.smc.model_inertia_kgm2 > 0))
    throw InputError(file + ": --adapt on needs the model car's \"car_mass_kg\" and \"car_inertia_kgm2\" (positive)");
  return setup;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& M) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < M.rows(); ++r) {
    std::vector<double> row(M.cols());
    for (int c = 0; c < M.cols(); ++c) row[c] = M(r, c);
    j.push_back(row);
  }
  return j;
}

nlohmann::json identified_model_json(const ControllerSetup& s, const std::string& load) {
  const DiscreteStateSpace& ss = *s.identified;
  return {{"format", "elevsim-identified-model-1"},
          {"dt_s", ss.dt},
          {"inputs", {"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"}},
          {"outputs", s.identified_outputs},
          {"output_sampling", s.smc.block_mean_outputs ? "block_mean" : "point"},
          {"block_mean_subsample_s", s.smc.block_mean_subsample_s},
          {"load", load},
          {"car_mass_kg", s.smc.model_mass_kg},
          {"car_inertia_kgm2", s.smc.model_inertia_kgm2},
          {"state_space", {{"A", matrix_json(ss.A)}, {"B", matrix_json(ss.B)}, {"C", matrix_json(ss.C)}, {"D", matrix_json(ss.D)}}}};
}

nlohmann::json lqr_weights_json(const LqrWeights& w) {
  nlohmann::json q;
  for (int i = 0; i < kPerformance; ++i) q[kPerfKeys[i]] = w.q[i];
  return {{"format", "elevsim-lqr-weights-1"},
          {"q", q},
          {"r", w.r},
          {"units", "q: per (0.03 m/s^2, 1e-3 m/s, 1e-4 m, 0.01 rad/s^2, 1e-4 rad/s, 1e-5 rad)^2; r: per (100 N)^2"}};
}

LqrWeights load_lqr_weights(const std::string& file) {
  const nlohmann::json j = read_json(file);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string())
    throw InputError(file + ": not an LQR weights file (\"format\": \"elevsim-lqr-weights-1\", \"q\", \"r\")");
  if (j.value("format", "") != "elevsim-lqr-weights-1" || !j.contains("q") || !j.contains("r") || !j["r"].is_number())
    throw InputError(file + ": not an LQR weights file (\"format\": \"elevsim-lqr-weights-1\", \"q\", \"r\")");
  LqrWeights w;
  for (int i = 0; i < kPerformance; ++i) {
    if (!j["q"].contains(kPerfKeys[i]) || !j["q"][kPerfKeys[i]].is_number() || j["q"][kPerfKeys[i]].get<double>() < 0)
      throw InputError(file + ": q." + kPerfKeys[i] + " must be a non-negative number");
    w.q[i] = j["q"][kPerfKeys[i]].get<double>();
  }
  w.r = j["r"].get<double>();
  if (!(w.r > 0)) throw InputError(file + ": r must be positive");
  return w;
}

std::unique_ptr<Controller> build_controller(const std::string& name, const EngineModel& engine,
                                             const ControllerSetup& setup, const PreparationOptions& prep) {
  try {
    return make_controller(name, engine.parameters(), setup);
  } catch (const std::exception& e) {
    std::string from;
    const ControllerEntry& entry = controller_entry(name);
    if (entry.needs_identified_model && !prep.identified_file.empty()) from = " (model " + prep.identified_file + ")";
    if (entry.needs_tuned_lqr_weights && !prep.weights_file.empty()) from = " (weights " + prep.weights_file + ")";
    throw InputError("--controller " + name + from + ": " + e.what());
  }
}

Table simulate_controller(const EngineModel& engine, Controller* controller, const RailExcitation& rail,
                          const ControlOptions& control, uint64_t seed, double duration_s,
                          const std::string& progress_label, double sample_rate_hz,
                          const std::function<void(SimulationOptions&)>& customize) {
  SimulationOptions so;
  so.duration_s = duration_s;
  so.sample_rate_hz = sample_rate_hz;
  so.host = host_options(control, seed);
  std::unique_ptr<ProgressBar> bar;
  if (!progress_label.empty()) {
    bar = std::make_unique<ProgressBar>(progress_label);
    so.progress = [&](double f) { bar->update(f); };
  }
  if (customize) customize(so);
  return simulate_engine(engine, controller, rail, so);
}

ControllerSetup SharedPreparation::prepare(const std::string& name, const EngineModel& engine,
                                           const ControlOptions& control, const RailOptions& rail,
                                           const PreparationOptions& prep, nlohmann::json& report) {
  if (!controller_entry(name).needs_identified_model) return prepare_controller(name, engine, control, rail, prep, report);
  if (!smc_) smc_ = prepare_controller(name, engine, control, rail, prep, smc_report_);
  report = smc_report_;
  return *smc_;
}

ControllerSetup prepare_controller(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                                   const RailOptions& rail, const PreparationOptions& prep, nlohmann::json& report) {
  ControllerSetup s = controller_setup(control);
  s.seed = rail.seed;
  const ControllerEntry& entry = controller_entry(name);
  if (entry.needs_tuned_lqr_weights) {
    if (!prep.weights_file.empty()) {
      s.lqr = load_lqr_weights(prep.weights_file);
      report["weights"] = lqr_weights_json(s.lqr);
      report["weights_from"] = prep.weights_file;
    } else {
      RailOptions train = rail;
      train.seed = rail.seed + 1000;
      const DesignModel dm = analytic_design_model(engine.parameters(), s.control_period_s, s.actuator_lag_s);
      const Eigen::MatrixXd R = training_rail(train, engine, prep.training_duration_s, s.control_period_s);
      ProgressBar bar("GA-LQR tuning (" + engine.load_name() + ")");
      GaOptions ga = prep.ga;
      ga.seed = rail.seed;
      ga.progress = [&](double f) { bar.update(f); };
      const GaResult g = tune_lqr_weights(dm, engine.parameters().u_max, s.noise, R, ga);
      s.lqr = g.weights;
      report["weights"] = lqr_weights_json(g.weights);
      report["training"] = {{"rail_seed", train.seed},
                            {"duration_s", prep.training_duration_s},
                            {"population", ga.population},
                            {"generations", ga.generations},
                            {"evaluations", g.evaluations},
                            {"cost_m_s2", g.cost},
                            {"hand_weights_cost_m_s2", g.initial_cost}};
    }
  } else if (entry.needs_identified_model) {
    if (!prep.identified_file.empty()) {
      if (control.experiment != ControlOptions{}.experiment || control.smc_model != ControlOptions{}.smc_model)
        throw InputError("--experiment and --smc-model are for the identification im-smc runs itself; "
                         "--identified gives the model (its identified_model.json names its experiment)");
      load_identified_model(prep.identified_file, s);
      report["identified_from"] = prep.identified_file;
    } else {
      ExperimentOptions e;
      e.experiment = parse_experiment(control.experiment);  // parked, moving: the actuator path alone
      e.rail = experiment_entry(e.experiment).rail_measured;
      e.seed = rail.seed + 2000;
      e.gap_outputs = true;  // the gap sensors a car with active guides carries
      e.dt = 0.002;          // 5 ms block means blur the roller band the law acts in (docs/control.md)
      RailOptions ir = rail;
      ir.seed = e.seed;
      const auto r = build_rail(ir, engine, e.duration_s);
      ProgressBar bar("identifying the " + engine.load_name() + " car for im-smc");
      const ExperimentData d = run_identification_experiment(engine, *r, e);
      bar.update(0.6);
      Realisation real;
      try {
        RealisationOptions ro;
        if (s.smc.adapt) ro.order = 12;  // the load correction needs the physical coordinates (docs/control.md)
        if (!e.rail) ro.order = 12;  // with the gaps every mode is seen; an unmeasured rail blurs the drop
        real = identify_realisation(d.F, d.Y, d.dt, d.input_names, ro);
        if (control.smc_model == "eq15") {  // the paper's Eq. (15) at p = 2 (p ny >= 12), realised (Ho-Kalman)
          const HankelToeplitzModel ls = identify_lifted_ls(d.F, d.Y, d.input_names, {2, 0.0});
          const Eigen::VectorXd sf = (d.F.colwise().squaredNorm() / d.F.rows()).cwiseSqrt().transpose();
          const Eigen::VectorXd sy = (d.Y.colwise().squaredNorm() / d.Y.rows()).cwiseSqrt().transpose();
          LiftedRealisationOptions lo;
          lo.order = static_cast<int>(real.model.A.rows());
          real.model = realise_lifted(ls, d.dt, sf, sy, lo).model;
        }
      } catch (const IdentificationError& err) {
        throw InputError(std::string("identification for im-smc failed: ") + err.what());
      } catch (const std::invalid_argument& err) {
        throw InputError(std::string("identification for im-smc failed: ") + err.what());
      }
      bar.update(1.0);
      s.identified = real.model;
      s.identified_outputs = d.output_names;
      nlohmann::json completion;
      if (!e.rail) {  // x_c and the rail's columns added (controllers/actuator_model_completion.h)
        const CompletedModel c = complete_for_im_smc(real.model, d.output_names, engine.parameters());
        s.identified = c.model;
        s.identified_outputs = c.outputs;
        completion = {{"rail_map_residual", c.rail_map_residual}, {"x_c_direct_residual", c.x_c_direct_residual}};
      }
      s.smc.model_mass_kg = engine.parameters().m_c;
      s.smc.model_inertia_kgm2 = engine.parameters().I_c;
      report["identified"] = {{"experiment", experiment_entry(e.experiment).name}, {"model", control.smc_model},
                              {"inputs", d.input_names},
                              {"outputs", d.output_names}, {"experiment_seed", e.seed},
                              {"duration_s", e.duration_s}, {"dt_s", d.dt}, {"order", real.model.A.rows()}};
      if (!completion.is_null()) report["identified"]["completed_for_im_smc"] = completion;
    }
  }
  return s;
}

}  // namespace elevsim
