// report.md and the terminal table of elevsim benchmark, from benchmark.json
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/seed_statistics.h"
#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/benchmark_population.h"
#include "cases/benchmark/summary_text.h"
#include "common/number_text.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

// "mean ± half width" of a {mean, ci95} entry, with `digits` after the point
// (significant digits when `general`)
std::string pm(const nlohmann::json& s, int digits, bool general = false, bool sign = false) {
  if (!general) return mean_pm(s, digits, sign);
  const double mean = s["mean"].get<double>();
  const double half = 0.5 * (s["ci95"][1].get<double>() - s["ci95"][0].get<double>());
  char b[96];
  std::snprintf(b, sizeof b, "%.*g ± %.*g", digits, mean, 2, half);
  return b;
}

std::string cell(const nlohmann::json& j, const std::string& a, const std::string& b, const char* stat, int digits,
                 bool sign = false) {
  if (!j.contains(a) || !j[a].contains(b)) return "—";
  return pm(j[a][b]["acceleration"][stat], digits, false, sign);
}

bool is_mismatch_figure(const std::string& f) {
  const std::string tail = "_mismatch.png";
  return f.size() >= tail.size() && f.compare(f.size() - tail.size(), tail.size(), tail) == 0;
}

// a reduction statistic of mismatch_summary (%), "unstable" when null
std::string stat_text(const nlohmann::json& s) {
  if (s.is_null()) return "unstable";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", s.get<double>());
  return b;
}

std::string share_text(double share) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", 100 * share);
  return b;
}

std::string list_text(const nlohmann::json& a) {
  std::string t;
  for (const auto& v : a) t += (t.empty() ? "" : ", ") + std::to_string(v.get<uint64_t>());
  return t;
}

std::string seed_range(const nlohmann::json& j) {
  const auto& s = j["seeds"];
  return std::to_string(s.front().get<uint64_t>()) + "–" + std::to_string(s.back().get<uint64_t>());
}

// the RMS reduction of the centre-of-mass acceleration of one controller, per
// seed, on the nominal plant (%)
SeedValues rms_reductions(const nlohmann::json& j, const std::string& load, const std::string& controller) {
  SeedValues v;
  for (const auto& c : j["cases"])
    if (c["load"] == load && c["controller"] == controller && c["draw"] == 0 &&
        c["reduction_percent"].contains("acceleration"))
      v.emplace_back(c["seed"].get<uint64_t>(), c["reduction_percent"]["acceleration"]["rms"].get<double>());
  return v;
}

// The answer first: among the laws a car can run (not a reference that reads
// the true state, not an ablation), the one with the highest mean RMS
// reduction, its reduction, and its lead over the runner-up paired by seed.
std::string leading_law(const nlohmann::json& j, const std::string& load) {
  std::vector<std::pair<double, std::string>> laws;
  for (const auto& c : j["controllers"]) {
    const std::string name = c.get<std::string>();
    if (name == j["baseline"] || !is_controller(name)) continue;
    const ControllerEntry& e = controller_entry(name);
    if (e.reference_only || e.ablation) continue;
    const auto& s = j["summary"][load];
    if (!s.contains(name)) continue;
    laws.emplace_back(s[name]["acceleration"]["rms"]["mean"].get<double>(), name);
  }
  if (laws.empty()) return "";
  std::sort(laws.rbegin(), laws.rend());
  const auto& best = j["summary"][load][laws[0].second]["acceleration"]["rms"];
  std::string md = "**" + load + " car: `" + laws[0].second +
                   "` reduces the RMS of the centre-of-mass acceleration most**, " + pm(best, 1) + " % against passive";
  if (laws.size() > 1 && j["seeds"].size() > 1) {
    try {
      const SampleSummary d =
          paired_difference(rms_reductions(j, load, laws[0].second), rms_reductions(j, load, laws[1].second));
      char lead[64];
      std::snprintf(lead, sizeof lead, "%.1f ± %.1f", d.mean, d.half_width());
      md += std::string(", ") + lead + " points ahead of `" + laws[1].second + "` (paired by seed, 95 % CI" +
            (d.ci_lo > 0 ? "" : ": the interval holds zero, the two are not told apart on these seeds") + ")";
    } catch (const std::invalid_argument&) {  // seeds that do not pair: the means alone
    }
  }
  return md + ".\n\n";
}

