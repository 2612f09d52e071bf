#include "cases/sweep/sweep_figure.h"

#include <algorithm>

#include "analysis/atomic_output.h"
#include "analysis/gnuplot.h"
#include "cases/sweep/sweep_results.h"
#include "common/input_error.h"
#include "controllers/controller_registry.h"

namespace elevsim {

SweepPlot parse_sweep_plot(const std::string& plot) {
  if (plot.empty()) return {};
  const auto colon = plot.find(':');
  if (colon == std::string::npos)
    throw InputError::about_fields("{plot}: INDICATOR:PARAMETER, e.g. acceleration_rms_m_s2:speed_mps");
  const SweepPlot p{plot.substr(0, colon), plot.substr(colon + 1)};
  const auto& ic = indicator_columns();
  const auto& pc = sweep_parameter_columns();
  if (std::find(ic.begin(), ic.end(), p.y) == ic.end())
    throw InputError::about_fields("{plot}: '" + InputError::literal(p.y) +
                                   "' is not an indicator column of results.csv");
  if (std::find(pc.begin(), pc.end(), p.x) == pc.end())
    throw InputError::about_fields("{plot}: '" + InputError::literal(p.x) +
                                   "' is not a parameter column of results.csv");
  return p;
}

void plot_results(const SweepPlot& plot, const std::map<long, std::string>& done, const std::filesystem::path& dir) {
  const auto& ic = indicator_columns();
  const auto& pc = sweep_parameter_columns();
  const size_t xi = std::find(pc.begin(), pc.end(), plot.x) - pc.begin();
  const size_t yi = pc.size() + (std::find(ic.begin(), ic.end(), plot.y) - ic.begin());
  const size_t ci = std::find(pc.begin(), pc.end(), "controller") - pc.begin();
  std::map<std::string, Series> by_controller;
  for (const auto& [id, row] : done) {
    const std::vector<std::string> f = split_row(row);
    if (f.size() <= yi || f[yi].empty()) continue;
    Series& s = by_controller[f[ci]];
    s.title = f[ci];
    s.style = "points";
    s.colour = row_colour(f[ci]);
    try {
      s.x.push_back(std::stod(f[xi]));
    } catch (...) {
      s.x.push_back(static_cast<double>(id));  // a text parameter: by case
    }
    s.y.push_back(std::stod(f[yi]));
  }
  // each axis: the column and its unit (a text parameter is laid out by case)
  const auto axis = [](const std::string& column) {
    const std::string unit = sweep_csv_unit(column);
    return column + (unit == "text" ? " (by case)" : unit == "1" ? "" : " (" + unit + ")");
  };
  Panel p{plot.y + " against " + plot.x + ", one point per case",
          axis(plot.x),
          axis(plot.y),
          false,
          false,
          std::nullopt,
          {}};
  p.key = "outside right top";  // the legend beside the data, not over it
  for (auto& [k, s] : by_controller) p.series.push_back(s);
  OutputFolder figs(dir / "figures", true);  // a resumed sweep's figures replace the earlier ones
  if (plot_png({p}, figs.staged(plot.y + "_vs_" + plot.x + ".png"))) figs.commit();
}

}  // namespace elevsim
