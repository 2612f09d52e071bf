#include "cases/controller_preparation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <thread>

#include "cases/car_identification.h"
#include "cases/controller_files.h"
#include "common/comma_list.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "controllers/estimators/load_correction.h"
#include "controllers/identification/actuator_model_completion.h"
#include "controllers/identification/datasheet_fit.h"
#include "controllers/identification/lifted_identification.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/design_basis.h"
#include "plugin/simulation_error.h"

namespace elevsim {

GaOptions training_ga_defaults() {
  GaOptions g;
  g.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return g;
}

std::string PreparationOptions::tuned_file(const TunedPart& part) const {
  const auto it = tuned_files.find(part.key);
  return it == tuned_files.end() ? std::string() : it->second;
}

void PreparationOptions::validate() const {
  ga.validate();
  if (!(training_duration_s > 0) || !std::isfinite(training_duration_s)) {
    std::ostringstream v;
    v << training_duration_s;
    throw InputError::about_fields("{training_duration_s} " + v.str() + ": must be positive (s)");
  }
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

namespace {

// the model of the setup's design basis; a model that cannot give it (a loaded
// identified_model.json without an output the design needs) is an InputError
// naming the file
DesignModel design_model_of(const EngineModel& engine, const ControllerSetup& s, const PreparationOptions& prep) {
  try {
    return basis_design_model(engine.parameters(), s);
  } catch (const std::exception& e) {
    const std::string from = prep.identified_file.empty() ? "the identified model" : prep.identified_file;
    throw InputError::about_fields(InputError::literal(from) + " as the design model ({design_model} " +
                                   design_basis_name(s.design_basis) + "): " + field_text_of(e));
  }
}

// the GA of every tuned controller: the preparation's budget, seeded from the
// rail, reporting on `bar`
GaOptions training_ga(const PreparationOptions& prep, const RailOptions& rail, const ProgressReport& bar) {
  GaOptions ga = prep.ga;
  ga.seed = rail.seed;
  ga.progress = bar;
  return ga;
}

// what a GA tuning did, for the results JSON; `hand_cost_key` names the cost of
// the hand-set starting point
nlohmann::json training_report(uint64_t rail_seed, const PreparationOptions& prep, const GaOptions& ga, int evaluations,
                               double cost, const std::string& hand_cost_key, double hand_cost) {
  return {{"rail_seed", rail_seed},      {"duration_s", prep.training_duration_s},
          {"population", ga.population}, {"generations", ga.generations},
          {"evaluations", evaluations},  {"cost_m_s2", cost},
          {hand_cost_key, hand_cost}};
}
// a model identified at another sample time than the control period is taken
// to continuous time (its matrix logarithm) and held again over the control
// period by the laws designed on it: the report says so
void note_resampling(const ControllerSetup& s, nlohmann::json& report) {
  const double dt = s.identified->dt;
  if (std::abs(dt - s.control_period_s) <= 1e-9 * s.control_period_s) return;
  report["identified_resampled"] = {
      {"model_dt_s", dt},
      {"control_period_s", s.control_period_s},
      {"method", "the model's matrix logarithm (continuous time), held again over the control period"}};
}

// the acceptance check of the header's comment on `model`, identified by the
// experiment `e`: its JSON, and a note when it fails
nlohmann::json acceptance_check(const DiscreteStateSpace& model, const ExperimentOptions& e, const EngineModel& engine,
                                const RailOptions& rail, std::vector<std::string>& notes) {
  ExperimentOptions v = e;
  v.seed = e.seed + 1;
  v.duration_s = kAcceptanceRun_s;
  RailOptions vr = rail;
  vr.seed = v.seed;
  const auto r = build_rail(vr, engine, v.duration_s);
  const ExperimentData d = run_identification_experiment(engine, *r, v);
  const long from = std::lround(1.0 / d.dt);
  const Eigen::VectorXd fit =
      fit_percent(d.Y.bottomRows(d.Y.rows() - from), model.simulate(d.F).bottomRows(d.Y.rows() - from));
  const bool sensors = experiment_entry(e.experiment).through_sensors;
  const std::string output = sensors ? "a_com_sensor" : "a_com";
  const int io = name_index(d.output_names, output);
  if (io < 0) throw std::logic_error("the acceptance check's output is not recorded");
  const bool passed = fit(io) >= kAcceptanceFit_percent;
  nlohmann::json fits;
  for (size_t i = 0; i < d.output_names.size(); ++i) fits[d.output_names[i]] = fit(static_cast<Eigen::Index>(i));
  if (!passed) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "the %s car's identified model (%s experiment) fits its %s at %.1f %% on the acceptance run "
                  "(seed %llu; accepted from %.0f %%): the laws designed on it may amplify the vibration",
                  engine.load_name().c_str(), experiment_entry(e.experiment).name, output.c_str(), fit(io),
                  static_cast<unsigned long long>(v.seed), kAcceptanceFit_percent);
    notes.emplace_back(text);
  }
  return {{"seed", v.seed},
          {"duration_s", v.duration_s},
          {"output", output},
          {"fit_percent", fits},
          {"accepted_from_percent", kAcceptanceFit_percent},
          {"passed", passed}};
}

// an identification and its acceptance check (acceptance_check); with
// records > 1 (an installation) a model that fails the check is identified
// again from a record kCommissioningRecordGrowth times as long, up to
// `records` records, as a service engineer would (the noisier the sensors, the
// longer the record a model needs), and the best-fitting record's model is
// kept, each record's check in acceptance.records
struct CheckedIdentification {
  ExperimentData data;
  CarModel model;
  nlohmann::json acceptance;
  double duration_s = 0;           // the kept record's
  std::vector<std::string> notes;  // the kept model's failed check
};

CheckedIdentification identify_and_check(const std::string& name, ExperimentOptions e, const CarModelOptions& mo,
                                         const EngineModel& physical, const RailOptions& rail, int records,
                                         const ProgressReport& bar) {
  RailOptions ir = rail;
  ir.seed = e.seed;
  CheckedIdentification best;
  double best_fit = -std::numeric_limits<double>::infinity();
  nlohmann::json tried = nlohmann::json::array();
  for (int record = 1; record <= records; ++record, e.duration_s *= kCommissioningRecordGrowth) {
    const auto r = build_rail(ir, physical, e.duration_s);
    CheckedIdentification c;
    c.data = run_identification_experiment(physical, *r, e);
    bar(0.6 * record / records);
    try {
      c.model = identify_car_model(c.data, mo);  // cases/car_identification.h, as elevsim identify
    } catch (const std::runtime_error& err) {    // IdentificationError, CarOutputsError
      throw InputError("identification for " + name + " failed: " + err.what());
    } catch (const std::invalid_argument& err) {
      throw InputError("identification for " + name + " failed: " + err.what());
    }
    // the acceptance run checks the model of the record's own outputs; the laws take the car's
    c.acceptance = acceptance_check(c.model.real.model, e, physical, rail, c.notes);
    c.duration_s = e.duration_s;
    const double fit = c.acceptance["fit_percent"][c.acceptance["output"].get<std::string>()].get<double>();
    const bool passed = c.acceptance["passed"].get<bool>();
    tried.push_back({{"duration_s", e.duration_s}, {"fit_percent", fit}, {"passed", passed}});
    if (fit > best_fit) best_fit = fit, best = std::move(c);
    if (passed) break;
  }
  if (records > 1) best.acceptance["records"] = tried;
  if (!best.notes.empty() && tried.size() > 1) {
    std::vector<std::string> lengths;
    for (const auto& t : tried) lengths.push_back(number_text(t["duration_s"].get<double>()));
    best.notes.back() += "; the best of " + std::to_string(tried.size()) + " records (" + all_of(lengths) +
                         " s), the " + number_text(best.duration_s) + " s one";
  }
  return best;
}

// IM-SMC (and lqg, ga-lqr on the identified basis, `name`): the model from
// prep.identified_file, or identified on `physical` and checked (notes: a
// failed acceptance check). The experiments run on `physical`, the car
// itself; what the model's completion and the law read of the car's numbers
// (its mass, inertia, analytic structure) is `engine`'s, the car's drawing
// (the same car but for a car of a population, CarCommissioning), or with
// prep.fit_datasheet the drawing fitted to the identified model
void prepare_identified_model(const std::string& name, const EngineModel& engine, const EngineModel& physical,
                              const ControlOptions& control, const RailOptions& rail, const PreparationOptions& prep,
                              const ProgressReports& progress, ControllerSetup& s, nlohmann::json& report,
                              std::vector<std::string>& notes) {
  if (!prep.identified_file.empty()) {
    if (control.experiment != ControlOptions{}.experiment || control.smc_model != ControlOptions{}.smc_model ||
        control.commissioning != ControlOptions{}.commissioning)
      throw InputError::about_fields(
          "{experiment}, {commissioning} and {smc_model} are for the identification im-smc runs itself; "
          "{identified_file} gives the model (its identified_model.json names its "
          "experiment)");
    load_identified_model(prep.identified_file, s);
    report["identified_from"] = prep.identified_file;
    note_resampling(s, report);
    return;
  }
  ExperimentOptions e = prep.identification;
  e.experiment = parse_experiment(identification_experiment(control));  // not exact: the actuator path alone
  const ExperimentEntry& ex = experiment_entry(e.experiment);
  e.rail = ex.rail_measured;
  if (ex.through_sensors) {
    e.sensors = experiment_sensors(control);
    e.amplitude_n = installation_amplitude_n(physical.parameters().u_max[0]);
  }
  e.seed = rail.seed + kIdentificationSeedOffset;
  const ProgressReport bar = open_progress(progress, "identifying the " + engine.load_name() + " car for " + name);
  CarModelOptions mo;
  mo.realisation.order = s.hand.get<IdentifiedNeeds>().order;  // what the law needs (--adapt on: 12), else 0
  if (!e.rail) mo.realisation.order = 12;  // with the gaps every mode is seen; an unmeasured rail blurs the drop
  mo.eq15 = control.smc_model == SmcModel::Eq15;
  mo.from_sensors = ex.through_sensors;
  const CheckedIdentification checked =
      identify_and_check(name, e, mo, physical, rail, ex.through_sensors ? kCommissioningAttempts : 1, bar);
  const ExperimentData& d = checked.data;
  const CarModel& cm = checked.model;
  const nlohmann::json& acceptance = checked.acceptance;
  e.duration_s = checked.duration_s;
  notes.insert(notes.end(), checked.notes.begin(), checked.notes.end());
  bar(1.0);
  const std::vector<std::string>& outputs = cm.outputs;
  nlohmann::json from_sensors;
  if (ex.through_sensors)
    from_sensors = {{"sensors", e.sensors.set},
                    {"zeroed_at_rest_s", kZeroingMean_s},
                    {"recorded_inputs", d.input_names},
                    {"recorded_outputs", d.output_names},
                    {"derived_outputs", {"theta", "a_com"}},
                    {"tilt_direct_residual", cm.tilt_direct_residual}};
  s.identified = cm.model;
  s.identified_outputs = outputs;
  nlohmann::json completion, fitted;
  CarParameters car = engine.parameters();  // the drawing, or its fit to the identified model
  if (!e.rail) {  // x_c and the rail's columns added (controllers/identification/actuator_model_completion.h)
    ModelCompletionOptions co;
    if (s.identified_reading.block_mean_outputs)
      co.block_mean_subsample_s = s.identified_reading.block_mean_subsample_s;
    if (prep.fit_datasheet) {  // the drawing fitted to what the car's sensors measured
      DatasheetFitOptions fo;
      fo.completion = co;
      const DatasheetFit fit = fit_datasheet(cm.model, outputs, engine.parameters(), fo);
      car = fit.fitted;
      nlohmann::json factors;
      for (int j = 0; j < kFittedParameters; ++j) factors[kFittedParameterKeys[j]] = fit.factor[j];
      nlohmann::json errors;
      for (size_t k = 0; k < fit.outputs.size(); ++k)
        errors[fit.outputs[k]] = {{"datasheet", fit.output_error_datasheet[k]}, {"fitted", fit.output_error_fitted[k]}};
      fitted = {{"factors", factors},
                {"output_error", errors},
                {"error_datasheet", fit.error_datasheet},
                {"error_fitted", fit.error_fitted},
                {"residual_datasheet", fit.residual_datasheet},
                {"residual_fitted", fit.residual_fitted},
                {"evaluations", fit.evaluations}};
    }
    const CompletedModel c = complete_for_im_smc(cm.model, outputs, car, co);
    s.identified = c.model;
    s.identified_outputs = c.outputs;
    completion = {{"rail_map_residual", c.rail_map_residual}, {"x_c_direct_residual", c.x_c_direct_residual}};
  }
  s.identified_reading.car_mass_kg = car.m_c;
  s.identified_reading.car_inertia_kgm2 = car.I_c;
  report["identified"] = {{"commissioning", commissioning_name(control.commissioning)},
                          {"experiment", ex.name},
                          {"model", smc_model_name(control.smc_model)},
                          {"inputs", d.input_names},
                          {"outputs", outputs},
                          {"experiment_seed", e.seed},
                          {"amplitude_n", e.amplitude_n},
                          {"duration_s", e.duration_s},
                          {"dt_s", d.dt},
                          {"order", cm.model.A.rows()}};
  if (!completion.is_null()) report["identified"]["completed_for_im_smc"] = completion;
  if (!fitted.is_null()) report["identified"]["datasheet_fit"] = fitted;
  if (!from_sensors.is_null()) report["identified"]["through_sensors"] = from_sensors;
  report["identified"]["acceptance"] = acceptance;
  note_resampling(s, report);
}

// the entry's tuned part: from its file in prep.tuned_files, or tuned by the GA
// with the preparation's budget on the training rail (seed + kTrainingSeedOffset),
// in closed loop with the design basis's model or the analytic car (the part says)
void prepare_tuned_part(const TunedPart& part, const EngineModel& engine, const RailOptions& rail,
                        const PreparationOptions& prep, const ProgressReports& progress, ControllerSetup& s,
                        nlohmann::json& report) {
  const std::string file = prep.tuned_file(part);
  if (!file.empty()) {
    part.load(file, s);
    report[part.key] = part.json(s);
    report[part.key + "_from"] = file;
    return;
  }
  prep.validate();  // the GA's budget and training record, before the training
  RailOptions train = rail;
  train.seed = rail.seed + kTrainingSeedOffset;
  const CarParameters& p = engine.parameters();
  // designed and tuned on one basis: the GA's closed loop is the model the law is designed on
  const DesignModel dm = part.on_design_basis ? design_model_of(engine, s, prep)
                                              : analytic_design_model(p, s.control_period_s, s.actuator_lag_s);
  const Eigen::MatrixXd R = training_rail(train, engine, prep.training_duration_s, s.control_period_s);
  const ProgressReport bar = open_progress(progress, part.label + " tuning (" + engine.load_name() + ")");
  const GaOptions ga = training_ga(prep, rail, bar);
  const TuningOutcome g = part.tune({p, dm, R, ga}, s);
  report[part.key] = part.json(s);
  report[part.training_key] =
      training_report(train.seed, prep, ga, g.evaluations, g.cost, part.hand_cost_key, g.hand_cost);
  if (part.on_design_basis) report[part.training_key]["design_model"] = design_basis_name(s.design_basis);
}

// the entry's tuned part's file, read once before a long identification so
// that a bad one is refused at once (it is read again where it is used)
void refuse_bad_files_early(const ControllerEntry& entry, const PreparationOptions& prep, ControllerSetup s) {
  if (!entry.tuned) return;
  const std::string file = prep.tuned_file(*entry.tuned);
  if (!file.empty()) entry.tuned->load(file, s);
}

}  // namespace