// the floor, where passengers stand (ISO 18738-1): per controller on the nominal
// plant, the mean ± CI half width over the seeds of its acceleration RMS, Wd
// RMS, A95 and max peak-to-peak (m/s^2); lower is better; the law with the
// lowest Wd RMS named
std::string floor_table(const nlohmann::json& j, const std::string& load) {
  struct Column {
    const char* head;
    const char* indicator;  // in the case's indicators: floor_acceleration.rms, or ride_quality.floor.KEY
    const char* key;
  };
  const Column cols[] = {{"acceleration RMS", "floor_acceleration", "rms"},
                         {"Wd RMS", "ride_quality", "wd_rms"},
                         {"A95 pk-pk", "ride_quality", "a95_pk_pk"},
                         {"max pk-pk", "ride_quality", "max_pk_pk"}};
  const auto value = [](const nlohmann::json& ind, const Column& c) {
    return std::string(c.indicator) == "floor_acceleration" ? ind["floor_acceleration"][c.key].get<double>()
                                                            : ind["ride_quality"]["floor"][c.key].get<double>();
  };
  std::string md = "\n### " + load +
                   " car: the floor, where passengers stand (ISO 18738-1, m/s², mean ± 95 % CI half width; lower is "
                   "better)\n\n| controller |";
  for (const auto& c : cols) md += std::string(" ") + c.head + " |";
  md += "\n|---|---|---|---|---|\n";
  std::string best;
  double best_wd = 0;
  for (const auto& name_j : j["controllers"]) {
    const std::string name = name_j.get<std::string>();
    std::vector<std::vector<double>> v(std::size(cols));
    for (const auto& cs : j["cases"])
      if (cs["load"] == load && cs["controller"] == name && cs["draw"] == 0 && !cs["unstable"].get<bool>() &&
          cs["indicators"].contains("ride_quality"))
        for (size_t k = 0; k < std::size(cols); ++k) v[k].push_back(value(cs["indicators"], cols[k]));
    if (v[0].empty()) continue;
    md += "| " + name + " |";
    for (size_t k = 0; k < std::size(cols); ++k) {
      char b[64];
      if (v[k].size() >= 2) {
        const SampleSummary s = summarize(v[k]);
        std::snprintf(b, sizeof b, " %.3g ± %.2g |", s.mean, s.half_width());
      } else {
        std::snprintf(b, sizeof b, " %.3g |", v[k][0]);
      }
      md += b;
    }
    md += "\n";
    const bool runnable = name != j["baseline"] && is_controller(name) && !controller_entry(name).reference_only &&
                          !controller_entry(name).ablation;
    double wd = 0;
    for (double x : v[1]) wd += x / v[1].size();
    if (runnable && (best.empty() || wd < best_wd)) best = name, best_wd = wd;
  }
  if (!best.empty()) md += "\nLowest floor Wd RMS among the laws a car can run: `" + best + "`.\n";
  return md;
}

// "12.3 [10.1, 14.0]" of a population statistic and its interval; "unstable" for a null
std::string with_interval(const nlohmann::json& v, const nlohmann::json& ci) {
  std::string t = stat_text(v);
  if (v.is_null()) return t;
  return t + " [" + stat_text(ci[0]) + ", " + stat_text(ci[1]) + "]";
}

// a row of a population's table: "lqg@nominal (designed once on the nominal car's analytic model)"
std::string population_label(const std::string& row) {
  std::string label = row;
  const std::string note = row_note(row);
  if (!note.empty()) label += " (" + note + ")";
  if (is_controller(row) && controller_entry(row).reference_only) label += " (a bound: each car's true model)";
  return label;
}

