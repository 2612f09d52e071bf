#include "cases/benchmark/benchmark_runner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include "cases/benchmark/benchmark_effort.h"
#include "cases/benchmark/benchmark_load_change.h"
#include "cases/benchmark/benchmark_population.h"
#include "common/input_error.h"
#include "common/run_each.h"
#include "controllers/controller_registry.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/design_basis.h"
#include "controllers/model/modal_analysis.h"
#include "plugin/simulation_error.h"

namespace elevsim {

namespace {

// one load's controllers, prepared on the preparation rail (the GA on
// `ga_threads` threads) and checked
void prepare_controllers(const BenchmarkSettings& s, const std::vector<std::string>& names,
                         const RailOptions& prep_rail, int ga_threads, PreparedLoad& p,
                         const ProgressReports& progress) {
  SharedPreparation shared;                     // im-smc and im-smc-map share one identification
  SharedPreparation nominal;                    // the NAME@nominal rows' (a population's)
  PreparationOptions defaults = s.preparation;  // tuned and identified on the preparation seed but for the files
  defaults.ga.threads = ga_threads;
  for (const auto& row : names) {
    const std::string name = registry_name(row);
    if (is_effort_row(row)) {  // the law as prepared, its effort knob scaled (cases/benchmark/benchmark_effort.h);
      // a scale it cannot be designed at is each case's design failure (run_benchmark_case)
      p.prepared[row] = p.prepared.at(name);
      p.prepared[row].setup.effort_scale = effort_scale_of(row);
      continue;
    }
    const ControlOptions control = is_nominal_design(row) ? nominal_design_control(row, s.control) : s.control;
    if (is_nominal_design(row) && p.prepared.count(name) && !controller_entry(name).uses_design_basis)
      p.prepared[row] = p.prepared.at(name);  // on the nominal car's identification: the plain law's preparation
    else
      p.prepared[row] =
          (is_nominal_design(row) ? nominal : shared).prepare(name, *p.engine, control, prep_rail, defaults, progress);
    build_controller(name, *p.engine, p.prepared[row].setup, defaults);  // a bad setup fails here, once
  }
}

// a car's commissioning for benchmark.json: its identification and the modes
// of its identified model beside those of the drawn car's analytic model
nlohmann::json commissioning_json(const PreparedController& identified, const EngineModel& car) {
  auto modes = [](const std::vector<Mode>& m) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : m) a.push_back({{"frequency_hz", x.frequency_hz}, {"zeta", x.zeta}});
    return a;
  };
  const auto& id = *identified.setup.identified;
  const DesignModel truth = analytic_design_model(car.parameters(), id.dt, 0);
  nlohmann::json j = identified.report.value("identified", nlohmann::json::object());
  j["modes_identified"] = modes(discrete_modes(id.A, id.dt));
  j["modes_true"] = modes(discrete_modes(truth.A.topLeftCorner(truth.plant_states, truth.plant_states), id.dt));
  if (!identified.notes.empty()) j["notes"] = identified.notes;
  return j;
}

// RMS of x_c'' (column a_com) over the last third of the window, from warmup_s to the record's end
double late_acceleration_rms(const Table& ts, double warmup_s) {
  const std::vector<double>& t = ts.column("t");
  if (t.empty()) return 0.0;
  return acceleration_rms(ts, warmup_s + 2.0 / 3.0 * (t.back() - warmup_s), std::numeric_limits<double>::infinity());
}