ExperimentOptions im_smc_identification_experiment() {
  ExperimentOptions e;
  e.gap_outputs = true;
  e.dt = 0.002;
  return e;
}

PreparedController prepare_controller(const std::string& name, const EngineModel& engine, const ControlOptions& control,
                                      const RailOptions& rail, const PreparationOptions& prep,
                                      const ProgressReports& progress) {
  PreparedController p{controller_setup(control), nlohmann::json(), {}};
  p.setup.seed = rail.seed;
  const ControllerEntry& entry = controller_entry(name);
  // a bad parameters, weights or gains file is refused before the identification
  refuse_bad_files_early(entry, prep, p.setup);
  // the identification first: ga-lqr on the identified basis is tuned on its model
  if (needs_identified_model(entry, p.setup.design_basis)) {
    prepare_identified_model(name, engine, engine, control, rail, prep, progress, p.setup, p.report, p.notes);
    if (entry.uses_design_basis) design_model_of(engine, p.setup, prep);  // a model the design cannot use, refused now
  }
  if (entry.tuned) prepare_tuned_part(*entry.tuned, engine, rail, prep, progress, p.setup, p.report);
  return p;
}

PreparedController SharedPreparation::prepare(const std::string& name, const EngineModel& engine,
                                              const ControlOptions& control, const RailOptions& rail,
                                              const PreparationOptions& prep, const ProgressReports& progress) {
  const ControllerEntry& entry = controller_entry(name);
  if (!needs_identified_model(entry, control.design_model))
    return prepare_controller(name, engine, control, rail, prep, progress);
  refuse_bad_files_early(entry, prep, controller_setup(control));  // before the identification
  // every controller that needs the car identified shares im-smc's identification;
  // ga-lqr and ga-smc tune on it
  if (!identified_) identified_ = prepare_controller("im-smc", engine, control, rail, prep, progress);
  PreparedController p = *identified_;
  if (entry.uses_design_basis) design_model_of(engine, p.setup, prep);  // a model the design cannot use, refused now
  if (entry.tuned) prepare_tuned_part(*entry.tuned, engine, rail, prep, progress, p.setup, p.report);
  return p;
}