// a population's answer: the law a car can run with the highest median over
// cars x seeds, with its interval, and its 5th percentile
std::string population_lead(const nlohmann::json& j, const std::string& load) {
  const auto& ps = j["population_summary"][load];
  std::string best;
  double best_median = -1e300;
  for (const auto& [name, s] : ps.items()) {
    const std::string base = registry_name(name);
    if (!is_controller(base) || controller_entry(base).reference_only || controller_entry(base).ablation) continue;
    if (!s["median"].is_null() && s["median"].get<double>() > best_median) best = name, best_median = s["median"];
  }
  if (best.empty()) return "";
  const auto& b = ps[best];
  return "**" + load + " car, over the population: `" + best +
         "` has the highest median RMS reduction of the centre-of-mass acceleration**, " +
         with_interval(b["median"], b["median_ci95"]) + " % (95 % bootstrap interval over cars); its 5th percentile " +
         with_interval(b["p5"], b["p5_ci95"]) + " %.\n\n";
}

// a population's table of one load (--population)
std::string population_section(const nlohmann::json& j, const std::string& load,
                               const std::vector<std::string>& figures) {
  const auto& pop = j["population"];
  const std::string ref = j["paired_reference"].get<std::string>();
  std::string md = "\n### " + load + " car, a population of " + std::to_string(pop["cars"].get<int>()) +
                   " cars, each commissioned (`--population " + pop["spec"].get<std::string>() + "`), on seeds " +
                   seed_range(j) + "\n\n";
  md += population_lead(j, load);
  if (pop.contains("drift"))
    md += "**After its commissioning every car drifted** (`--drift " + pop["drift"]["spec"].get<std::string>() +
          "`): its identification and its designs saw the car before, every run below the car after.\n\n";
  md +=
      "Each car identified through the sensors on its own seed and every identified-basis law designed on it; "
      "`NAME@nominal` is the law designed once on the nominal car and fitted unchanged. Over cars × seeds, of "
      "the acceleration RMS reduction against passive on the same car and seed (%): mean, median and 5th "
      "percentile with 95 % bootstrap intervals over cars, worst; the paired column is the row minus `" +
      ref +
      "` on the same car and seed (points, mean and its interval). Unstable: stopped by the engine, not to be "
      "designed on the car's commissioned model (design failed), or in a sustained oscillation.\n\n";
  md += "| row | mean (%) | median (%) | 5th percentile (%) | worst (%) | row − " + ref +
        " (points) | unstable (% of runs) | runs |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : j["controllers"]) {
    const std::string name = c.get<std::string>();
    if (!j["population_summary"][load].contains(name)) continue;
    const auto& s = j["population_summary"][load][name];
    const std::string paired = s.contains("paired_vs_reference")
                                   ? with_interval(s["paired_vs_reference"]["mean"], s["paired_vs_reference"]["ci95"])
                                   : "—";
    md += "| " + population_label(name) + " | " + stat_text(s["mean"]) + " | " +
          with_interval(s["median"], s["median_ci95"]) + " | " + with_interval(s["p5"], s["p5_ci95"]) + " | " +
          stat_text(s["worst"]) + " | " + paired + " | " + share_text(s["unstable_share"].get<double>()) + " | " +
          std::to_string(s["n"].get<int>()) + " |\n";
  }
  for (const auto& f : figures)
    if (f == load + "_population.png")
      md += "\n![" + load + " car: the population's median and 5th percentile per law](" + f + ")\n";
  return md;
}