// the controller designed on the nominal car, run on the case's plant; a
// perturbed run the engine stops is recorded as unstable
BenchmarkCase run_benchmark_case(const BenchmarkCase& c, const PreparedLoad& load, const BenchmarkSettings& s) {
  BenchmarkCase r = c;
  const Plant& plant = load.plants.at(c.draw);
  CaseDescription d;
  d.controller = registry_name(c.controller);
  d.control = s.control;
  d.control.actuator_lag_s = plant.actuator_lag_s;  // the host's; the design keeps the nominal lag
  const auto commissioned = plant.commissioned.find(c.controller);
  PreparedController prepared =
      commissioned != plant.commissioned.end() ? commissioned->second : load.prepared.at(c.controller);
  // a population's bound reads its car's truth: designed on the car and its lag
  const EngineModel& simulated = plant.drifted ? *plant.drifted : plant.engine ? *plant.engine : *load.engine;
  const bool on_truth = s.commission && plant.engine && controller_entry(d.controller).reference_only;
  if (on_truth) prepared.setup.actuator_lag_s = plant.actuator_lag_s;
  const EngineModel& design = on_truth ? simulated : *load.engine;
  d.rail = s.rail;
  d.rail.seed = c.seed;
  d.duration_s = s.duration_s;
  d.warmup_s = s.warmup_s;
  d.load_change = load.load_change;
  const SaturationCounter* counted = nullptr;
  CaseHooks hooks;
  hooks.watch = [&](std::unique_ptr<Controller> law) {
    auto counter = std::make_unique<SaturationCounter>(std::move(law), load.engine->parameters().u_max, s.warmup_s);
    counted = counter.get();
    return std::unique_ptr<Controller>(std::move(counter));
  };
  r.plant = plant.json;
  r.plant_factors = plant.factors;
  CaseResult result;
  try {
    result = run_prepared_case(simulated, design, d, prepared, hooks);
  } catch (const SimulationError& e) {
    if (c.draw == 0) throw;  // on the nominal plant a failure stops the benchmark, as before
    r.unstable = true;
    r.failure = e.what();
    r.indicators = nlohmann::json::object();
    return r;
  } catch (const InputError& e) {
    const bool on_car = commissioned != plant.commissioned.end();
    if (!on_car && !is_effort_row(c.controller)) throw;  // a setup of the user's: refused
    // a law that cannot be designed on a car's commissioned model (that car's
    // commissioning failed for it), or at an effort sweep's scale (its curve
    // goes without the point): the study goes on
    r.unstable = r.design_failed = true;
    r.failure = std::string(on_car ? "the design on this car's commissioned model failed: "
                                   : "the law cannot be designed at this effort scale: ") +
                e.what();
    r.indicators = nlohmann::json::object();
    return r;
  }
  r.saturated_tick_share = counted->saturated_share();
  r.design_spectral_radius = counted->design_loop_spectral_radius();
  r.late_rms = late_acceleration_rms(result.timeseries, d.warmup_s);
  if (d.load_change.time_s >= 0) {
    r.change = change_record(result.timeseries, d.load_change.time_s);
    // the recovery's reference: the same law and design on the changed car from
    // the start, on the same seed; after the change's transient the two runs are one
    CaseDescription from_start = d;
    from_start.load_change.time_s = 0;
    const CaseResult reference = run_prepared_case(simulated, design, from_start, prepared, CaseHooks{});
    const ChangeRecord ref = change_record(reference.timeseries, d.load_change.time_s);
    r.change.reference_window_rms = ref.window_rms;
    r.change.reference_just_after_rms = ref.just_after_rms;
  }
  r.indicators = result.indicators;
  r.indicators.update(result.actuator);
  return r;
}

}  // namespace

// one load's plants: the nominal one (draw 0) and the perturbed ones, each on a model of its own
void make_plants(const std::string& load, const BenchmarkSettings& s, const MismatchSpec& spec, PreparedLoad& p) {
  for (int draw = 0; draw <= s.draws; ++draw) {
    Plant plant;
    plant.perturbation = draw_perturbation(spec, draw, load);
    if (draw > 0) plant.engine = std::make_unique<EngineModel>(perturbed_engine(*p.engine, plant.perturbation));
    plant.actuator_lag_s = s.control.actuator_lag_s * plant.perturbation.factor[kPlantLag];
    PlantPerturbation drifted = plant.perturbation;  // the car after its drift, on top of its draw
    bool drifts = false;
    for (int j = 0; j < kPlantParameters; ++j) {
      drifted.factor[j] *= s.drift.factor[j];
      drifts = drifts || s.drift.factor[j] != 1;
    }
    if (draw > 0 && s.commission && drifts) {
      plant.commissioned_json = plant_json(*plant.engine, plant.actuator_lag_s);
      plant.drifted = std::make_unique<EngineModel>(perturbed_engine(*p.engine, drifted));
      plant.actuator_lag_s = s.control.actuator_lag_s * drifted.factor[kPlantLag];
    }
    plant.json = plant_json(plant.drifted  ? *plant.drifted
                            : plant.engine ? *plant.engine
                                           : *p.engine,
                            plant.actuator_lag_s);
    plant.factors = plant_factors_json(plant.perturbation);
    p.plants.push_back(std::move(plant));
  }
}