PreparedController CarCommissioning::commission(const std::string& name, const PreparedController& factory,
                                                const EngineModel& datasheet, const EngineModel& physical,
                                                const ControlOptions& control, const RailOptions& rail,
                                                const PreparationOptions& prep, const ProgressReports& progress) {
  const ControllerEntry& entry = controller_entry(name);
  if (!needs_identified_model(entry, control.design_model)) return factory;
  if (!prep.identified_file.empty())
    throw InputError::about_fields("{identified_file} holds one car's model: a population's cars are each identified");
  if (!identified_) {  // one identification per car, shared by every law that needs it
    PreparedController id{controller_setup(control), nlohmann::json(), {}};
    id.setup.seed = rail.seed;
    prepare_identified_model(name, datasheet, physical, control, rail, prep, progress, id.setup, id.report, id.notes);
    identified_ = std::move(id);
  }
  PreparedController p = factory;  // the tuned parts as the factory tuned them
  p.setup.identified = identified_->setup.identified;
  p.setup.identified_outputs = identified_->setup.identified_outputs;
  p.setup.identified_reading = identified_->setup.identified_reading;  // the car: the drawing's, or its fit's
  p.report.erase("identified_from");
  p.report.erase("identified_resampled");
  for (const auto& [key, value] : identified_->report.items()) p.report[key] = value;
  p.notes = identified_->notes;
  if (entry.uses_design_basis) design_model_of(datasheet, p.setup, prep);  // a model the design cannot use, refused
  return p;
}

