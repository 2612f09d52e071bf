// elevsim compare: every controller on the same rail excitation, light and
// heavy car; the paper's Tables 3-5 and Figs. 7-15. The full-state LQR on the
// true model (lqr-oracle, a reference) is always in the table.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "analysis/atomic_output.h"
#include "analysis/vibration_metrics.h"
#include "apps/commands.h"
#include "apps/common_options.h"
#include "apps/flag_checks.h"
#include "apps/progress_bar.h"
#include "cases/case_pipeline.h"
#include "cases/compare_figures.h"
#include "cases/compare_study.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

struct CompareArgs {
  CaseDescription
      description;  // every case's car, rail, control, preparation and duration; the load and controller vary
  std::string loads = "both";
  std::string controllers = controller_list_where(&ControllerEntry::in_compare);
  std::string out = "elevsim-compare";
  bool overwrite = false;  // --overwrite: replace a results folder (file) that --out names
  std::string trip;        // --trip: every case a whole trip through the shaft
};

void print_table(const std::string& load, const std::vector<ComparedCase>& cases, const nlohmann::json& red,
                 int number) {
  std::printf("\nTable %d: %s car, indicators at the centre of mass (value and reduction against passive)\n", number,
              load.c_str());
  std::printf("  %-32s %-5s", "indicator", "");
  for (const auto& c : cases) std::printf(" %20s", c.controller.c_str());
  std::printf("\n");
  for (const MetricSource* m : centre_of_mass_metrics()) {
    for (const char* stat : {"max", "rms", "fp"}) {
      std::printf("  %-32s %-5s", (std::string(m->key) + " (" + m->unit + ")").c_str(), stat);
      for (const auto& c : cases) {
        const double v = c.row[m->key][stat].get<double>();
        if (controller_entry(c.controller).baseline)
          std::printf(" %20.4g", v);
        else
          std::printf(" %11.4g (%5.1f%%)", v, red[c.controller][m->key][stat].get<double>());
      }
      std::printf("\n");
    }
  }
  std::printf("  %-32s %-5s", "force (N)", "max");
  for (const auto& c : cases) std::printf(" %20.1f", c.row["force"]["max"].get<double>());
  std::printf("\n  %-32s %-5s", "power (W)", "mean");
  for (const auto& c : cases) std::printf(" %20.2f", c.row["power_w"].get<double>());
  std::printf("\n");
}

// --controllers: known, each once, checked against the flags and files given;
// the baseline first (the reductions are against it), the references last
std::vector<std::string> compared_controllers(const CompareArgs& a) {
  const CaseDescription& base = a.description;
  std::vector<std::string> names = known_controllers(a.controllers, "--controllers", "compare");
  check_controller_flags(names, base.control, "--controllers");
  check_preparation_files(names, base.control, base.preparation, "--controllers");
  names = with_baseline_first(std::move(names));
  for (const auto& r : controllers_where(&ControllerEntry::reference_only))
    if (std::find(names.begin(), names.end(), r) == names.end()) names.push_back(r);
  return names;
}

// Table 5: the reductions side by side, every load
void print_table5(const std::vector<std::string>& names, const std::vector<std::string>& loads,
                  const nlohmann::json& reduction) {
  std::printf("\nTable 5: reduction of the centre-of-mass acceleration against passive (%%, Max / RMS)\n");
  std::printf("  %-14s", "controller");
  for (const auto& load : loads) std::printf(" %22s", (load + " car").c_str());
  std::printf("\n");
  for (const auto& name : names) {
    if (controller_entry(name).baseline) continue;
    std::printf("  %-14s", name.c_str());
    for (const auto& load : loads) {
      const auto& r = reduction[load][name]["acceleration"];
      std::printf(" %10.1f / %9.1f", r["max"].get<double>(), r["rms"].get<double>());
    }
    std::printf("\n");
  }
}

