// The figures of elevsim benchmark: per load, the acceleration Max and RMS
// reduction of each controller over the seeds (box plot, the seeds as points,
// and the mean with its 95 % Student-t interval beside the box); with plant
// mismatch, per load the RMS reduction of each perturbed run against the
// factor of each perturbed parameter (one panel per parameter).
#include <cmath>
#include <limits>

#include "analysis/gnuplot.h"
#include "analysis/seed_statistics.h"
#include "apps/benchmark_report.h"
#include "plugin/plant_perturbation.h"

namespace elevsim {

namespace {

Panel reduction_panel(const BenchmarkResults& r, const std::string& load, const char* stat) {
  std::string xlabel = "controller:";
  Panel p{std::string("acceleration ") + stat + " reduction against " + r.baseline + ", " + load + " car, " +
              std::to_string(r.seeds.size()) + " seeds",
          "",
          std::string("acceleration ") + stat + " reduction (%)",
          false,
          false,
          std::nullopt,
          {}};
  Series seeds{"seeds", {}, {}, "points pt 7 ps 0.5 lc rgb '#404040'"};
  Series ci{"mean and 95 % CI", {}, {}, "linespoints pt 2 ps 1.2 lc rgb '#c00000'"};
  const double gap = std::numeric_limits<double>::quiet_NaN();  // breaks the line between controllers
  int x = 0;
  for (const auto& name : r.controllers) {
    if (name == r.baseline) continue;
    ++x;
    xlabel += " " + std::to_string(x) + " " + name;
    Series box{name, {}, {}, "boxplot"};
    std::vector<double> values;
    for (const auto& c : r.cases)
      if (c.load == load && c.controller == name) {
        const double v = c.reduction["acceleration"][stat].get<double>();
        values.push_back(v);
        box.x.push_back(x), box.y.push_back(v);
        seeds.x.push_back(x), seeds.y.push_back(v);
      }
    p.series.push_back(box);
    if (values.size() < 2) continue;
    const SampleSummary s = summarize(values);
    for (double y : {s.ci_lo, s.mean, s.ci_hi}) ci.x.push_back(x + 0.35), ci.y.push_back(y);
    ci.x.push_back(gap), ci.y.push_back(gap);
  }
  p.xlabel = xlabel;
  p.xrange = std::make_pair(0.4, x + 2.2);  // room on the right for the key
  p.series.push_back(seeds);
  p.series.push_back(ci);
  return p;
}

// the perturbed runs of one load: RMS reduction against the factor of each
// perturbed parameter, one series per controller (unstable runs not drawn)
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
    for (const auto& name : r.controllers) {
      if (name == r.baseline) continue;
      Series s{name, {}, {}, styles[k++ % 6]};
      for (const auto& c : r.cases)
        if (c.load == load && c.controller == name && c.draw > 0 && c.reduction.contains("acceleration")) {
          s.x.push_back(c.plant_factors[info.key].get<double>());
          s.y.push_back(c.reduction["acceleration"]["rms"].get<double>());
        }
      p.series.push_back(s);
    }
    panels.push_back(p);
  }
  return panels;
}

}  // namespace

std::vector<std::string> plot_benchmark(const BenchmarkResults& r, OutputFolder& out) {
  std::vector<std::string> written;
  if (r.controllers.size() < 2) return written;
  for (const auto& load : r.loads) {
    const std::string name = load + "_acceleration_reduction.png";
    if (!plot_png({reduction_panel(r, load, "max"), reduction_panel(r, load, "rms")}, out.staged(name), 900, 400))
      return written;  // no gnuplot
    written.push_back(name);
  }
  if (r.draws == 0) return written;
  for (const auto& load : r.loads) {
    const std::vector<Panel> panels = mismatch_panels(r, load);
    if (panels.empty()) continue;
    const std::string name = load + "_mismatch.png";
    if (!plot_png(panels, out.staged(name), 900, 300)) return written;
    written.push_back(name);
  }
  return written;
}

}  // namespace elevsim
