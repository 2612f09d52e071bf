#include "cases/benchmark/benchmark_study.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "analysis/vibration_metrics.h"
#include "cases/benchmark/benchmark_load_change.h"
#include "cases/benchmark/benchmark_mismatch.h"
#include "cases/benchmark/benchmark_population.h"
#include "cases/benchmark/benchmark_rows.h"
#include "cases/case_pipeline.h"
#include "common/each_once.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

namespace {

// --seeds A-B: A < B, both non-negative integers
std::vector<uint64_t> parse_seeds(const std::string& s) {
  const std::string usage =
      "--seeds " + s + ": A-B with integers 0 <= A < B (at least two seeds for a spread), e.g. 1-20";
  const auto dash = s.find('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == s.size()) throw InputError(usage);
  const std::string a = s.substr(0, dash), b = s.substr(dash + 1);
  if (a.find_first_not_of("0123456789") != std::string::npos ||
      b.find_first_not_of("0123456789") != std::string::npos || a.size() > 15 || b.size() > 15)
    throw InputError(usage);
  const uint64_t first = std::stoull(a), last = std::stoull(b);
  if (!(first < last)) throw InputError(usage);
  if (last - first >= 100000) throw InputError("--seeds " + s + ": at most 100000 seeds");
  std::vector<uint64_t> v;
  for (uint64_t k = first; k <= last; ++k) v.push_back(k);
  return v;
}

// the controllers of --controllers, once each, the baseline (passive) first:
// the reductions are against it
std::vector<std::string> controller_list(const BenchmarkRequest& a) {
  const std::vector<std::string> names = known_controllers(a.controllers, "--controllers", "benchmark");
  check_controller_flags(names, a.settings.control, "--controllers");
  return with_baseline_first(names);
}

// names[from..] as "a, b, c"
std::string list_of(const std::vector<std::string>& names, size_t from) {
  std::string t;
  for (size_t i = from; i < names.size(); ++i) t += (t.empty() ? "" : ", ") + names[i];
  return t;
}

// the seeds preparation uses must not be evaluation seeds
void check_preparation_seed(uint64_t p, const std::vector<uint64_t>& seeds) {
  for (uint64_t s : {p, p + kTrainingSeedOffset, p + kIdentificationSeedOffset})
    if (s >= seeds.front() && s <= seeds.back())
      throw InputError("--preparation-seed " + std::to_string(p) + ": its seeds " + std::to_string(p) + ", " +
                       std::to_string(p + kTrainingSeedOffset) + " and " +
                       std::to_string(p + kIdentificationSeedOffset) + " must lie outside --seeds " +
                       std::to_string(seeds.front()) + "-" + std::to_string(seeds.back()));
}

// a population's flags: one study at a time, every car identified, its seeds outside the evaluation seeds
void check_population(const BenchmarkRequest& a, const std::vector<uint64_t>& seeds) {
  if (!a.drift.empty() && a.population.empty())
    throw InputError("--drift needs --population and --cars (it drifts each car after its commissioning)");
  if (a.cars > 0 && a.population.empty())
    throw InputError("--cars needs --population KEY=W,... (the relative half-widths of the cars' tolerances)");
  if (a.population.empty()) return;
  if (a.cars == 0) throw InputError("--population needs --cars N (the number of cars)");
  if (!a.mismatch.empty() || a.settings.draws > 0 || !a.mismatch_seeds.empty())
    throw InputError(
        "--population: a population's cars are each commissioned; leave out --mismatch, --draws and "
        "--mismatch-seeds (designs kept on the nominal car are the population's NAME@nominal rows)");
  if (a.settings.control.design_model != DesignBasis::Identified)
    throw InputError("--population: each car is designed on its own identification; leave out --design-model " +
                     std::string(design_basis_name(a.settings.control.design_model)) +
                     " (the analytic nominal designs are the NAME@nominal rows)");
  if (!a.settings.preparation.identified_file.empty())
    throw InputError("--population: --identified holds one car's model; each car of a population is identified");
  const uint64_t last =
      a.preparation_seed + kCarSeedStride * static_cast<uint64_t>(a.cars) + kIdentificationSeedOffset + 1;
  if (a.preparation_seed <= seeds.back() && last >= seeds.front())
    throw InputError("--preparation-seed " + std::to_string(a.preparation_seed) + ": with --cars " +
                     std::to_string(a.cars) + " the cars' seeds run to " + std::to_string(last) +
                     " and must lie outside --seeds " + std::to_string(seeds.front()) + "-" +
                     std::to_string(seeds.back()));
}

// the run has plants other than the nominal car (--population, --mismatch, --draws)
bool has_other_plants(const BenchmarkRequest& a) {
  return !a.population.empty() || !a.mismatch.empty() || a.settings.draws > 0;
}

// a load change on the nominal car, with a span after it for its windows and steady state
void check_load_change(const BenchmarkRequest& a) {
  if (a.load_change_s < 0) return;
  if (has_other_plants(a))
    throw InputError(
        "--load-change: every law meets the change on the nominal car; leave out --population, "
        "--mismatch and --draws");
  const double last = a.settings.duration_s - 3 * kChangeWindow_s;
  if (!(a.load_change_s >= a.settings.warmup_s && a.load_change_s <= last))
    throw InputError("--load-change " + number_text(a.load_change_s) +
                     ": must lie in [--warmup, --duration - 3 s] = [" + number_text(a.settings.warmup_s) + ", " +
                     number_text(last) +
                     "] s (the indicators' window, and at least 3 s after the change for its windows)");
}

// an effort sweep runs on the nominal car: one study at a time
void check_effort_sweep(const BenchmarkRequest& a) {
  if (a.effort_sweep == 0) return;
  if (has_other_plants(a))
    throw InputError(
        "--effort-sweep: the curves are of the nominal car; leave out --population, --mismatch and --draws");
}

// the notes, each once in order, each told to `note`
std::vector<std::string> told_once(const std::vector<std::string>& notes,
                                   const std::function<void(const std::string&)>& note) {
  const std::vector<std::string> once = each_once(notes);
  if (note)
    for (const auto& n : once) note(n);
  return once;
}

// a stage's progress, or none
CasesDone open_cases_progress(const BenchmarkHooks& hooks, const std::string& stage) {
  return hooks.cases ? hooks.cases(stage) : CasesDone{};
}

}  // namespace

// a population's default laws: the benchmark's, without the ablations
std::string population_controllers() {
  std::string list;
  for (const auto& e : controller_entries())
    if (e.in_benchmark && !e.ablation) list += (list.empty() ? "" : ",") + e.name;
  return list;
}

BenchmarkPlan plan_benchmark(const BenchmarkRequest& a) {
  const std::vector<uint64_t> seeds = parse_seeds(a.seeds);
  check_preparation_seed(a.preparation_seed, seeds);
  check_population(a, seeds);
  check_effort_sweep(a);
  check_load_change(a);
  const bool population = !a.population.empty();
  std::vector<std::string> names = controller_list(a);
  check_preparation_files(names, a.settings.control, a.settings.preparation, "--controllers");
  ControllerSetup hand = controller_setup(a.settings.control);  // what the files' parts are set on
  for (const TunedPart* part : tuned_parts()) {  // a bad tuned part's file refused before any preparation
    const std::string file = a.settings.preparation.tuned_file(*part);
    if (!file.empty()) part->load(file, hand);
  }
  if (population)  // each commissioned law's twin designed once on the nominal car, beside it
    for (const auto& twin : nominal_design_twins(names))
      names.insert(std::find(names.begin(), names.end(), registry_name(twin)) + 1, twin);
  if (!a.reference.empty() && std::find(names.begin() + 1, names.end(), a.reference) == names.end())
    throw InputError("--reference " + a.reference + ": not one of the controllers this benchmark compares (" +
                     (names.size() > 1 ? list_of(names, 1) : std::string("none but the baseline")) + ")");
  check_steady_window(a.settings.duration_s, a.settings.warmup_s);
  BenchmarkResults r;
  if (a.effort_sweep > 0) {
    r.effort_scales = effort_scales(a.effort_sweep);
    r.effort_rows = effort_rows(names, r.effort_scales);
    r.matched_force_n = a.matched_force_n;
    if (r.effort_rows.empty())
      throw InputError("--effort-sweep: none of --controllers has an effort knob (" + list_of(names, 1) + ")");
  }
  if (a.settings.draws > 0 && a.mismatch.empty())
    throw InputError("--draws needs --mismatch KEY=W,... (the relative half-widths of the perturbed plants)");
  if (!a.mismatch.empty() && a.settings.draws == 0)
    throw InputError("--mismatch needs --draws N (the number of perturbed plants)");
  if (!a.mismatch_seeds.empty() && a.settings.draws == 0)
    throw InputError("--mismatch-seeds needs --mismatch and --draws");
  BenchmarkSettings settings = a.settings;
  if (population) settings.draws = a.cars, settings.commission = true;
  if (!a.drift.empty()) settings.drift = parse_drift(a.drift);
  const MismatchSpec spec = population           ? parse_mismatch(a.population, "--population")
                            : settings.draws > 0 ? parse_mismatch(a.mismatch)
                                                 : MismatchSpec{};
  const std::vector<uint64_t> mismatch_seeds = population           ? seeds
                                               : settings.draws > 0 ? parse_mismatch_seeds(a.mismatch_seeds, seeds)
                                                                    : std::vector<uint64_t>{};
  r.draws = settings.draws;
  r.mismatch_seeds = mismatch_seeds;
  r.population = population;
  if (population) {
    r.population_spec = population_json(a.population, spec, a.cars, seeds, a.preparation_seed);
    if (!a.drift.empty()) r.population_spec["drift"] = drift_json(a.drift, settings.drift);
  } else if (settings.draws > 0)
    r.mismatch = mismatch_json(a.mismatch, spec, settings.draws, mismatch_seeds);
  r.loads = a.loads == "both" ? std::vector<std::string>{"light", "heavy"} : std::vector<std::string>{a.loads};
  r.controllers = names;
  r.baseline = names.front();
  r.paired_reference = a.reference.empty() ? the_controller_where(&ControllerEntry::paper_method).name : a.reference;
  if (r.loads.size() > 1 && !settings.preparation.identified_file.empty())
    throw InputError("--identified holds one car's model: give it with --load light or --load heavy");
  r.seeds = seeds;
  r.design_model = design_basis_name(settings.control.design_model);
  return {std::move(r), std::move(settings), spec, std::move(names)};
}

void run_benchmark(const BenchmarkRequest& a, BenchmarkPlan& plan, const BenchmarkHooks& hooks) {
  BenchmarkResults& r = plan.results;
  const BenchmarkSettings& settings = plan.settings;
  const MismatchSpec& spec = plan.spec;
  const std::vector<std::string>& names = plan.names;
  const std::vector<uint64_t>& seeds = r.seeds;
  const std::vector<uint64_t>& mismatch_seeds = r.mismatch_seeds;
  const bool population = r.population;
  const auto say = [&](const std::string& text) {
    if (hooks.say) hooks.say(text);
  };

  // preparation: once per load, on the preparation seed
  RailOptions prep_rail = preparation_rail(settings.rail);
  prep_rail.seed = a.preparation_seed;
  r.preparation = {{"seed", a.preparation_seed},
                   {"ga_lqr_training_rail_seed", a.preparation_seed + kTrainingSeedOffset},
                   {"ga_seed", a.preparation_seed},
                   {"im_smc_identification_seed", a.preparation_seed + kIdentificationSeedOffset},
                   {"loads", nlohmann::json::object()}};
  std::map<std::string, PreparedLoad> loads;
  for (const auto& load : r.loads) {  // the models one at a time (MuJoCo's XML compiler has one global model)
    CarOptions car = a.car;
    car.load.load = load;
    loads[load].engine = std::make_unique<EngineModel>(load_engine(car));
    if (a.load_change_s >= 0) {  // from then on the other load's car body
      const LoadChange change = load_change_to_other_load(car, a.load_change_s);
      loads[load].load_change = change;
      r.load_change[load] = {{"time_s", change.time_s},
                             {"car_mass_kg", change.mass_kg},
                             {"car_inertia_kgm2", change.inertia_kgm2},
                             {"to", other_load(load)}};
    }
    check_control_rate(settings.control, loads[load].engine->timestep());  // before any preparation
    build_rail(settings.rail, *loads[load].engine, settings.duration_s);   // a bad rail refused before it too
    say("preparing the " + load + " car (m_c " + number_text(std::round(loads[load].engine->parameters().m_c)) +
        " kg) on seed " + std::to_string(a.preparation_seed));
  }
  std::vector<std::string> rows = names;  // the controllers' rows, then an effort sweep's
  rows.insert(rows.end(), r.effort_rows.begin(), r.effort_rows.end());
  prepare_loads(r.loads, settings, rows, prep_rail, loads, hooks.preparation);
  std::vector<std::string> notes;
  for (const auto& load : r.loads)
    for (const auto& name : names)
      for (const auto& n : loads.at(load).prepared.at(name).notes) notes.push_back(n);
  if (!notes.empty()) r.preparation["notes"] = told_once(notes, hooks.note);
  for (const auto& load : r.loads) {
    PreparedLoad& p = loads.at(load);
    r.settings["control"] = control_settings_json(settings.control, *p.engine);
    for (const auto& name : names)
      if (!p.prepared.at(name).report.empty()) r.preparation["loads"][load][name] = p.prepared.at(name).report;
    make_plants(load, settings, spec, p);
  }
  if (population) {
    say("commissioning " + std::to_string(a.cars) + " cars per load (an identification each, " +
        std::to_string(settings.jobs) + " jobs)");
    commission_cars(r.loads, settings, names, prep_rail, loads, open_cases_progress(hooks, "commissioning cars"));
    for (const auto& load : r.loads) r.population_cars[load] = population_cars_json(loads.at(load));
  }
  r.settings["rail"] = settings.rail.spec;
  if (settings.rail.trip)
    r.settings["trip"] = trip_settings_json(*settings.rail.trip);
  else
    r.settings["speed_mps"] = settings.rail.speed_mps;
  r.settings["duration_s"] = settings.duration_s;
  r.settings["window_s"] = {settings.warmup_s, settings.duration_s};

  for (const auto& load : r.loads)
    for (const auto& name : rows)
      for (int draw = 0; draw <= settings.draws; ++draw)
        for (uint64_t s : draw == 0 ? seeds : mismatch_seeds) {
          BenchmarkCase c;
          c.id = static_cast<long>(r.cases.size());
          c.load = load, c.controller = name, c.seed = s, c.draw = draw;
          r.cases.push_back(c);
        }
  say(std::to_string(r.cases.size()) + " cases (" + std::to_string(r.loads.size()) + " loads x " +
      std::to_string(rows.size()) + " controllers x (" + std::to_string(seeds.size()) + " seeds " +
      std::to_string(seeds.front()) + "-" + std::to_string(seeds.back()) + " + " + std::to_string(settings.draws) +
      (population ? " cars" : " perturbed plants") + " x " + std::to_string(mismatch_seeds.size()) + " seeds)), " +
      std::to_string(settings.jobs) + " jobs");
  if (!r.effort_rows.empty())
    say("of them " + std::to_string(r.loads.size() * r.effort_rows.size() * seeds.size()) + " of the effort sweep (" +
        std::to_string(r.effort_rows.size()) + " rows: " + std::to_string(effort_laws(names).size()) + " laws x " +
        std::to_string(r.effort_scales.size()) + " scales of " + list_of(effort_laws(names), 0) + ")");
  run_cases(r.cases, loads, settings, open_cases_progress(hooks, "benchmark cases"));
  std::sort(r.cases.begin(), r.cases.end(), [](const auto& x, const auto& y) { return x.id < y.id; });
  compute_reductions(r);
}

}  // namespace elevsim