// a load's table of the centre-of-mass acceleration's reductions: the laws
// (the bound marked), then the ablations in a table of their own
std::string acceleration_table(const nlohmann::json& j, const std::string& load) {
  const std::string ref = j["paired_reference"].get<std::string>();
  std::string md;
  md += "\n## " + load + " car: reduction of the centre-of-mass acceleration against passive\n\n";
  const std::string header = "| controller | Max (%) | RMS (%) | controller − " + ref +
                             ", Max (points) | controller − " + ref + ", RMS (points) |\n|---|---|---|---|---|\n";
  md += header;
  const std::string baseline = j["baseline"].get<std::string>();
  const auto& v = j["summary_values"][load][baseline]["acceleration"];
  md += "| " + baseline + " (value, m/s²) | " + pm(v["max"], 3, true) + " | " + pm(v["rms"], 3, true) + " | | |\n";
  const auto ablation = [](const std::string& name) { return is_controller(name) && controller_entry(name).ablation; };
  const auto row = [&](const std::string& name, const std::string& label) {
    return "| " + label + " | " + cell(j["summary"], load, name, "max", 1) + " | " +
           cell(j["summary"], load, name, "rms", 1) + " | " +
           cell(j["paired_vs_reference"], load, name, "max", 1, true) + " | " +
           cell(j["paired_vs_reference"], load, name, "rms", 1, true) + " |\n";
  };
  std::string ablations;  // their own table, after the laws
  for (const auto& c : j["controllers"]) {
    const std::string name = c.get<std::string>();
    if (name == j["baseline"]) continue;
    if (ablation(name)) {
      ablations += row(name, name);
      continue;
    }
    const bool bound = is_controller(name) && controller_entry(name).reference_only;
    md += row(name, bound ? name + " (a bound: reads the true state)" : name);
  }
  if (!ablations.empty())
    md += "\n### " + load +
          " car: ablations\n\nA law with one of its parts switched off: what that part adds, not a law "
          "to run.\n\n" +
          header + ablations;
  return md;
}

// a load's plant-mismatch table (median, 5th percentile, worst, unstable and
// saturated shares over the perturbed runs) and its figures
std::string mismatch_section(const nlohmann::json& j, const std::string& load,
                             const std::vector<std::string>& figures) {
  std::string md;
  const auto& mm = j["mismatch"];
  md += "\n### " + load +
        " car, plant mismatch: acceleration RMS reduction against passive on each perturbed "
        "plant\n\n";
  md += std::to_string(mm["draws"].get<int>()) + " perturbed plants (`--mismatch " + mm["spec"].get<std::string>() +
        "`) on seed " + list_text(mm["seeds"]) +
        "; every controller designed on the nominal plant. Median, 5th percentile and worst over the runs. "
        "Unstable: the engine stopped the run (it ranks below every other, and a statistic that falls on it reads "
        "*unstable*), or it settled into a sustained oscillation (over the last third of the window more "
        "acceleration than the passive car, or the force limit on more than half the ticks; it keeps its "
        "reduction in the ranking). "
        "Saturated: more than 1 % of the control ticks with a command within 0.1 % of the force limit.\n\n";
  md +=
      "| controller | median (%) | 5th percentile (%) | worst (%) | unstable (% of runs) | saturated (% of runs) "
      "| runs |\n|---|---|---|---|---|---|---|\n";
  for (const auto& c : j["controllers"]) {
    const std::string name = c.get<std::string>();
    if (!j["mismatch_summary"][load].contains(name)) continue;
    const auto& s = j["mismatch_summary"][load][name];
    md += "| " + name + " | " + stat_text(s["median"]) + " | " + stat_text(s["p5"]) + " | " + stat_text(s["worst"]) +
          " | " + share_text(s["unstable_share"].get<double>()) + " | " +
          share_text(s["saturated_share"].get<double>()) + " | " + std::to_string(s["n"].get<int>()) + " |\n";
  }
  for (const auto& f : figures)
    if (f.rfind(load + "_", 0) == 0 && is_mismatch_figure(f))
      md += "\n![" + load + " car: acceleration RMS reduction against each perturbed parameter](" + f + ")\n";
  return md;
}

}  // namespace

