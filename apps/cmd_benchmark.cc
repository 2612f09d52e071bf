// elevsim benchmark: every controller on the same evaluation seeds (rail and
// sensor noise), light and heavy car, and every number with its spread over
// the seeds. The controllers are prepared (GA-LQR tuning, IM-SMC
// identification) once per load, on a preparation seed that is never an
// evaluation seed. With --mismatch and --draws, the same controllers also run
// on perturbed plants (cases/benchmark_mismatch.h).
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "analysis/atomic_output.h"
#include "analysis/vibration_metrics.h"
#include "apps/benchmark_output.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "apps/table_output.h"
#include "cases/benchmark_effort.h"
#include "cases/benchmark_load_change.h"
#include "cases/benchmark_mismatch.h"
#include "cases/benchmark_population.h"
#include "cases/benchmark_runner.h"
#include "cases/case_pipeline.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

namespace {

struct BenchmarkArgs {
  CarOptions car;
  std::string loads = "both";
  BenchmarkSettings settings;  // the control, rail, preparation files, record, jobs and draws of every case
  std::string controllers = controller_list_where(&ControllerEntry::in_benchmark);
  std::string seeds = "1-20";
  // --reference: the paired differences are each controller minus it; empty: the paper's law, when it runs
  std::string reference;
  uint64_t preparation_seed = 1000000;
  std::string trip;  // --trip: every case a whole trip through the shaft
  std::string out = "elevsim-benchmark";
  bool overwrite = false;                           // --overwrite: replace a results folder (file) that --out names
  std::string mismatch;                             // --mismatch KEY=W,...
  std::string mismatch_seeds;                       // --mismatch-seeds A[-B]
  std::string format = "csv";                       // --format: benchmark.csv or benchmark.mat
  std::string population;                           // --population KEY=W,...: a commissioned population of cars
  int cars = 0;                                     // --cars N
  std::string drift;                                // --drift KEY=F,...: every car after its commissioning
  int effort_sweep = 0;                             // --effort-sweep N: each law's effort knob over N scales
  double matched_force_n = kDefaultMatchedForce_n;  // --matched-force F (N RMS per shoe)
  double load_change_s = -1;                        // --load-change T (s): the other load from T on; < 0: none
};

// a population's default laws: the benchmark's, without the ablations
std::string population_controllers() {
  std::string list;
  for (const auto& e : controller_entries())
    if (e.in_benchmark && !e.ablation) list += (list.empty() ? "" : ",") + e.name;
  return list;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ',')) v.push_back(x);
  return v;
}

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
std::vector<std::string> controller_list(const BenchmarkArgs& a) {
  std::vector<std::string> names;
  for (const auto& n : split(a.controllers)) {
    if (!is_controller(n))
      throw InputError("--controllers: unknown controller '" + n + "' (see elevsim benchmark --help)");
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  if (names.empty()) throw InputError("--controllers: name at least one controller");
  check_controller_flags(names, a.settings.control, "--controllers");
  const std::vector<std::string> baseline = controllers_where(&ControllerEntry::baseline);
  std::erase_if(names, [](const std::string& n) { return controller_entry(n).baseline; });
  names.insert(names.begin(), baseline.begin(), baseline.end());
  return names;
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
void check_population(const BenchmarkArgs& a, const std::vector<uint64_t>& seeds) {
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
  if (design_basis(a.settings.control) != DesignBasis::Identified)
    throw InputError("--population: each car is designed on its own identification; leave out --design-model " +
                     a.settings.control.design_model + " (the analytic nominal designs are the NAME@nominal rows)");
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
bool has_other_plants(const BenchmarkArgs& a) {
  return !a.population.empty() || !a.mismatch.empty() || a.settings.draws > 0;
}

// a load change on the nominal car, with a span after it for its windows and steady state
void check_load_change(const BenchmarkArgs& a) {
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
void check_effort_sweep(const BenchmarkArgs& a) {
  if (a.effort_sweep == 0) return;
  if (has_other_plants(a))
    throw InputError(
        "--effort-sweep: the curves are of the nominal car; leave out --population, --mismatch and --draws");
}

int run(const BenchmarkArgs& a) {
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
  r.design_model = design_basis_name(design_basis(settings.control));
  OutputFolder out(a.out, a.overwrite);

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
      CarOptions other = car;
      other.load.load = load == "light" ? "heavy" : "light";
      const EngineModel to = load_engine(other);
      loads[load].load_change = {a.load_change_s, to.parameters().m_c, to.parameters().I_c};
      r.load_change[load] = {{"time_s", a.load_change_s},
                             {"car_mass_kg", to.parameters().m_c},
                             {"car_inertia_kgm2", to.parameters().I_c},
                             {"to", other.load.load}};
    }
    check_control_rate(settings.control, loads[load].engine->timestep());  // before any preparation
    build_rail(settings.rail, *loads[load].engine, settings.duration_s);   // a bad rail refused before it too
    std::printf("elevsim benchmark: preparing the %s car (m_c %.0f kg) on seed %lu\n", load.c_str(),
                loads[load].engine->parameters().m_c, (unsigned long)a.preparation_seed);
  }
  std::fflush(stdout);
  std::vector<std::string> rows = names;  // the controllers' rows, then an effort sweep's
  rows.insert(rows.end(), r.effort_rows.begin(), r.effort_rows.end());
  prepare_loads(r.loads, settings, rows, prep_rail, loads, progress_bars());
  std::vector<std::string> notes;
  for (const auto& load : r.loads)
    for (const auto& name : names)
      for (const auto& n : loads.at(load).prepared.at(name).notes) notes.push_back(n);
  if (!notes.empty()) r.preparation["notes"] = print_notes(notes);
  for (const auto& load : r.loads) {
    PreparedLoad& p = loads.at(load);
    r.settings["control"] = control_settings_json(settings.control, *p.engine);
    for (const auto& name : names)
      if (!p.prepared.at(name).report.empty()) r.preparation["loads"][load][name] = p.prepared.at(name).report;
    make_plants(load, settings, spec, p);
  }
  if (population) {
    std::printf("elevsim benchmark: commissioning %d cars per load (an identification each, %d jobs)\n", a.cars,
                settings.jobs);
    std::fflush(stdout);
    ProgressBar cars("commissioning cars");
    commission_cars(r.loads, settings, names, prep_rail, loads, [&](size_t finished, size_t total) {
      cars.set_label("commissioning cars " + std::to_string(finished) + "/" + std::to_string(total));
      cars.update(static_cast<double>(finished) / total);
    });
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
  std::printf(
      "elevsim benchmark: %zu cases (%zu loads x %zu controllers x (%zu seeds %lu-%lu + %d %s x %zu seeds)), "
      "%d jobs\n",
      r.cases.size(), r.loads.size(), rows.size(), seeds.size(), (unsigned long)seeds.front(),
      (unsigned long)seeds.back(), settings.draws, population ? "cars" : "perturbed plants", mismatch_seeds.size(),
      settings.jobs);
  if (!r.effort_rows.empty())
    std::printf("elevsim benchmark: of them %zu of the effort sweep (%zu rows: %zu laws x %zu scales of %s)\n",
                r.loads.size() * r.effort_rows.size() * seeds.size(), r.effort_rows.size(), effort_laws(names).size(),
                r.effort_scales.size(), list_of(effort_laws(names), 0).c_str());
  std::fflush(stdout);
  ProgressBar bar("benchmark cases");
  run_cases(r.cases, loads, settings, [&](size_t finished, size_t total) {
    bar.set_label("benchmark cases " + std::to_string(finished) + "/" + std::to_string(total));
    bar.update(static_cast<double>(finished) / total);
  });
  std::sort(r.cases.begin(), r.cases.end(), [](const auto& x, const auto& y) { return x.id < y.id; });
  compute_reductions(r);

  const nlohmann::json j = benchmark_json(r);
  const std::vector<std::string> figures = plot_benchmark(r, j, out);
  if (figures.empty() && names.size() > 1) std::fprintf(stderr, "elevsim: gnuplot not found: PNG figures skipped\n");
  write_file_atomically(out.staged("benchmark.json"), j.dump(2) + "\n");
  const std::string table = write_csv_table(a.format, out, "benchmark", benchmark_csv(r), benchmark_csv_unit);
  write_file_atomically(out.staged("report.md"), benchmark_markdown(j, figures, table));
  out.commit();
  print_benchmark_table(j);
  std::string written = "benchmark.json, " + table + ", report.md";
  for (const auto& f : figures) written += ", " + f;
  std::printf("wrote %s/{%s}\n", a.out.c_str(), written.c_str());
  return 0;
}

}  // namespace

Command add_benchmark_command(CLI::App& app) {
  auto a = std::make_shared<BenchmarkArgs>();
  CLI::App* sub = app.add_subcommand(
      "benchmark",
      "every controller on the same evaluation seeds, light and heavy car; mean, std and 95 % CI over "
      "the seeds of each reduction against passive, and paired differences against a reference (--reference); writes "
      "DIR/benchmark.json, benchmark.csv, report.md and PNG figures");
  sub->add_option("--load", a->loads, "light, heavy or both")
      ->check(CLI::IsMember({"light", "heavy", "both"}))
      ->capture_default_str();
  sub->add_option("--mjcf", a->car.mjcf, "MJCF file of a car with the structure of models/car.xml");
  sub->add_option("--force-limit", a->car.load.force_limit_n, "force limit of each guide-shoe actuator (N)")
      ->check(positive("N"));
  sub->add_option("--rail", a->settings.rail.spec, kRailHelp)->capture_default_str();
  sub->add_option("--speed", a->settings.rail.speed_mps, "car speed along the rails (m/s, at most 30)")
      ->check(within(1e-3, kMaxCarSpeed_mps, "m/s"))
      ->capture_default_str();
  add_trip_option(*sub, a->trip);
  add_control_options(*sub, a->settings.control);
  sub->add_option("--controllers", a->controllers,
                  "comma-separated controllers (passive is always in); " + controller_help())
      ->capture_default_str();
  sub->add_option("--seeds", a->seeds, "evaluation seeds A-B (rail and sensor noise), A < B")->capture_default_str();
  sub->add_option("--reference", a->reference,
                  "the controller the paired differences are against: each controller's reduction minus its, "
                  "seed by seed (percentage points, > 0: the controller reduces more); one of --controllers "
                  "(default: " +
                      the_controller_where(&ControllerEntry::paper_method).name + ", the paper's law, when it runs)");
  sub->add_option("--preparation-seed", a->preparation_seed,
                  "seed of the preparation, once per load: GA-LQR trains on seed + 1000 and IM-SMC identifies on "
                  "seed + 2000; none of the three may be an evaluation seed")
      ->check(seed_value())
      ->capture_default_str();
  add_preparation_file_options(*sub, a->settings.preparation, ", one load's model with --load light or heavy",
                               ", for every load");
  sub->add_option("--jobs", a->settings.jobs, "parallel cases (default: the number of hardware threads)")
      ->check(whole_within(1, 4096))
      ->capture_default_str();
  sub->add_option("--duration", a->settings.duration_s, "simulated time per case (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--warmup", a->settings.warmup_s, "start of each record left out of the indicators (s)")
      ->check(non_negative("s"))
      ->capture_default_str();
  sub->add_option("--mismatch", a->mismatch,
                  "plant mismatch: KEY=W,... relative half-widths W in [0, 1) of uniform factors on the car mass, "
                  "tilt inertia, shoe spring k1 (N/m) and damping c1 (N s/m), rail contact k2 (N/m) and c2 "
                  "(N s/m), actuator lag (s): keys mass, inertia, k1, k2, c1, c2, lag, e.g. "
                  "mass=0.3,inertia=0.3,k1=0.2,k2=0.3,c1=0.5,c2=0.5,lag=0.5; the designs keep the nominal plant; "
                  "needs --draws");
  sub->add_option("--draws", a->settings.draws,
                  "number of perturbed plants per load (the same for every controller, drawn from a fixed rule of "
                  "the draw and the load); default: none")
      ->check(whole_within(1, 10000));
  sub->add_option("--mismatch-seeds", a->mismatch_seeds,
                  "evaluation seeds of each perturbed plant, A or A-B within --seeds (default: the first of "
                  "--seeds)");
  sub->add_option("--population", a->population,
                  "a population of cars, each commissioned: KEY=W,... relative half-widths W in [0, 1) of the cars' "
                  "tolerances, keys as --mismatch, e.g. mass=0.15,inertia=0.15,k1=0.15,k2=0.2,c1=0.3,c2=0.3,lag=0.2; "
                  "each car identified through the sensors on its own seed, its drawing's masses, springs and "
                  "dampers fitted to that identification, and every identified-basis law designed on it, beside each "
                  "such law designed once on the nominal car (NAME@nominal); every law on every "
                  "car over --seeds; needs --cars; default --controllers: the benchmark's without the ablations");
  sub->add_option("--cars", a->cars, "number of cars of --population per load")->check(whole_within(1, kMaxCars));
  sub->add_option("--drift", a->drift,
                  "in-service drift of every car of --population after its commissioning, without a new "
                  "identification: KEY=F,... factors F > 0 on the keys of --mismatch, e.g. mass=1.5,inertia=1.5 "
                  "(the light car loaded to the heavy car's 3000 kg), k2=0.7,c2=0.7 (worn rollers), lag=1.2 (an "
                  "aged actuator)");
  sub->add_option("--effort-sweep", a->effort_sweep,
                  "equal effort: each law with an effort knob also runs with it scaled by N factors k from " +
                      number_text(kEffortScaleMin) + " to " + number_text(kEffortScaleMax) +
                      ", geometric (rows NAME@effort=K; LQR-based laws: the control weight r / k^2; im-smc, ga-smc: "
                      "the force weight mu / k^4, below k = 1 from at least 1e-3; skyhook: its gains x k), on the "
                      "nominal car and every seed; per law "
                      "the curve of the acceleration RMS reduction against the RMS force per shoe and the mean "
                      "actuator power, and its reduction at --matched-force; default: none")
      ->check(whole_within(2, kMaxEffortScales));
  sub->add_option("--matched-force", a->matched_force_n,
                  "the RMS force per shoe (N) at which --effort-sweep compares the laws, interpolated on each "
                  "seed's curve")
      ->check(positive("N"))
      ->capture_default_str();
  sub->add_option("--load-change", a->load_change_s,
                  "time (s) at which every run's car takes on the rated load (--load light: the heavy car's mass and "
                  "inertia) or loses it (heavy), every law keeping its design; per law the acceleration RMS "
                  "reduction after the change, over its first 2 s and in the steady state after it, and the time "
                  "(s) to come within 10 % of the same law run on the changed car from the start (every case runs "
                  "twice); in [--warmup, --duration - 3 s]")
      ->check(non_negative("s"));
  add_format_option(*sub, a->format, "the table of every case (benchmark.csv or benchmark.mat)");
  sub->add_option("--out", a->out, "output folder")->capture_default_str();
  sub->add_flag("--overwrite", a->overwrite, "replace the output if it exists (only a results folder of elevsim)");
  return {sub, [a, sub] {
            if (!a->population.empty() && sub->count("--controllers") == 0) a->controllers = population_controllers();
            if (sub->count("--matched-force") > 0 && a->effort_sweep == 0)
              throw InputError("--matched-force needs --effort-sweep N (the curves it interpolates on)");
            CaseDescription d;  // the trip's rail, duration and warm-up, as every command reads --trip
            d.rail = a->settings.rail;
            d.duration_s = a->settings.duration_s;
            d.warmup_s = a->settings.warmup_s;
            apply_trip_option(*sub, a->trip, d);
            a->settings.rail = d.rail;
            a->settings.duration_s = d.duration_s;
            a->settings.warmup_s = d.warmup_s;
            return run(*a);
          }};
}

}  // namespace elevsim