void commission_cars(const std::vector<std::string>& order, const BenchmarkSettings& s,
                     const std::vector<std::string>& names, const RailOptions& prep_rail,
                     std::map<std::string, PreparedLoad>& loads, const CasesDone& progress) {
  std::vector<std::pair<PreparedLoad*, int>> cars;  // (load, draw), the loads in order
  for (const auto& load : order)
    for (int k = 1; k < static_cast<int>(loads.at(load).plants.size()); ++k) cars.emplace_back(&loads.at(load), k);
  std::mutex mutex;
  size_t finished = 0;
  PreparationOptions prep = s.preparation;
  prep.ga.threads = 1;        // nothing is tuned: the tuned parts are the factory's
  prep.fit_datasheet = true;  // the car's drawing fitted to its identification
  run_pooled(cars.size(), s.jobs, [&](size_t i) {
    PreparedLoad& p = *cars[i].first;
    Plant& plant = p.plants[cars[i].second];
    RailOptions rail = prep_rail;
    rail.seed = prep_rail.seed + kCarSeedStride * static_cast<uint64_t>(cars[i].second);
    CarCommissioning car;
    const PreparedController* identified = nullptr;
    for (const auto& row : names) {
      if (is_nominal_design(row)) continue;  // the factory's, on every car
      const ControllerEntry& e = controller_entry(row);
      if (!needs_identified_model(e, s.control.design_model)) continue;
      plant.commissioned[row] =
          car.commission(row, p.prepared.at(row), *p.engine, *plant.engine, s.control, rail, prep);
      identified = &plant.commissioned[row];
    }
    if (identified) {
      plant.commissioning = commissioning_json(*identified, *plant.engine);
      plant.commissioning["rail_seed"] = rail.seed;
    }
    std::lock_guard lock(mutex);
    ++finished;
    if (progress) progress(finished, cars.size());
  });
}

nlohmann::json population_cars_json(const PreparedLoad& p) {
  nlohmann::json cars = nlohmann::json::array();
  for (size_t k = 1; k < p.plants.size(); ++k) {
    const Plant& plant = p.plants[k];
    nlohmann::json car = {{"car", k},
                          {"plant", plant.drifted ? plant.commissioned_json : plant.json},
                          {"plant_factors", plant.factors},
                          {"commissioning", plant.commissioning}};
    if (plant.drifted) car["drifted_plant"] = plant.json;  // what the cases simulate
    cars.push_back(std::move(car));
  }
  return cars;
}

// the loads' controllers at once, on the jobs: each load's
// preparation is deterministic on its own, so the order they finish in changes
// nothing; the first load's error is thrown first, as when they ran in turn
void prepare_loads(const std::vector<std::string>& order, const BenchmarkSettings& s,
                   const std::vector<std::string>& names, const RailOptions& prep_rail,
                   std::map<std::string, PreparedLoad>& loads, const ProgressReports& progress) {
  // each GA on every job: while one load identifies its car (one thread), the
  // other's GA takes the idle core too
  run_each(order.size(), s.jobs > 1,
           [&](size_t k) { prepare_controllers(s, names, prep_rail, s.jobs, loads.at(order[k]), progress); });
}

// the cases on s.jobs threads, each with its own mjData and controller; the
// first failure stops the others and is thrown here
void run_cases(std::vector<BenchmarkCase>& cases, const std::map<std::string, PreparedLoad>& loads,
               const BenchmarkSettings& s, const CasesDone& progress) {
  std::mutex mutex;
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  size_t finished = 0;
  auto worker = [&] {
    for (size_t i = next++; i < cases.size() && !stop; i = next++) {
      try {
        BenchmarkCase done = run_benchmark_case(cases[i], loads.at(cases[i].load), s);
        std::lock_guard lock(mutex);
        cases[i] = std::move(done);
        ++finished;
        if (progress) progress(finished, cases.size());
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(s.jobs, static_cast<int>(cases.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace elevsim