std::string benchmark_markdown(const nlohmann::json& j, const std::vector<std::string>& figures,
                               const std::string& table) {
  const auto& set = j["settings"];
  const size_t n = j["seeds"].size();
  const std::string ref = j["paired_reference"].get<std::string>();
  std::string md = "# elevsim benchmark\n\n";
  for (const auto& load_j : j["loads"]) md += leading_law(j, load_j.get<std::string>());
  for (const auto& load_j : j["loads"]) md += effort_lead(j, load_j.get<std::string>());
  md += std::to_string(n) + " evaluation seeds (" + seed_range(j) + "), rail `" + set["rail"].get<std::string>() +
        "`, " + number_text(set["duration_s"].get<double>()) + " s per case, indicators over " +
        number_text(set["window_s"][0].get<double>()) + "–" + number_text(set["window_s"][1].get<double>()) + " s. ";
  md +=
      "On each seed every controller meets the same rail and sensor noise, and its reduction is against the "
      "passive car on that seed.\n\n";
  const auto& ctl = set["control"];
  md += "Conditions: sensor set `" + ctl["sensors"]["set"].get<std::string>() + "` (sensor noise " +
        ctl["sensor_noise"].get<std::string>() + ", sensor offsets " + ctl["sensor_bias"].get<std::string>() +
        "), design basis `" + j["design_model"].get<std::string>() + "`, commissioning `" +
        ctl.value("commissioning", std::string("paper")) + "` (identification experiment `" +
        ctl["identification_experiment"].get<std::string>() + "`, docs/identification.md), control at " +
        number_text(ctl["rate_hz"].get<double>()) + " Hz.\n\n";
  const auto& prep = j["preparation"];
  md += "Preparation once per load on seed " + std::to_string(prep["seed"].get<uint64_t>()) +
        " (GA-LQR training rail " + std::to_string(prep["ga_lqr_training_rail_seed"].get<uint64_t>()) +
        ", IM-SMC identification " + std::to_string(prep["im_smc_identification_seed"].get<uint64_t>()) +
        "), none of them an evaluation seed. LQG and GA-LQR designed, and GA-LQR and GA-SMC tuned, on the " +
        j["design_model"].get<std::string>() + " model (`--design-model`).\n\n";
  if (prep.contains("notes"))
    for (const auto& note : prep["notes"]) md += "**Note.** " + note.get<std::string>() + ".\n\n";
  md += "Each entry: mean ± half width of the 95 % confidence interval of the mean (Student's t, n − 1 = " +
        std::to_string(n - 1) +
        " degrees of freedom). The paired column is the reduction of the controller minus that of `" + ref +
        "` (`--reference`), seed by seed (percentage points; positive: the controller reduces more). The words: "
        "docs/glossary.md.\n";
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    md += acceleration_table(j, load);
    md += floor_table(j, load);
    md += effort_section(j, load, figures);
    md += load_change_section(j, load, figures);
    for (const auto& f : figures)
      if (f.rfind(load + "_", 0) == 0 && !is_mismatch_figure(f) && f != load + "_population.png" &&
          f != load + "_effort.png" && f != load + "_load_change.png")
        md +=
            "\n![" + load +
            (f.find("_paired_vs_") != std::string::npos ? " car: paired differences against " + ref
                                                        : std::string(" car: acceleration reduction over the seeds")) +
            "](" + f + ")\n";
    if (j.contains("population_summary")) md += population_section(j, load, figures);
    if (j.contains("mismatch_summary")) md += mismatch_section(j, load, figures);
  }
  md += "\nEvery case: `" + table +
        "` and `benchmark.json` (`cases`); the other indicators' statistics: "
        "`benchmark.json` (`summary`, `summary_values`, `paired_vs_reference`).\n";
  return md;
}

namespace {

// the population's table: per row the median and 5th percentile with their
// bootstrap intervals over cars, the worst and the unstable share
void print_population_table(const nlohmann::json& j) {
  const auto& pop = j["population"];
  std::printf(
      "\npopulation: acceleration RMS reduction against passive over %d cars x %zu seeds, each car "
      "commissioned%s; [95 %% bootstrap interval over cars]\n",
      pop["cars"].get<int>(), pop["seeds"].size(),
      pop.contains("drift") ? (", then drifted (" + pop["drift"]["spec"].get<std::string>() + ")").c_str() : "");
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    std::string lead = population_lead(j, load);
    for (const char* mark : {"**", "`", "\n"})
      for (size_t at; (at = lead.find(mark)) != std::string::npos;) lead.erase(at, std::string(mark).size());
    if (!lead.empty()) std::printf("  %s\n", lead.c_str());
    std::printf("  %s car\n  %-16s %26s %26s %10s %13s\n", load.c_str(), "row", "median (%)", "p5 (%)", "worst (%)",
                "unstable (%)");
    for (const auto& c : j["controllers"]) {
      const std::string name = c.get<std::string>();
      if (!j["population_summary"][load].contains(name)) continue;
      const auto& s = j["population_summary"][load][name];
      std::printf("  %-16s %26s %26s %10s %13s\n", name.c_str(), with_interval(s["median"], s["median_ci95"]).c_str(),
                  with_interval(s["p5"], s["p5_ci95"]).c_str(), stat_text(s["worst"]).c_str(),
                  share_text(s["unstable_share"].get<double>()).c_str());
    }
  }
}

