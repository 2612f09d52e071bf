// The figures of elevsim benchmark: per load, the acceleration Max and RMS
// reduction of each controller over the seeds (box plot, the seeds as points,
// and the mean with its 95 % Student-t interval beside the box; the axis stops
// at -100 %, and a controller with seeds below it says so in the axis label);
// per load, the paired difference of each controller minus the reference
// (IM-SMC), mean and 95 % interval over the seeds, the laws a car can run on
// one panel and the bound and the ablations on another; with plant mismatch, per
// load the RMS reduction of each perturbed run against the factor of each
// perturbed parameter (one panel per parameter); with a population, per load
// each row's median and 5th percentile with their bootstrap intervals, and its
// paired difference against the reference.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "analysis/gnuplot.h"
#include "analysis/seed_statistics.h"
#include "cases/benchmark/benchmark_output.h"
#include "cases/benchmark/benchmark_rows.h"
#include "controllers/controller_registry.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

namespace {

// the reduction axis's floor (%): a controller that makes the car shake more
// than twice the passive car's would squash every other box
constexpr double kReductionFloor = -100;
// the paired figure's reach (points either side of the reference): the laws
// within it set its axis, one farther off is named with its mean instead
constexpr double kPairedWindow = 15;

// the reduction axis when some values fall below the floor: from 10 points
// below the lowest value above it (rounded down to 10) to 100 %, not below the floor
std::pair<double, double> clipped_reduction_axis(double lowest_above_floor) {
  return {std::max(kReductionFloor, 10 * std::floor(lowest_above_floor / 10) - 10), 100.0};
}

// the reductions of one load and controller on the nominal plant (draw 0), seed by seed
SeedValues nominal_reductions(const BenchmarkResults& r, const std::string& load, const std::string& name,
                              const char* stat) {
  SeedValues v;
  for (const auto& c : r.cases)
    if (c.load == load && c.controller == name && c.draw == 0 && c.reduction.contains("acceleration"))
      v.emplace_back(c.seed, c.reduction["acceleration"][stat].get<double>());
  return v;
}

// the run's conditions for a title: "typical sensors, installation, identified basis, rail white"
std::string conditions(const BenchmarkResults& r) {
  const nlohmann::json& c = r.settings.contains("control") ? r.settings["control"] : nlohmann::json::object();
  const std::string sensors = c.contains("sensors") ? c["sensors"].value("set", std::string("?")) : "?";
  const std::string rail = r.settings.value("rail", std::string("?"));
  return sensors + " sensors, " + c.value("commissioning", std::string("?")) + ", " + r.design_model + " basis, rail " +
         rail + (r.settings.contains("trip") ? " (a trip)" : "");
}

// a row's tic label: the bound and the ablations marked as such
std::string marked(const std::string& row) {
  const std::string name = registry_name(row);
  if (!is_controller(name)) return row;
  const ControllerEntry& e = controller_entry(name);
  return e.reference_only ? row + " (bound)" : e.ablation ? row + " (ablation)" : row;
}

Panel reduction_panel(const BenchmarkResults& r, const std::string& load, const char* stat) {
  Panel p{std::string("acceleration ") + stat + " reduction against " + r.baseline + ", " + load + " car, " +
              std::to_string(r.seeds.size()) + " seeds\n" + conditions(r),
          "controller",
          std::string("acceleration ") + stat + " reduction (%)",
          false,
          false,
          std::nullopt,
          {}};
  Series seeds{"seeds", {}, {}, "points pt 7 ps 0.5 lc rgb '#404040'"};
  Series ci{"mean and 95 % CI", {}, {}, "linespoints pt 2 ps 1.2 lc rgb '#c00000'"};
  const double gap = std::numeric_limits<double>::quiet_NaN();  // breaks the line between controllers
  int x = 0;
  double lowest = 100;  // the lowest value above the floor
  bool clipped = false;
  for (const auto& name : r.controllers) {
    if (name == r.baseline) continue;
    ++x;
    Series box{"", {}, {}, "boxplot lc rgb '#3060a0'"};
    std::vector<double> values;
    for (const auto& [seed, v] : nominal_reductions(r, load, name, stat)) {
      values.push_back(v);
      box.x.push_back(x), box.y.push_back(v);
      seeds.x.push_back(x), seeds.y.push_back(v);
      if (v >= kReductionFloor) lowest = std::min(lowest, v);
    }
    const long below = std::count_if(values.begin(), values.end(), [](double v) { return v < kReductionFloor; });
    clipped = clipped || below > 0;
    p.xtics.emplace_back(x, below > 0
                                ? marked(name) + " (" + std::to_string(below) + (below == 1 ? " seed" : " seeds") +
                                      " below " + std::to_string(static_cast<int>(kReductionFloor)) + " %)"
                                : marked(name));
    p.series.push_back(box);
    if (values.size() < 2) continue;
    const SampleSummary s = summarize(values);
    for (double y : {s.ci_lo, s.mean, s.ci_hi}) ci.x.push_back(x + 0.35), ci.y.push_back(y);
    ci.x.push_back(gap), ci.y.push_back(gap);
  }
  p.xrange = std::make_pair(0.4, x + 0.8);
  if (clipped) p.yrange = clipped_reduction_axis(lowest);
  p.series.push_back(seeds);
  p.series.push_back(ci);
  return p;
}

// true for the bound (a reference that reads the true state) and the ablations:
// the paired figure shows them on a panel of their own, so that their scale
// does not hide the differences between the laws a car can run
bool bound_or_ablation(const std::string& name) {
  if (!is_controller(name)) return false;
  const ControllerEntry& e = controller_entry(name);
  return e.reference_only || e.ablation;
}

// each other controller minus the reference, paired by seed: the mean as a
// point, its 95 % interval as a vertical bar. The axis spans the intervals
// within kPairedWindow points of the reference, where the choice between the
// leading laws is made; a controller beyond them (a law far behind, a
// diverging variant) says its mean in its tic label instead. `laws`: the laws
// a car can run; otherwise the bound and the ablations
Panel paired_panel(const BenchmarkResults& r, const std::string& load, const char* stat, bool laws = true) {
  Panel p{std::string(laws ? "each controller" : "the bound and the ablations") + " minus " + r.paired_reference +
              ", acceleration " + stat + " reduction, " + load + " car, " + std::to_string(r.seeds.size()) +
              " seeds (> 0: it reduces more)\n" + conditions(r),
          "",
          "paired difference (points)",
          false,
          false,
          std::nullopt,
          {}};
  p.key = "outside right top";  // beside the data, never over a point
  const SeedValues ref = nominal_reductions(r, load, r.paired_reference, stat);
  Series bars{"95 % CI", {}, {}, "lines lc rgb '#c00000'"};
  Series means{"mean", {}, {}, "points pt 7 ps 1.2 lc rgb '#000000'"};
  Series zero{"", {}, {}, "lines lc rgb '#808080' dt 2"};
  const double gap = std::numeric_limits<double>::quiet_NaN();
  int x = 0;
  double lo = 0, hi = 0;  // the axis: zero and the intervals drawn
  for (const auto& name : r.controllers) {
    if (name == r.baseline || name == r.paired_reference || bound_or_ablation(name) == laws) continue;
    const SeedValues v = nominal_reductions(r, load, name, stat);
    if (v.size() < 2 || v.size() != ref.size()) continue;
    SampleSummary d;
    try {
      d = paired_difference(v, ref);
    } catch (const std::invalid_argument&) {
      continue;  // a nominal run without a reduction on one side: the seeds do not pair
    }
    ++x;
    if (d.ci_lo < -kPairedWindow || d.ci_hi > kPairedWindow) {
      p.xtics.emplace_back(x, name + "\n(" + std::to_string(std::lround(d.mean)) + " points,\noff the axis)");
      continue;
    }
    p.xtics.emplace_back(x, name);
    lo = std::min(lo, d.ci_lo), hi = std::max(hi, d.ci_hi);
    bars.x.insert(bars.x.end(), {double(x), double(x), gap});
    bars.y.insert(bars.y.end(), {d.ci_lo, d.ci_hi, gap});
    means.x.push_back(x), means.y.push_back(d.mean);
  }
  if (x == 0) return p;
  zero.x = {0.4, x + 0.6}, zero.y = {0, 0};
  p.xlabel = "controller";
  p.xrange = std::make_pair(0.4, x + 0.6);
  const double margin = std::max(0.5, 0.1 * (hi - lo));
  p.yrange = std::make_pair(lo - margin, hi + margin);
  p.series = {zero, bars, means};
  return p;
}

// the perturbed runs of one load: RMS reduction against the factor of each
// perturbed parameter, one series per controller (unstable runs not drawn;
// the axis stops at the floor, and a controller's key says how many runs fall below it)
std::vector<Panel> mismatch_panels(const BenchmarkResults& r, const std::string& load) {
  std::vector<Panel> panels;
  const char* const styles[] = {"points pt 7 ps 0.8",  "points pt 5 ps 0.8",  "points pt 9 ps 0.9",
                                "points pt 11 ps 0.9", "points pt 13 ps 0.9", "points pt 1 ps 1.0"};
  for (const auto& info : kPlantParameterInfo) {
    if (r.mismatch["relative_half_width"].value(info.key, 0.0) == 0) continue;
    Panel p{load + " car: acceleration RMS reduction against " + r.baseline + " on the perturbed plant, " +
                std::to_string(r.draws) + " draws (unstable runs not shown)",
            std::string(info.meaning) + ": factor on the nominal value",
            "acceleration RMS reduction (%)",
            false,
            false,
            std::nullopt,
            {}};
    int k = 0;
    double lowest = 100;  // the lowest run above the floor
    bool clipped = false;
    for (const auto& name : r.controllers) {
      if (name == r.baseline) continue;
      Series s{name, {}, {}, styles[k++ % 6], row_colour(name)};
      int below = 0;
      for (const auto& c : r.cases)
        if (c.load == load && c.controller == name && c.draw > 0 && c.reduction.contains("acceleration")) {
          const double v = c.reduction["acceleration"]["rms"].get<double>();
          s.x.push_back(c.plant_factors[info.key].get<double>());
          s.y.push_back(v);
          if (v < kReductionFloor)
            ++below;
          else
            lowest = std::min(lowest, v);
        }
      if (below > 0) s.title += " (" + std::to_string(below) + " below " + std::to_string(int(kReductionFloor)) + " %)";
      clipped = clipped || below > 0;
      p.series.push_back(s);
    }
    if (clipped) p.yrange = clipped_reduction_axis(lowest);
    panels.push_back(p);
  }
  return panels;
}

// a population (--population): per row the median and the 5th percentile of
// the acceleration RMS reduction over cars x seeds, each with its bootstrap
// interval over cars; and each row minus the reference, car and seed paired
std::vector<Panel> population_panels(const BenchmarkResults& r, const nlohmann::json& summary,
                                     const std::string& load) {
  const std::string runs = std::to_string(r.draws) + " cars x " + std::to_string(r.mismatch_seeds.size()) + " seeds";
  Panel q{"acceleration RMS reduction against " + r.baseline + ", " + load + " car, " + runs + "\n" + conditions(r) +
              "\nbars: 95 % bootstrap intervals over cars; NAME@nominal: designed once on the nominal car",
          "",
          "acceleration RMS reduction (%)",
          false,
          false,
          std::nullopt,
          {}};
  Panel d{"each row minus " + r.paired_reference + ", acceleration RMS reduction, " + load + " car, " + runs +
              ", car and seed paired (> 0: it reduces more)\n" + conditions(r),
          "",
          "paired difference (points)",
          false,
          false,
          std::nullopt,
          {}};
  q.key = d.key = "outside right top";
  const double gap = std::numeric_limits<double>::quiet_NaN();
  Series median{"median", {}, {}, "points pt 7 ps 1.2 lc rgb '#000000'"};
  Series median_ci{"median, 95 % CI", {}, {}, "lines lc rgb '#404040'"};
  Series p5{"5th percentile", {}, {}, "points pt 5 ps 1.0 lc rgb '#c00000'"};
  Series p5_ci{"5th percentile, 95 % CI", {}, {}, "lines lc rgb '#c00000'"};
  Series diff{"mean", {}, {}, "points pt 7 ps 1.2 lc rgb '#000000'"};
  Series diff_ci{"95 % CI", {}, {}, "lines lc rgb '#c00000'"};
  Series zero{"", {}, {}, "lines lc rgb '#808080' dt 2"};
  auto add = [&](Series& point, Series& bar, double x, const nlohmann::json& v, const nlohmann::json& ci) {
    if (v.is_null()) return;
    point.x.push_back(x), point.y.push_back(v.get<double>());
    if (ci[0].is_null() || ci[1].is_null()) return;
    bar.x.insert(bar.x.end(), {x, x, gap});
    bar.y.insert(bar.y.end(), {ci[0].get<double>(), ci[1].get<double>(), gap});
  };
  int x = 0, xd = 0;
  double lowest = 100;
  for (const auto& name : r.controllers) {
    if (!summary.contains(load) || !summary[load].contains(name)) continue;
    const auto& s = summary[load][name];
    ++x;
    q.xtics.emplace_back(x, marked(name));
    add(median, median_ci, x - 0.12, s["median"], s["median_ci95"]);
    add(p5, p5_ci, x + 0.12, s["p5"], s["p5_ci95"]);
    for (const auto& v : {s["p5"], s["p5_ci95"][0]})
      if (!v.is_null()) lowest = std::min(lowest, v.get<double>());
    if (!s.contains("paired_vs_reference")) continue;
    ++xd;
    d.xtics.emplace_back(xd, marked(name));
    add(diff, diff_ci, xd, s["paired_vs_reference"]["mean"], s["paired_vs_reference"]["ci95"]);
  }
  std::vector<Panel> panels;
  if (x == 0) return panels;
  q.xrange = std::make_pair(0.4, x + 0.6);
  if (lowest < kReductionFloor) {
    q.yrange = clipped_reduction_axis(kReductionFloor);
    q.ylabel += " (axis cut at " + std::to_string(static_cast<int>(kReductionFloor)) + " %)";
  }
  q.series = {median_ci, median, p5_ci, p5};
  panels.push_back(q);
  if (xd > 0) {
    zero.x = {0.4, xd + 0.6}, zero.y = {0, 0};
    d.xrange = std::make_pair(0.4, xd + 0.6);
    d.series = {zero, diff_ci, diff};
    panels.push_back(d);
  }
  return panels;
}

}  // namespace

