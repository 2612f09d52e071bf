#include "cases/benchmark/benchmark_report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

#include "analysis/seed_statistics.h"
#include "analysis/vibration_metrics.h"
#include "cases/benchmark/benchmark_effort.h"
#include "cases/benchmark/benchmark_load_change.h"
#include "cases/benchmark/benchmark_mismatch.h"
#include "cases/benchmark/benchmark_population.h"
#include "common/number_text.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

namespace {

const char* const kStats[] = {"max", "rms"};

nlohmann::json summary_json(const SampleSummary& s, bool with_std) {
  nlohmann::json j = {{"mean", s.mean}, {"ci95", {s.ci_lo, s.ci_hi}}, {"n", s.n}};
  if (with_std) j["std"] = s.std;
  return j;
}

// the nominal-plant cases of one load and controller, in seed order
std::vector<const BenchmarkCase*> cases_of(const BenchmarkResults& r, const std::string& load,
                                           const std::string& controller) {
  std::vector<const BenchmarkCase*> v;
  for (const auto& c : r.cases)
    if (c.load == load && c.controller == controller && c.draw == 0) v.push_back(&c);
  return v;
}

SeedValues reductions(const std::vector<const BenchmarkCase*>& cases, const char* indicator, const char* stat) {
  SeedValues v;
  for (const auto* c : cases) v.emplace_back(c->seed, c->reduction[indicator][stat].get<double>());
  return v;
}

}  // namespace

bool sustained_oscillation(double late_rms, double passive_late_rms, double saturated_tick_share) {
  return late_rms > passive_late_rms || saturated_tick_share > kOscillationSaturatedShare;
}

void compute_reductions(BenchmarkResults& r) {
  std::map<std::tuple<std::string, int, uint64_t>, const BenchmarkCase*> passive;
  for (const auto& c : r.cases)
    if (c.controller == r.baseline) passive[{c.load, c.draw, c.seed}] = &c;
  for (auto& c : r.cases) {
    c.reduction = nlohmann::json::object();
    if (c.controller == r.baseline && !c.unstable && !c.change.window_rms.empty())  // its own RMS after a load change
      c.load_change = {{"after_rms_m_s2", c.change.after_rms}, {"first_2s_rms_m_s2", c.change.just_after_rms}};
    if (c.controller == r.baseline || c.unstable) continue;
    const auto it = passive.find({c.load, c.draw, c.seed});
    if (it == passive.end())
      throw std::logic_error("benchmark: no " + r.baseline + " case for " + c.load + " draw " + std::to_string(c.draw) +
                             " seed " + std::to_string(c.seed));
    if (it->second->unstable) continue;  // no reference on this plant
    c.oscillating = sustained_oscillation(c.late_rms, it->second->late_rms, c.saturated_tick_share);
    for (const MetricSource* m : centre_of_mass_metrics())
      for (const char* s : kStats) {
        const char* k = m->key;
        const double p = it->second->indicators[k][s].get<double>(), v = c.indicators[k][s].get<double>();
        c.reduction[k][s] = p > 0 ? 100.0 * (1 - v / p) : 0.0;
      }
    if (!c.change.window_rms.empty()) c.load_change = load_change_result(c.change, it->second->change);
  }
}

