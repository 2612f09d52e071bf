#pragma once
// A sweep's figure (--plot): an indicator column of results.csv against a
// parameter column, one series per controller, in DIR/figures.

#include <filesystem>
#include <map>
#include <string>

namespace elevsim {

// INDICATOR:PARAMETER, both columns of results.csv; empty: no plot
struct SweepPlot {
  std::string y, x;
};
// an InputError naming {plot} for a text that is not INDICATOR:PARAMETER of known columns
SweepPlot parse_sweep_plot(const std::string& plot);
// DIR/figures/Y_vs_X.png from the rows done (by case id): a text parameter is
// laid out by case; replaces an earlier sweep's figure (--resume); nothing
// without gnuplot
void plot_results(const SweepPlot& plot, const std::map<long, std::string>& done, const std::filesystem::path& dir);

}  // namespace elevsim
