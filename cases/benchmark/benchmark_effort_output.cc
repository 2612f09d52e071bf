// What elevsim benchmark shows of an effort sweep (--effort-sweep, benchmark.json
// "effort", cases/benchmark/benchmark_effort.h): per load the laws ranked at the matched
// RMS force per shoe, each law's curve as a table, and the curves as a figure
// (the reduction against the RMS force per shoe and against the mean power).
#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "analysis/gnuplot.h"
#include "cases/benchmark/benchmark_effort.h"
#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/summary_text.h"
#include "common/comma_list.h"
#include "common/number_text.h"
#include "controllers/controller_registry.h"

namespace elevsim {

namespace {

bool is_bound(const std::string& law) { return is_controller(law) && controller_entry(law).reference_only; }

// the laws of one load by their mean reduction at the matched force, highest
// first; those the curve does not reach last, in the list's order
std::vector<std::string> ranked_at_matched_force(const nlohmann::json& e, const std::string& load) {
  std::vector<std::pair<double, std::string>> reached;
  std::vector<std::string> rest;
  for (const auto& [law, m] : e["matched"][load].items()) {
    if (m["rms_reduction_percent"].is_null())
      rest.push_back(law);
    else
      reached.emplace_back(-m["rms_reduction_percent"]["mean"].get<double>(), law);
  }
  std::stable_sort(reached.begin(), reached.end());
  std::vector<std::string> laws;
  for (const auto& [_, law] : reached) laws.push_back(law);
  laws.insert(laws.end(), rest.begin(), rest.end());
  return laws;
}

// the point of a law's curve at its default (scale 1)
const nlohmann::json& default_point(const nlohmann::json& curve) {
  for (const auto& p : curve)
    if (p["scale"].get<double>() == 1.0) return p;
  return curve.front();
}

std::string force_range(const nlohmann::json& curve) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : curve)
    if (!p["force_rms_n"].is_null())
      lo = std::min(lo, p["force_rms_n"]["mean"].get<double>()),
      hi = std::max(hi, p["force_rms_n"]["mean"].get<double>());
  if (lo > hi) return "—";
  return number_text(lo, 3) + "–" + number_text(hi, 3);
}

}  // namespace

std::string effort_lead(const nlohmann::json& j, const std::string& load) {
  if (!j.contains("effort")) return "";
  const auto& e = j["effort"];
  const std::string f = number_text(e["matched_force_n"].get<double>());
  for (const auto& law : ranked_at_matched_force(e, load)) {
    if (is_bound(law)) continue;
    const auto& m = e["matched"][load][law];
    if (m["rms_reduction_percent"].is_null()) return "";
    std::string md = "**" + load + " car at " + f + " N RMS per shoe (every law's knob matched to that force): `" +
                     law + "` reduces the acceleration RMS most**, " + mean_pm(m["rms_reduction_percent"], 1) + " %";
    const std::string ref = j["paired_reference"].get<std::string>();
    if (m.contains("paired_vs_reference"))
      md += ", " + mean_pm(m["paired_vs_reference"], 1, true) + " points against `" + ref + "` (paired by seed)";
    // a law whose curve does not span the force is not in the ranking: say which
    std::vector<std::string> unreached;
    for (const auto& other : ranked_at_matched_force(e, load))
      if (!is_bound(other) && e["matched"][load][other]["rms_reduction_percent"].is_null())
        unreached.push_back("`" + other + "`");
    if (!unreached.empty())
      md += ", of the laws whose curve reaches that force; not reached by " + all_of(unreached) + " (the table below)";
    return md + ".\n\n";
  }
  return "";
}

std::string effort_section(const nlohmann::json& j, const std::string& load, const std::vector<std::string>& figures) {
  if (!j.contains("effort")) return "";
  const auto& e = j["effort"];
  const std::string f = number_text(e["matched_force_n"].get<double>());
  const std::string ref = j["paired_reference"].get<std::string>();
  std::string scales;
  for (const auto& k : e["scales"]) scales += (scales.empty() ? "" : ", ") + number_text(k.get<double>(), 3);
  std::string md = "\n### " + load + " car at equal effort (`--effort-sweep " + std::to_string(e["scales"].size()) +
                   "`, `--matched-force " + f + "`)\n\n";
  md += effort_lead(j, load);
  md += "Each law's effort knob scaled by k = " + scales +
        " (1: the law as designed or tuned; LQR-based laws: the control weight r / k², im-smc and ga-smc: the force "
        "weight μ "
        "/ k⁴, skyhook: its gains × k). At " +
        f +
        " N RMS per shoe the reduction is interpolated linearly on each seed's curve, then averaged over the seeds "
        "(mean ± 95 % CI half width); the paired column is the law minus `" +
        ref + "` at the same force and seed.\n\n";
  md += "| law | RMS reduction at " + f + " N (%) | law − " + ref + " at " + f +
        " N (points) | at its default: force (N RMS) | at its default: RMS reduction (%) | forces its curve spans "
        "(N RMS) |\n|---|---|---|---|---|---|\n";
  for (const auto& law : ranked_at_matched_force(e, load)) {
    const auto& m = e["matched"][load][law];
    const auto& curve = e["curves"][load][law];
    const auto& d = default_point(curve);
    std::string label = law + (is_bound(law) ? " (a bound: reads the true state)" : "");
    const bool coarse = m.value("bracket_span_points", 0.0) > kCoarseBracket_points;
    md += "| " + label + " | " +
          (m["rms_reduction_percent"].is_null()
               ? "not reached: " + m["reason"].get<std::string>()
               : mean_pm(m["rms_reduction_percent"], 1) +
                     (coarse ? " (read across " + number_text(m["bracket_span_points"].get<double>(), 2) +
                                   " points between two scales: a finer sweep reads it better)"
                             : "")) +
          " | " + (m.contains("paired_vs_reference") ? mean_pm(m["paired_vs_reference"], 1, true) : "—") + " | " +
          mean_pm(d["force_rms_n"], 1) + " | " + mean_pm(d["rms_reduction_percent"], 1) + " | " + force_range(curve) +
          " |\n";
  }
  md +=
      "\nThe curves (mean ± 95 % CI half width over the seeds):\n\n"
      "| law | k | force (N RMS per shoe) | mean power (W) | RMS reduction (%) | ticks at the force limit (%) "
      "|\n|---|---|---|---|---|---|\n";
  for (const auto& [law, curve] : e["curves"][load].items())
    for (const auto& p : curve) {
      char sat[32] = "—";
      if (!p["saturated_tick_share"].is_null())
        std::snprintf(sat, sizeof sat, "%.1f", 100 * p["saturated_tick_share"].get<double>());
      const std::string k =
          number_text(p["scale"].get<double>(), 3) + (p.contains("design_failed") ? " (cannot be designed)" : "");
      md += "| " + law + " | " + k + " | " + mean_pm(p["force_rms_n"], 1) + " | " + mean_pm(p["power_w"], 1) + " | " +
            mean_pm(p["rms_reduction_percent"], 1) + " | " + sat + " |\n";
    }
  for (const auto& fig : figures)
    if (fig == load + "_effort.png")
      md += "\n![" + load + " car: acceleration RMS reduction against force and power per law](" + fig + ")\n";
  return md;
}