nlohmann::json benchmark_json(const BenchmarkResults& r) {
  nlohmann::json cases = nlohmann::json::array(), summary, values, paired = nlohmann::json::object();
  for (const auto& c : r.cases) {
    nlohmann::json e = {
        {"load", c.load},
        {"controller", c.controller},
        {"seed", c.seed},
        {"draw", c.draw},
        {"plant", c.plant},
        {"plant_factors", c.plant_factors},
        {"unstable", c.unstable},
        {"saturated_tick_share", c.saturated_tick_share},
        {"design_spectral_radius",
         std::isfinite(c.design_spectral_radius) ? nlohmann::json(c.design_spectral_radius) : nlohmann::json(nullptr)},
        {"late_acceleration_rms_m_s2", c.late_rms},
        {"sustained_oscillation", c.oscillating},
        {"indicators", c.indicators},
        {"reduction_percent", c.reduction}};
    if (c.unstable) e["failure"] = c.failure;
    if (c.design_failed) e["design_failed"] = true;
    if (!c.load_change.empty()) e["load_change"] = c.load_change;
    cases.push_back(std::move(e));
  }
  const std::string& ref = r.paired_reference;
  const bool has_ref = std::find(r.controllers.begin(), r.controllers.end(), ref) != r.controllers.end();
  for (const auto& load : r.loads) {
    const auto ref_cases = has_ref ? cases_of(r, load, ref) : std::vector<const BenchmarkCase*>{};
    for (const auto& name : r.controllers) {
      const auto cs = cases_of(r, load, name);
      for (const MetricSource* m : centre_of_mass_metrics()) {
        const char* ind = m->key;
        for (const char* s : kStats) {
          std::vector<double> v;
          for (const auto* c : cs) v.push_back(c->indicators[ind][s].get<double>());
          values[load][name][ind][s] = summary_json(summarize(v), true);
          if (name == r.baseline) continue;
          v.clear();
          for (const auto& [seed, x] : reductions(cs, ind, s)) v.push_back(x);
          summary[load][name][ind][s] = summary_json(summarize(v), true);
          if (has_ref && name != ref)  // the controller minus the reference, seed by seed
            paired[load][name][ind][s] =
                summary_json(paired_difference(reductions(cs, ind, s), reductions(ref_cases, ind, s)), false);
        }
      }
    }
  }
  nlohmann::json j;
  j["design_model"] = r.design_model;
  // the sensor set every sensor-based controller read (--sensors)
  if (r.settings.contains("control") && r.settings["control"].contains("sensors"))
    j["sensors"] = r.settings["control"]["sensors"];
  j["seeds"] = r.seeds;
  j["loads"] = r.loads;
  j["controllers"] = r.controllers;
  j["baseline"] = r.baseline;
  j["paired_reference"] = r.paired_reference;
  j["preparation"] = r.preparation;
  j["settings"] = r.settings;
  j["cases"] = cases;
  j["summary"] = summary;
  j["summary_values"] = values;
  j["paired_vs_reference"] = paired;
  if (r.population) {
    j["population"] = r.population_spec;
    j["population_summary"] = population_summary(r);
    j["population_cars"] = r.population_cars;
  } else if (r.draws > 0) {
    j["mismatch"] = r.mismatch;
    j["mismatch_summary"] = mismatch_summary(r);
  }
  if (!r.load_change.empty()) {
    j["load_change"] = r.load_change;
    j["load_change_summary"] = load_change_summary(r);
  }
  if (!r.effort_rows.empty()) {
    j["effort_rows"] = r.effort_rows;
    j["effort"] = effort_json(r);
  }
  j["units"] = indicator_units_json();
  j["units"].update(
      {{"fp", "unit^2/Hz (PSD peak)"},
       {"force", "N"},
       {"power_w", "W, mean of sum |u_i v_i| over the window"},
       {"reduction_percent", "%, 100 (1 - controller / passive), passive on the same load, plant (draw) and seed"},
       {"draw",
        "0: the nominal plant, on every seed; 1..N: a perturbed plant (--mismatch), on the mismatch seeds, or car "
        "1..N of a population (--population), on every seed"},
       {"population_summary", kPopulationSummaryUnits},
       {"population_cars",
        "LOAD: per car its draw, plant (SI, as commissioned), drifted_plant (after --drift, what the cases "
        "simulate), plant_factors and commissioning: the identification's seed, order and acceptance fit (%), the "
        "datasheet fit (factors on the drawing, residuals), and the modes (frequency_hz, Hz; zeta, 1) of the "
        "identified model and of the car's analytic model as commissioned"},
       {"plant",
        "the plant simulated, SI: mass_kg, inertia_kgm2, per shoe k1_n_m, k2_n_m, c1_n_s_m, c2_n_s_m, "
        "and actuator_lag_s; the controllers' designs keep the nominal plant (draw 0)"},
       {"plant_factors", "the draw's factors on the nominal values (1: nominal)"},
       {"saturated_tick_share",
        "share (0..1) of the control ticks in the indicator window with a command "
        "|u_i| >= 0.999 u_max on any shoe, before the host's limit"},
       {"design_spectral_radius",
        "spectral radius of the law's loop on its own design model (below 1: stable there; a law above 1 "
        "is refused before it runs); null for a law without a linear design loop"},
       {"late_acceleration_rms_m_s2",
        "m/s^2, RMS of the centre-of-mass acceleration over the last third of the window"},
       {"sustained_oscillation",
        "true when the run did not diverge but its late_acceleration_rms_m_s2 is above the passive car's on the same "
        "plant and seed, or saturated_tick_share is above 0.5; counted as unstable in mismatch_summary"},
       {"mismatch_summary", kMismatchSummaryUnits},
       {"summary",
        "of reduction_percent over the seeds (%): mean, sample std (n - 1), ci95 of the mean by "
        "Student's t with n - 1 degrees of freedom"},
       {"summary_values", "of the indicators over the seeds, in their units; as summary"},
       {"paired_vs_reference",
        "reduction_percent of CONTROLLER minus that of paired_reference (--reference) on the same seed "
        "(percentage points; positive: the controller reduces more); mean and ci95 over the seeds"}});
  if (!r.load_change.empty())
    j["units"].update(
        {{"load_change",
          "LOAD: the car from time_s (s) on: car_mass_kg (kg), car_inertia_kgm2 (kg m^2), to (the load it "
          "becomes); every law keeps its design; in a case: its reductions after the change and recovery time, as "
          "load_change_summary"},
         {"load_change_summary", kLoadChangeUnits}});
  if (!r.effort_rows.empty())
    j["units"].update(
        {{"effort_rows",
          "an effort sweep's rows NAME@effort=K (--effort-sweep): NAME with its effort knob scaled by K, on the "
          "nominal plant and every seed; in cases, not in summary"},
         {"effort", kEffortUnits}});
  return j;
}