std::vector<std::string> plot_benchmark(const BenchmarkResults& r, const nlohmann::json& j, OutputFolder& out) {
  std::vector<std::string> written;
  if (r.controllers.size() < 2) return written;
  for (const auto& load : r.loads) {
    const std::string name = load + "_acceleration_reduction.png";
    if (!plot_png({reduction_panel(r, load, "max"), reduction_panel(r, load, "rms")}, out.staged(name), 900, 460))
      return written;  // no gnuplot
    written.push_back(name);
  }
  const bool has_ref = std::find(r.controllers.begin(), r.controllers.end(), r.paired_reference) != r.controllers.end();
  if (has_ref && r.seeds.size() >= 2 && r.controllers.size() >= 3)
    for (const auto& load : r.loads) {
      const std::string name = load + "_paired_vs_" + r.paired_reference + ".png";
      std::vector<Panel> panels;
      for (Panel p : {paired_panel(r, load, "max"), paired_panel(r, load, "rms"), paired_panel(r, load, "rms", false)})
        if (!p.series.empty()) panels.push_back(std::move(p));
      if (panels.empty()) continue;
      if (!plot_png(panels, out.staged(name), 900, 420)) return written;
      written.push_back(name);
    }
  // one figure per load of the panels `make` draws for it (none: no figure);
  // false when gnuplot is missing
  const auto per_load = [&](const std::string& suffix, int width, int height,
                            const std::function<std::vector<Panel>(const std::string&)>& make) {
    for (const auto& load : r.loads) {
      const std::vector<Panel> panels = make(load);
      if (panels.empty()) continue;
      const std::string name = load + suffix;
      if (!plot_png(panels, out.staged(name), width, height)) return false;
      written.push_back(name);
    }
    return true;
  };
  if (!per_load("_load_change.png", 1000, 420,
                [&](const std::string& load) { return load_change_panels(r, load, conditions(r)); }))
    return written;
  if (j.contains("effort") && !per_load("_effort.png", 1000, 420,
                                        [&](const std::string& load) { return effort_panels(j, load, conditions(r)); }))
    return written;
  if (r.draws == 0) return written;
  if (r.population) {
    per_load("_population.png", 1000, 420,
             [&](const std::string& load) { return population_panels(r, j.at("population_summary"), load); });
    return written;
  }
  per_load("_mismatch.png", 900, 300, [&](const std::string& load) { return mismatch_panels(r, load); });
  return written;
}

}  // namespace elevsim