void check_preparation_files(const std::vector<std::string>& names, const ControlOptions& control,
                             const PreparationOptions& prep, const std::string& flag) {
  const DesignBasis basis = control.design_model;
  auto check = [&](const std::string& file, const std::string& field, auto reads) {
    if (file.empty()) return;
    for (const auto& n : names)
      if (reads(controller_entry(n))) return;
    std::string list;
    for (const auto& e : controller_entries())
      if (reads(e)) list += (list.empty() ? "" : ", ") + e.name;
    throw InputError::about_fields("{" + field + "} is read by " + list + " only: name one with " + flag +
                                   ", or leave the file out");
  };
  check(prep.identified_file, "identified_file",
        [&](const ControllerEntry& e) { return needs_identified_model(e, basis); });
  for (const TunedPart* part : tuned_parts())
    check(prep.tuned_file(*part), part->file_field(), [part](const ControllerEntry& e) { return e.tuned == part; });
  for (const auto& [key, file] : prep.tuned_files) {
    bool known = false;
    for (const TunedPart* part : tuned_parts()) known = known || part->key == key;
    if (!known) throw std::logic_error("PreparationOptions::tuned_files: no tuned part '" + key + "'");
  }
}

void write_prepared_files(OutputFolder& out, const std::string& name, const ControlOptions& control,
                          const PreparationOptions& prep, const PreparedController& prepared, const std::string& load) {
  const ControllerEntry& entry = controller_entry(name);
  if (needs_identified_model(entry, control.design_model) && prep.identified_file.empty())
    write_file_atomically(out.staged("identified_model.json"),
                          identified_model_json(prepared.setup, load).dump() + "\n");
  if (entry.tuned && prep.tuned_file(*entry.tuned).empty())
    write_file_atomically(out.staged(entry.tuned->file_name), prepared.report[entry.tuned->key].dump(2) + "\n");
}

void refuse_unstable_design_loop(const Controller& c) {
  const double rho = c.design_loop_spectral_radius();
  if (std::isfinite(rho) && rho > 1 + kMarginalRadius)
    throw SimulationError(c.name() + ": its loop on its own design model is unstable (spectral radius " +
                          std::to_string(rho) + " > 1); refused before the run");
}

std::unique_ptr<Controller> build_controller(const std::string& name, const EngineModel& engine,
                                             const ControllerSetup& setup, const PreparationOptions& prep) {
  std::unique_ptr<Controller> c;
  try {
    c = make_controller(name, engine.parameters(), setup);
  } catch (const std::exception& e) {
    std::string from;
    const ControllerEntry& entry = controller_entry(name);
    if (needs_identified_model(entry, setup.design_basis) && !prep.identified_file.empty())
      from = " (model " + prep.identified_file + ")";
    if (entry.tuned && !prep.tuned_file(*entry.tuned).empty())
      from = " (" + entry.tuned->file_noun + " " + prep.tuned_file(*entry.tuned) + ")";
    throw InputError::about_fields("{controller} " + name + from + ": " + field_text_of(e));
  }
  refuse_unstable_design_loop(*c);
  return c;
}

}  // namespace elevsim
