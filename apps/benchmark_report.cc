#include "apps/benchmark_report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

#include "analysis/seed_statistics.h"
#include "apps/benchmark_mismatch.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

const char* const kBenchmarkIndicators[4] = {"acceleration", "displacement", "angle", "angular_acceleration"};

namespace {

const char* const kStats[] = {"max", "rms"};
const char* const kColumnUnits[] = {"m_s2", "m", "rad", "rad_s2"};  // in CSV headers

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

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

}  // namespace

void compute_reductions(BenchmarkResults& r) {
  std::map<std::tuple<std::string, int, uint64_t>, const BenchmarkCase*> passive;
  for (const auto& c : r.cases)
    if (c.controller == r.baseline) passive[{c.load, c.draw, c.seed}] = &c;
  for (auto& c : r.cases) {
    c.reduction = nlohmann::json::object();
    if (c.controller == r.baseline || c.unstable) continue;
    const auto it = passive.find({c.load, c.draw, c.seed});
    if (it == passive.end())
      throw std::logic_error("benchmark: no " + r.baseline + " case for " + c.load + " draw " + std::to_string(c.draw) +
                             " seed " + std::to_string(c.seed));
    if (it->second->unstable) continue;  // no reference on this plant
    for (const char* k : kBenchmarkIndicators)
      for (const char* s : kStats) {
        const double p = it->second->indicators[k][s].get<double>(), v = c.indicators[k][s].get<double>();
        c.reduction[k][s] = p > 0 ? 100.0 * (1 - v / p) : 0.0;
      }
  }
}

nlohmann::json benchmark_json(const BenchmarkResults& r) {
  nlohmann::json cases = nlohmann::json::array(), summary, values, paired = nlohmann::json::object();
  for (const auto& c : r.cases) {
    nlohmann::json e = {{"load", c.load},
                        {"controller", c.controller},
                        {"seed", c.seed},
                        {"draw", c.draw},
                        {"plant", c.plant},
                        {"plant_factors", c.plant_factors},
                        {"unstable", c.unstable},
                        {"saturated_tick_share", c.saturated_tick_share},
                        {"indicators", c.indicators},
                        {"reduction_percent", c.reduction}};
    if (c.unstable) e["failure"] = c.failure;
    cases.push_back(std::move(e));
  }
  const std::string& ref = r.paired_reference;
  const bool has_ref = std::find(r.controllers.begin(), r.controllers.end(), ref) != r.controllers.end();
  for (const auto& load : r.loads) {
    const auto ref_cases = has_ref ? cases_of(r, load, ref) : std::vector<const BenchmarkCase*>{};
    for (const auto& name : r.controllers) {
      const auto cs = cases_of(r, load, name);
      for (int k = 0; k < 4; ++k) {
        const char* ind = kBenchmarkIndicators[k];
        for (const char* s : kStats) {
          std::vector<double> v;
          for (const auto* c : cs) v.push_back(c->indicators[ind][s].get<double>());
          values[load][name][ind][s] = summary_json(summarize(v), true);
          if (name == r.baseline) continue;
          v.clear();
          for (const auto& [seed, x] : reductions(cs, ind, s)) v.push_back(x);
          summary[load][name][ind][s] = summary_json(summarize(v), true);
          if (has_ref && name != ref)  // the reference minus the controller, seed by seed
            paired[load][name][ind][s] =
                summary_json(paired_difference(reductions(ref_cases, ind, s), reductions(cs, ind, s)), false);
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
  j["paired_vs_im_smc"] = paired;
  if (r.draws > 0) {
    j["mismatch"] = r.mismatch;
    j["mismatch_summary"] = mismatch_summary(r);
  }
  j["units"] = {
      {"acceleration", "m/s^2"},
      {"displacement", "m"},
      {"angle", "rad"},
      {"angular_acceleration", "rad/s^2"},
      {"fp", "unit^2/Hz (PSD peak)"},
      {"force", "N"},
      {"power_w", "W, mean of sum |u_i v_i| over the window"},
      {"reduction_percent", "%, 100 (1 - controller / passive), passive on the same load, plant (draw) and seed"},
      {"draw", "0: the nominal plant, on every seed; 1..N: a perturbed plant (--mismatch), on the mismatch seeds"},
      {"plant",
       "the plant simulated, SI: mass_kg, inertia_kgm2, per shoe k1_n_m, k2_n_m, c1_n_s_m, c2_n_s_m, "
       "and actuator_lag_s; the controllers' designs keep the nominal plant (draw 0)"},
      {"plant_factors", "the draw's factors on the nominal values (1: nominal)"},
      {"saturated_tick_share",
       "share (0..1) of the control ticks in the indicator window with a command "
       "|u_i| >= 0.999 u_max on any shoe, before the host's limit"},
      {"mismatch_summary", kMismatchSummaryUnits},
      {"summary",
       "of reduction_percent over the seeds (%): mean, sample std (n - 1), ci95 of the mean by "
       "Student's t with n - 1 degrees of freedom"},
      {"summary_values", "of the indicators over the seeds, in their units; as summary"},
      {"paired_vs_im_smc",
       "reduction_percent of im-smc minus that of CONTROLLER on the same seed (percentage "
       "points; positive: im-smc reduces more); mean and ci95 over the seeds"}};
  return j;
}

std::string benchmark_csv(const BenchmarkResults& r) {
  std::string csv = "case,load,controller,seed";
  for (int k = 0; k < 4; ++k)
    for (const char* s : kStats) csv += std::string(",") + kBenchmarkIndicators[k] + "_" + s + "_" + kColumnUnits[k];
  for (const char* k : kBenchmarkIndicators)
    for (const char* s : kStats) csv += std::string(",") + k + "_" + s + "_reduction_percent";
  csv += ",force_max_n,force_rms_n,power_w,draw,unstable,saturated_tick_share";
  for (const auto& p : kPlantParameterInfo) csv += std::string(",") + p.key + "_factor";
  csv += "\n";
  for (const auto& c : r.cases) {
    csv += std::to_string(c.id) + "," + c.load + "," + c.controller + "," + std::to_string(c.seed);
    const bool has = !c.unstable;  // an unstable run has no indicators: empty fields
    for (const char* k : kBenchmarkIndicators)
      for (const char* s : kStats) csv += "," + (has ? num(c.indicators[k][s].get<double>()) : std::string());
    for (const char* k : kBenchmarkIndicators)
      for (const char* s : kStats)
        csv += "," + (c.reduction.contains(k) ? num(c.reduction[k][s].get<double>()) : std::string());
    if (has) {
      const auto& f = c.indicators["force"];
      csv += "," + num(f["max"].get<double>()) + "," + num(f["rms"].get<double>()) + "," +
             num(c.indicators["power_w"].get<double>());
    } else {
      csv += ",,,";
    }
    csv += "," + std::to_string(c.draw) + "," + (c.unstable ? "1" : "0") + "," + num(c.saturated_tick_share);
    for (const auto& p : kPlantParameterInfo)
      csv += "," + (c.plant_factors.contains(p.key) ? num(c.plant_factors[p.key].get<double>()) : std::string());
    csv += "\n";
  }
  return csv;
}

}  // namespace elevsim