// the plant mismatch's table over the perturbed runs
void print_mismatch_table(const nlohmann::json& j) {
  const auto& mm = j["mismatch"];
  std::printf("\nplant mismatch: acceleration RMS reduction against passive on %d perturbed plants (seed %s)\n",
              mm["draws"].get<int>(), list_text(mm["seeds"]).c_str());
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    std::printf("  %s car\n  %-16s %10s %10s %10s %14s %15s %6s\n", load.c_str(), "controller", "median (%)", "p5 (%)",
                "worst (%)", "unstable (%)", "saturated (%)", "runs");
    for (const auto& c : j["controllers"]) {
      const std::string name = c.get<std::string>();
      if (!j["mismatch_summary"][load].contains(name)) continue;
      const auto& s = j["mismatch_summary"][load][name];
      std::printf("  %-16s %10s %10s %10s %14s %15s %6d\n", name.c_str(), stat_text(s["median"]).c_str(),
                  stat_text(s["p5"]).c_str(), stat_text(s["worst"]).c_str(),
                  share_text(s["unstable_share"].get<double>()).c_str(),
                  share_text(s["saturated_share"].get<double>()).c_str(), s["n"].get<int>());
    }
  }
}

}  // namespace

void print_benchmark_table(const nlohmann::json& j) {
  std::printf(
      "\nreduction of the centre-of-mass acceleration against passive over %zu seeds (%s): mean ± 95 %% CI "
      "half width (%%)\n",
      j["seeds"].size(), seed_range(j).c_str());
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    std::string lead = leading_law(j, load);  // the answer first, without its markdown
    for (const char* mark : {"**", "`", "\n"})
      for (size_t at; (at = lead.find(mark)) != std::string::npos;) lead.erase(at, std::string(mark).size());
    if (!lead.empty()) std::printf("  %s\n", lead.c_str());
    const std::string ref = j["paired_reference"].get<std::string>();
    // the laws, the bound marked; then the ablations under a heading of their own
    int width = 16;
    for (const auto& c : j["controllers"]) width = std::max(width, static_cast<int>(c.get<std::string>().size()) + 9);
    std::printf("  %s car\n  %-*s %16s %16s %22s %22s\n", load.c_str(), width, "controller", "Max (%)", "RMS (%)",
                ("it - " + ref + ", Max (pp)").c_str(), ("it - " + ref + ", RMS (pp)").c_str());
    for (const bool ablations : {false, true}) {
      bool first = true;
      for (const auto& c : j["controllers"]) {
        const std::string name = c.get<std::string>();
        const bool known = is_controller(name);
        if (name == j["baseline"] || (known && controller_entry(name).ablation) != ablations) continue;
        if (ablations && first) std::printf("  ablations (a part of a law off: what it adds)\n");
        first = false;
        const std::string label = known && controller_entry(name).reference_only ? name + " (bound)" : name;
        std::printf("  %-*s %16s %16s %22s %22s\n", width, label.c_str(),
                    cell(j["summary"], load, name, "max", 1).c_str(), cell(j["summary"], load, name, "rms", 1).c_str(),
                    cell(j["paired_vs_reference"], load, name, "max", 1, true).c_str(),
                    cell(j["paired_vs_reference"], load, name, "rms", 1, true).c_str());
      }
    }
  }
  print_effort_table(j);
  print_load_change_table(j);
  if (j.contains("population_summary")) print_population_table(j);
  if (j.contains("mismatch_summary")) print_mismatch_table(j);
}

}  // namespace elevsim
