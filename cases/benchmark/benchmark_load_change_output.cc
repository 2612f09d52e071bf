// What elevsim benchmark shows of a load change (--load-change, benchmark.json
// "load_change_summary", cases/benchmark/benchmark_load_change.h): per load the laws'
// reductions after the change and their recovery times, as a table, on the
// terminal, and as a figure of each law's reduction in the windows after the
// change (mean over the seeds).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "analysis/gnuplot.h"
#include "cases/benchmark/benchmark_load_change.h"
#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/summary_text.h"
#include "common/number_text.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

// the entry `key` of a summary, "—" when it has none
std::string entry_pm(const nlohmann::json& s, const std::string& key, int digits) {
  return s.contains(key) ? mean_pm(s[key], digits) : "—";
}

}  // namespace

std::string load_change_section(const nlohmann::json& j, const std::string& load,
                                const std::vector<std::string>& figures) {
  if (!j.contains("load_change_summary") || !j["load_change"].contains(load)) return "";
  const auto& c = j["load_change"][load];
  std::string md = "\n### " + load + " car, its load changed at " + number_text(c["time_s"].get<double>()) +
                   " s (`--load-change`): from then on " + number_text(c["car_mass_kg"].get<double>()) + " kg, " +
                   number_text(c["car_inertia_kgm2"].get<double>()) + " kg m² (the " + c["to"].get<std::string>() +
                   " car)\n\n";
  md +=
      "Every law keeps the design it was prepared with. The centre-of-mass acceleration RMS reduction against "
      "the passive car, which meets the same change on the same seed: over everything after the change, over its "
      "first 2 s, and over the last third after it (the steady state). Each case also runs the same law and design "
      "on the changed car from the start, on the same seed: after the change's transient the two runs coincide. "
      "Against it, the excess of the first 2 s's RMS, and the recovery time: the start of the first 1 s window "
      "(windows every 0.1 s) from which every window's RMS stays within 10 % of the reference's (0: the change "
      "does not disturb the law). Mean ± 95 % CI half width over the seeds.\n\n";
  md +=
      "| controller | after the change (%) | its first 2 s (%) | steady after it (%) | first 2 s over the "
      "reference (%) | recovery time (s) |\n|---|---|---|---|---|---|\n";
  for (const auto& name_j : j["controllers"]) {
    const std::string name = name_j.get<std::string>();
    if (!j["load_change_summary"][load].contains(name)) continue;
    const auto& s = j["load_change_summary"][load][name];
    md += "| " + name + " | " + entry_pm(s, "reduction_after_percent", 1) + " | " +
          entry_pm(s, "reduction_first_2s_percent", 1) + " | " + entry_pm(s, "reduction_steady_percent", 1) + " | " +
          entry_pm(s, "first_2s_excess_percent", 1) + " | " + entry_pm(s, "recovery_time_s", 2) + " |\n";
  }
  for (const auto& f : figures)
    if (f == load + "_load_change.png")
      md += "\n![" + load + " car: each law's reduction in the windows after the load change](" + f + ")\n";
  return md;
}

void print_load_change_table(const nlohmann::json& j) {
  if (!j.contains("load_change_summary")) return;
  std::printf(
      "\nafter the load change: acceleration RMS reduction against passive (%%) and recovery time (s), mean ± "
      "95 %% CI half width\n");
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    if (!j["load_change"].contains(load)) continue;
    std::printf("  %s car, at %s s to %s kg\n  %-16s %16s %16s %16s %18s %16s\n", load.c_str(),
                number_text(j["load_change"][load]["time_s"].get<double>()).c_str(),
                number_text(j["load_change"][load]["car_mass_kg"].get<double>()).c_str(), "controller", "after (%)",
                "first 2 s (%)", "steady (%)", "2 s over ref (%)", "recovery (s)");
    for (const auto& name_j : j["controllers"]) {
      const std::string name = name_j.get<std::string>();
      if (!j["load_change_summary"][load].contains(name)) continue;
      const auto& s = j["load_change_summary"][load][name];
      std::printf("  %-16s %16s %16s %16s %18s %16s\n", name.c_str(), entry_pm(s, "reduction_after_percent", 1).c_str(),
                  entry_pm(s, "reduction_first_2s_percent", 1).c_str(),
                  entry_pm(s, "reduction_steady_percent", 1).c_str(), entry_pm(s, "first_2s_excess_percent", 1).c_str(),
                  entry_pm(s, "recovery_time_s", 2).c_str());
    }
  }
}

std::vector<Panel> load_change_panels(const BenchmarkResults& r, const std::string& load,
                                      const std::string& conditions) {
  if (!r.load_change.contains(load)) return {};
  const double t0 = r.load_change[load]["time_s"].get<double>();
  Panel p{"acceleration RMS reduction against " + r.baseline + " in 1 s windows after the load change at " +
              number_text(t0) + " s, " + load + " car, mean over " + std::to_string(r.seeds.size()) + " seeds\n" +
              conditions,
          "start of the window, after the change (s)",
          "acceleration RMS reduction (%)",
          false,
          false,
          std::nullopt,
          {}};
  p.key = "outside right top";
  std::map<uint64_t, const BenchmarkCase*> passive;
  for (const auto& c : r.cases)
    if (c.load == load && c.controller == r.baseline && c.draw == 0 && !c.unstable) passive[c.seed] = &c;
  double lo = 100;
  for (const auto& name : r.controllers) {
    if (name == r.baseline) continue;
    std::vector<double> sum;
    int n = 0;
    for (const auto& c : r.cases) {
      if (c.load != load || c.controller != name || c.draw != 0 || c.unstable || !passive.count(c.seed)) continue;
      const std::vector<double>& pw = passive.at(c.seed)->change.window_rms;
      if (c.change.window_rms.size() != pw.size()) continue;
      sum.resize(pw.size(), 0.0);
      for (size_t k = 0; k < pw.size(); ++k) sum[k] += pw[k] > 0 ? 100 * (1 - c.change.window_rms[k] / pw[k]) : 0;
      ++n;
    }
    if (n == 0) continue;
    Series s{name, {}, {}, "lines", row_colour(name)};
    for (size_t k = 0; k < sum.size(); ++k) {
      s.x.push_back(static_cast<double>(k) * kChangeStep_s);
      s.y.push_back(sum[k] / n);
      lo = std::min(lo, sum[k] / n);
    }
    p.series.push_back(std::move(s));
  }
  if (p.series.empty()) return {};
  p.yrange = std::make_pair(std::max(-100.0, 10 * std::floor(lo / 10) - 5), 100.0);
  return {p};
}

}  // namespace elevsim