void print_effort_table(const nlohmann::json& j) {
  if (!j.contains("effort")) return;
  const auto& e = j["effort"];
  const std::string f = number_text(e["matched_force_n"].get<double>());
  const std::string ref = j["paired_reference"].get<std::string>();
  std::printf("\nat equal effort: acceleration RMS reduction at %s N RMS per shoe, mean ± 95 %% CI half width\n",
              f.c_str());
  for (const auto& load_j : j["loads"]) {
    const std::string load = load_j.get<std::string>();
    std::printf("  %s car\n  %-16s %22s %22s %22s\n", load.c_str(), "law", ("at " + f + " N (%)").c_str(),
                ("it - " + ref + " (pp)").c_str(), "default force (N RMS)");
    for (const auto& law : ranked_at_matched_force(e, load)) {
      const auto& m = e["matched"][load][law];
      std::printf("  %-16s %22s %22s %22s\n", law.c_str(),
                  m["rms_reduction_percent"].is_null() ? "not reached" : mean_pm(m["rms_reduction_percent"], 1).c_str(),
                  m.contains("paired_vs_reference") ? mean_pm(m["paired_vs_reference"], 1, true).c_str() : "—",
                  mean_pm(default_point(e["curves"][load][law])["force_rms_n"], 1).c_str());
    }
  }
}

std::vector<Panel> effort_panels(const nlohmann::json& j, const std::string& load, const std::string& conditions) {
  const auto& e = j["effort"];
  const double f = e["matched_force_n"].get<double>();
  const std::string seeds = std::to_string(j["seeds"].size()) + " seeds";
  Panel force{"acceleration RMS reduction against the RMS force per shoe, " + load + " car, " + seeds +
                  " (means; each law's knob scaled)\n" + conditions,
              "RMS force per shoe (N)",
              "acceleration RMS reduction (%)",
              true,
              false,
              std::nullopt,
              {}};
  Panel power = force;
  power.title = "the same against the mean actuator power, " + load + " car\n" + conditions;
  power.xlabel = "mean actuator power, sum over the shoes of |u_i v_i| (W)";
  force.key = power.key = "outside right top";
  // the axis from just below the lowest reduction at or above 0 %: a point
  // worse than the passive car (a law pushed into saturation) is left off, and
  // the title says how many
  double lo = 100, fmin = 1e300, fmax = 0;
  int below = 0;
  for (const auto& [law, curve] : e["curves"][load].items()) {
    Series sf{law, {}, {}, "linespoints pt 7 ps 0.8", row_colour(law)}, sp = sf;
    for (const auto& p : curve) {
      if (p["rms_reduction_percent"].is_null()) continue;
      const double y = p["rms_reduction_percent"]["mean"].get<double>(), x = p["force_rms_n"]["mean"].get<double>();
      sf.x.push_back(x), sf.y.push_back(y);
      sp.x.push_back(p["power_w"]["mean"].get<double>()), sp.y.push_back(y);
      if (y >= 0) lo = std::min(lo, y);
      below += y < 0;
      fmin = std::min(fmin, x), fmax = std::max(fmax, x);
    }
    if (sf.x.empty()) continue;
    force.series.push_back(sf);
    power.series.push_back(sp);
  }
  if (force.series.empty()) return {};
  force.yrange = power.yrange = std::make_pair(std::max(0.0, 10 * std::floor(lo / 10) - 5), 100.0);
  if (below > 0)
    for (Panel* p : {&force, &power})
      p->title += "; " + std::to_string(below) + (below == 1 ? " point" : " points") +
                  " below 0 % (worse than passive) off the axis";
  Series matched{
      number_text(f) + " N (--matched-force)", {f, f}, {force.yrange->first, 100.0}, "lines lc rgb '#808080' dt 2"};
  force.series.push_back(matched);
  force.xrange = std::make_pair(std::min(fmin, f) / 1.3, std::max(fmax, f) * 1.3);
  power.logx = true;
  return {force, power};
}

}  // namespace elevsim
