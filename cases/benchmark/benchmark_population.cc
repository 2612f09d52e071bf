#include "cases/benchmark/benchmark_population.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "analysis/bootstrap.h"
#include "cases/benchmark/benchmark_mismatch.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "controllers/model/design_basis.h"

namespace elevsim {

const char* const kPopulationSummaryUnits =
    "over the cars x seeds of the population (draws 1..N, every evaluation seed) of each load and row, of the "
    "acceleration RMS reduction_percent (%) against passive on the same car and seed: mean (of the runs the engine "
    "did not stop), median, p5 (5th percentile) and worst (minimum), linear between order statistics; a run the "
    "engine stopped ranks below every other and a statistic that falls on or next to one is null; median_ci95 and "
    "p5_ci95: 95 % percentile bootstrap intervals that resample whole cars (2000 resamples, a fixed stream); "
    "paired_vs_reference: the row's reduction minus paired_reference's on the same car and seed (percentage "
    "points, positive: the row reduces more), mean over the pairs where neither run was stopped, with its "
    "bootstrap interval over cars; unstable_share: runs stopped (n_design_failed of them because the law could not "
    "be designed on the car's commissioned model), or in a sustained oscillation (n_oscillating) / n; n: runs with a "
    "stable passive run on their car and seed; n_cars: cars";

std::vector<std::string> nominal_design_twins(const std::vector<std::string>& names) {
  std::vector<std::string> twins;
  for (const auto& n : names) {
    const ControllerEntry& e = controller_entry(n);
    if (needs_identified_model(e, DesignBasis::Identified) && !e.ablation && !e.reference_only)
      twins.push_back(n + kNominalDesignSuffix);
  }
  return twins;
}

ControlOptions nominal_design_control(const std::string& row, const ControlOptions& control) {
  ControlOptions c = control;
  if (controller_entry(registry_name(row)).uses_design_basis) c.design_model = DesignBasis::Analytic;
  return c;
}

std::string row_note(const std::string& row) {
  if (!is_nominal_design(row)) return "";
  return controller_entry(registry_name(row)).uses_design_basis ? "designed once on the nominal car's analytic model"
                                                                : "designed once on the nominal car's identification";
}

PlantPerturbation parse_drift(const std::string& text) {
  std::string keys;
  for (const auto& i : kPlantParameterInfo) keys += std::string(keys.empty() ? "" : ", ") + i.key;
  const std::string usage = "KEY=F,... with KEY in " + keys + " and F a positive factor, e.g. mass=1.5,inertia=1.5";
  PlantPerturbation d;
  parse_plant_values(text, "--drift", usage, "F", [&](int j, double f, const std::string& value) {
    if (!(f > 0) || !std::isfinite(f) || f > 10)
      throw InputError("--drift " + text + ": '" + value + "' for " + kPlantParameterInfo[j].key +
                       " is not a factor in (0, 10]");
    d.factor[j] = f;
  });
  return d;
}

nlohmann::json drift_json(const std::string& text, const PlantPerturbation& drift) {
  nlohmann::json f;
  for (int j = 0; j < kPlantParameters; ++j) f[kPlantParameterInfo[j].key] = drift.factor[j];
  return {{"spec", text},
          {"factors", f},
          {"applied",
           "to every car of the population after its commissioning, on top of its drawn factors: the identification "
           "and the designs saw the car before the drift; the cases simulate it after (their plant); the bound "
           "(lqr-oracle) is designed on the car after it"}};
}

nlohmann::json population_json(const std::string& text, const MismatchSpec& spec, int cars,
                               const std::vector<uint64_t>& seeds, uint64_t preparation_seed) {
  nlohmann::json w = nlohmann::json::object();
  for (int j = 0; j < kPlantParameters; ++j) w[kPlantParameterInfo[j].key] = spec.half_width[j];
  return {{"spec", text},
          {"relative_half_width", w},
          {"cars", cars},
          {"seeds", seeds},
          {"distribution",
           "factor uniform in [1 - w, 1 + w] per parameter, one factor for the four shoes; car k is "
           "draw k of the perturbation rule"},
          {"commissioning",
           "each car identified through the run's sensor set by the run's identification experiment on its own "
           "seed (car k: preparation seed + " +
               std::to_string(kCarSeedStride) +
               " k + 2000, its acceptance run + 1); the drawing's mass, inertia, springs and dampers fitted to that "
               "identification (datasheet_fit) before its model is completed; every identified-basis law designed on "
               "that car's model, with the tuned parts (GA) tuned once on the nominal car; the actuator lag and the "
               "geometry stay the drawing's"},
          {"first_car_seed", preparation_seed + kCarSeedStride},
          {"nominal_design_rows",
           "NAME@nominal: NAME designed once on the nominal car (its analytic model for a law with a design basis, "
           "the nominal car's identification otherwise) and run unchanged on every car"},
          {"bound", "lqr-oracle designed on each car's true model and actuator lag"}};
}

namespace {

const double kMinusInf = -std::numeric_limits<double>::infinity();

nlohmann::json value_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json interval_json(const Interval& i) { return {value_or_null(i.lo), value_or_null(i.hi)}; }

// the bootstrap interval over cars of the q-quantile of the pooled runs
Interval quantile_interval(const std::vector<std::vector<double>>& cars, double q) {
  return percentile_interval(bootstrap_statistics(
      cars, [q](std::vector<double>& v) { return quantile_of(v, q); }, kBootstrapResamples, kBootstrapSeed));
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : s / v.size();
}

}  // namespace

nlohmann::json population_summary(const BenchmarkResults& r) {
  nlohmann::json out = nlohmann::json::object();
  // the value of a run: its reduction, -inf when the engine stopped it; none without a stable passive run
  std::map<std::tuple<std::string, int, uint64_t>, bool> reference;  // passive stable on (load, car, seed)
  for (const auto& c : r.cases)
    if (c.controller == r.baseline && c.draw > 0) reference[{c.load, c.draw, c.seed}] = !c.unstable;
  auto value = [](const BenchmarkCase& c) {
    return c.unstable ? kMinusInf : c.reduction["acceleration"]["rms"].get<double>();
  };
  for (const auto& load : r.loads) {
    std::map<std::pair<int, uint64_t>, double> ref;  // the reference's value by (car, seed)
    for (const auto& c : r.cases)
      if (c.load == load && c.controller == r.paired_reference && c.draw > 0 &&
          reference.count({c.load, c.draw, c.seed}) && reference.at({c.load, c.draw, c.seed}))
        ref[{c.draw, c.seed}] = value(c);
    for (const auto& name : r.controllers) {
      if (name == r.baseline) continue;
      std::map<int, std::vector<double>> by_car, diffs_by_car;
      std::vector<double> all, stable;
      int n = 0, unstable = 0, oscillating = 0, design_failed = 0, pairs = 0;
      for (const auto& c : r.cases) {
        if (c.load != load || c.controller != name || c.draw == 0) continue;
        const auto it = reference.find({c.load, c.draw, c.seed});
        if (it == reference.end() || !it->second) continue;
        ++n;
        if (c.unstable || c.oscillating) ++unstable;
        if (c.oscillating) ++oscillating;
        if (c.design_failed) ++design_failed;
        const double v = value(c);
        by_car[c.draw].push_back(v);
        all.push_back(v);
        if (std::isfinite(v)) stable.push_back(v);
        const auto rv = ref.find({c.draw, c.seed});
        if (name != r.paired_reference && rv != ref.end() && std::isfinite(v) && std::isfinite(rv->second)) {
          diffs_by_car[c.draw].push_back(v - rv->second);
          ++pairs;
        }
      }
      if (n == 0) continue;
      std::vector<std::vector<double>> cars, diffs;
      for (auto& [k, v] : by_car) cars.push_back(std::move(v));
      for (auto& [k, v] : diffs_by_car) diffs.push_back(std::move(v));
      nlohmann::json s = {{"mean", value_or_null(mean_of(stable))},
                          {"median", value_or_null(quantile_of(all, 0.5))},
                          {"median_ci95", interval_json(quantile_interval(cars, 0.5))},
                          {"p5", value_or_null(quantile_of(all, 0.05))},
                          {"p5_ci95", interval_json(quantile_interval(cars, 0.05))},
                          {"worst", value_or_null(quantile_of(all, 0.0))},
                          {"unstable_share", static_cast<double>(unstable) / n},
                          {"n", n},
                          {"n_unstable", unstable},
                          {"n_oscillating", oscillating},
                          {"n_design_failed", design_failed},
                          {"n_cars", static_cast<int>(cars.size())}};
      if (!diffs.empty()) {
        std::vector<double> pooled;
        for (const auto& d : diffs) pooled.insert(pooled.end(), d.begin(), d.end());
        const Interval i = percentile_interval(bootstrap_statistics(
            diffs, [](std::vector<double>& v) { return mean_of(v); }, kBootstrapResamples, kBootstrapSeed));
        s["paired_vs_reference"] = {{"mean", mean_of(pooled)}, {"ci95", interval_json(i)}, {"n", pairs}};
      }
      out[load][name] = s;
    }
  }
  return out;
}

}  // namespace elevsim
