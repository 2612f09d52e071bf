// The figures of elevsim benchmark: per load, the acceleration Max and RMS
// reduction of each controller over the seeds (box plot, the seeds as points,
// and the mean with its 95 % Student-t interval beside the box).
#include <cmath>
#include <limits>

#include "analysis/gnuplot.h"
#include "analysis/seed_statistics.h"
#include "apps/benchmark_report.h"

namespace elevsim {

namespace {

Panel reduction_panel(const BenchmarkResults& r, const std::string& load, const char* stat) {
  std::string xlabel = "controller:";
  Panel p{std::string("acceleration ") + stat + " reduction against " + r.baseline + ", " + load + " car, " +
              std::to_string(r.seeds.size()) + " seeds",
          "", std::string("acceleration ") + stat + " reduction (%)", false, false, std::nullopt, {}};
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
  return written;
}

}  // namespace elevsim