// each load's car, loaded one at a time (MuJoCo's XML compiler has one global
// model), with its opening line; `control_settings`: the rating, the same at every load
std::vector<LoadCars> load_cars(const CompareArgs& a, const std::vector<std::string>& loads,
                                nlohmann::json& control_settings) {
  std::vector<LoadCars> cars;
  for (const auto& load : loads) {
    CaseDescription d = a.description;
    d.car.load.load = load;
    cars.push_back({load, std::make_unique<EngineModel>(load_engine(d.car)), {}, nlohmann::json(), {}});
    control_settings = control_settings_json(d.control, *cars.back().engine);
    std::printf("elevsim compare: %s car (m_c %.0f kg), rail %s, seed %lu\n", load.c_str(),
                cars.back().engine->parameters().m_c, describe_case_rail(*cars.back().engine, d).c_str(),
                (unsigned long)a.description.rail.seed);
  }
  std::fflush(stdout);
  return cars;
}

int run(const CompareArgs& a) {
  const CaseDescription& base = a.description;  // what every case shares
  std::vector<std::string> loads;
  if (a.loads == "both")
    loads = {"light", "heavy"};
  else
    loads = {a.loads};
  const std::vector<std::string> names = compared_controllers(a);
  check_steady_window(base.duration_s, base.warmup_s);
  if (loads.size() > 1 && !base.preparation.identified_file.empty())
    throw InputError("--identified holds one car's model: give it with --load light or --load heavy");
  OutputFolder out(a.out, a.overwrite);
  MetricsOptions mo;
  mo.warmup_s = base.warmup_s;

  nlohmann::json control_settings, reduction;
  std::vector<LoadCars> cars = load_cars(a, loads, control_settings);
  CompareHooks hooks;
  hooks.each_case = [](const std::string& label) { return progress_bar_hooks(label); };
  hooks.notes = [](const std::vector<std::string>& notes) { print_notes(notes); };
  run_loads(a.description, names, cars, hooks);
  bool drawn = true;  // false: gnuplot not found
  for (LoadCars& car : cars) {
    reduction[car.load] = reductions(car.cases);
    print_table(car.load, car.cases, reduction[car.load], car.load == "light" ? 3 : 4);
    drawn = drawn && plot_indicators(car.load, car.cases, mo, conditions_text(base.control, base.rail), out);
  }
  if (!drawn) std::cerr << "elevsim: gnuplot not found: PNG figures skipped\n";
  print_table5(names, loads, reduction);
  write_file_atomically(out.staged("comparison.json"),
                        comparison_json(base, cars, reduction, control_settings).dump(2) + "\n");
  out.commit();
  std::printf("wrote %s/{comparison.json, <load>_<indicator>.png}\n", a.out.c_str());
  return 0;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "passive, GA-LQR, IM-SMC (and the lqr-oracle reference) on the same rail, light and heavy car; "
      "writes DIR/comparison.json and PNG figures, prints Tables 3-5");
  sub->add_option("--load", a->loads, "light, heavy or both")
      ->check(CLI::IsMember({"light", "heavy", "both"}))
      ->capture_default_str();
  sub->add_option("--mjcf", a->description.car.mjcf, "MJCF file of a car with the structure of models/car.xml");
  sub->add_option("--force-limit", a->description.car.load.force_limit_n, "force limit of each guide-shoe actuator (N)")
      ->check(positive("N"));
  add_rail_options(*sub, a->description.rail);
  add_trip_option(*sub, a->trip);
  add_control_options(*sub, a->description.control);
  sub->add_option("--controllers", a->controllers,
                  "comma-separated controllers (passive and lqr-oracle are always in); " + controller_help())
      ->capture_default_str();
  sub->add_option("--duration", a->description.duration_s, "simulated time per case (s)")
      ->check(positive("s"))
      ->capture_default_str();
  sub->add_option("--warmup", a->description.warmup_s, "start of each record left out of the indicators (s)")
      ->capture_default_str();
  add_preparation_file_options(*sub, a->description.preparation, ", one load's model with --load light or heavy");
  add_output_options(*sub, a->out, a->overwrite);
  return {sub, [a, sub] {
            apply_trip_option(*sub, a->trip, a->description);
            return run(*a);
          }};
}

}  // namespace elevsim