std::string benchmark_csv_unit(const std::string& column) {
  const auto ends = [&](const std::string& tail) {
    return column.size() >= tail.size() && column.compare(column.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (column == "load" || column == "controller") return "text";
  if (ends("_reduction_percent")) return "%";
  for (const MetricSource* m : centre_of_mass_metrics())
    if (column.rfind(std::string(m->key) + "_", 0) == 0 && ends(std::string("_") + m->csv_unit)) return m->unit;
  if (ends("_m_s2")) return "m/s^2";
  if (ends("_n")) return "N";
  if (ends("_w")) return "W";
  return "1";  // case, seed, draw, unstable (0/1), saturated_tick_share, the plant factors
}

std::string benchmark_csv(const BenchmarkResults& r) {
  std::string csv = "case,load,controller,seed";
  for (const MetricSource* m : centre_of_mass_metrics())
    for (const char* s : kStats) csv += std::string(",") + m->key + "_" + s + "_" + m->csv_unit;
  for (const MetricSource* m : centre_of_mass_metrics())
    for (const char* s : kStats) csv += std::string(",") + m->key + "_" + s + "_reduction_percent";
  csv += ",force_max_n,force_rms_n,power_w";
  // the floor, where passengers stand: its acceleration and its ride (ISO 18738-1: Wd, A95, max peak-to-peak)
  csv += ",floor_acceleration_max_m_s2,floor_acceleration_rms_m_s2,floor_wd_rms_m_s2,floor_a95_pk_pk_m_s2";
  csv += ",floor_max_pk_pk_m_s2,draw,unstable,saturated_tick_share";
  csv += ",design_spectral_radius,late_acceleration_rms_m_s2,sustained_oscillation";
  for (const auto& p : kPlantParameterInfo) csv += std::string(",") + p.key + "_factor";
  csv += "\n";
  // a comma, then the field (appended apart: GCC 12 misreads "," + a temporary string as an overlap)
  const auto field = [&csv](const std::string& value) {
    csv += ',';
    csv += value;
  };
  const auto number = [](double v) { return number_text(v, 10); };
  for (const auto& c : r.cases) {
    csv += std::to_string(c.id);
    field(c.load);
    field(c.controller);
    field(std::to_string(c.seed));
    const bool has = !c.unstable;  // an unstable run has no indicators: empty fields
    for (const MetricSource* m : centre_of_mass_metrics())
      for (const char* s : kStats) field(has ? number(c.indicators[m->key][s].get<double>()) : std::string());
    for (const MetricSource* m : centre_of_mass_metrics())
      for (const char* s : kStats)
        field(c.reduction.contains(m->key) ? number(c.reduction[m->key][s].get<double>()) : std::string());
    if (has) {
      const auto& f = c.indicators["force"];
      field(number(f["max"].get<double>()));
      field(number(f["rms"].get<double>()));
      field(number(c.indicators["power_w"].get<double>()));
      const auto& a = c.indicators["floor_acceleration"];
      const auto& ride = c.indicators["ride_quality"]["floor"];
      for (const double v : {a["max"].get<double>(), a["rms"].get<double>(), ride["wd_rms"].get<double>(),
                             ride["a95_pk_pk"].get<double>(), ride["max_pk_pk"].get<double>()})
        field(number(v));
    } else {
      csv += ",,,,,,,,";
    }
    field(std::to_string(c.draw));
    field(c.unstable ? "1" : "0");
    field(number(c.saturated_tick_share));
    field(std::isfinite(c.design_spectral_radius) ? number(c.design_spectral_radius) : std::string());
    field(c.unstable ? std::string() : number(c.late_rms));
    field(c.oscillating ? "1" : "0");
    for (const auto& p : kPlantParameterInfo)
      field(c.plant_factors.contains(p.key) ? number(c.plant_factors[p.key].get<double>()) : std::string());
    csv += "\n";
  }
  return csv;
}

}  // namespace elevsim
