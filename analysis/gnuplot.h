#pragma once
// PNG figures drawn by gnuplot (Debian package gnuplot-nox, pngcairo terminal).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace elevsim {

struct Series {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines";  // gnuplot style: lines, points, linespoints
  // "#rrggbb" (a controller's own, ControllerEntry::colour); empty: the
  // palette's by the series' place, unless the style names a colour
  std::string colour = "";
};

struct Panel {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::optional<std::pair<double, double>> xrange;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> yrange = std::nullopt;  // none: gnuplot's autoscale
  std::vector<std::pair<double, std::string>> xtics = {};          // labelled x positions; none: numbers
  std::string key = "outside right top";                           // where gnuplot puts the key: beside the data
};

bool gnuplot_available();
// the colour of a panel's i-th series ("#rrggbb"): a palette of 8 colours that
// stay apart for readers with a colour-vision deficiency, then again from the first
const char* series_colour(size_t i);
// s in double quotes, '"' and '\\' escaped, as gnuplot reads a string
std::string gnuplot_quoted(const std::string& s);
// runs gnuplot on `script` (its stderr to dir/err.txt), then removes the work
// folder `dir`; throws std::runtime_error naming png with gnuplot's message.
// With the environment variable ELEVSIM_PLOT_SCRIPTS set, the script is kept
// beside the figure as PNG.gp (what the tests read a figure's labels from)
bool run_gnuplot_script(const std::filesystem::path& script, const std::filesystem::path& dir,
                        const std::filesystem::path& png);

// Draws the panels stacked vertically into one PNG. Returns false (and draws
// nothing) when gnuplot is not installed; throws on a gnuplot failure.
bool plot_png(const std::vector<Panel>& panels, const std::filesystem::path& png, int width = 1100,
              int height_per_panel = 380);

// a colour map z(x, y) on a regular grid, with line series drawn over it
struct HeatMap {
  std::string title, xlabel, ylabel, cblabel;
  std::vector<double> x, y;                                 // grid coordinates
  std::vector<std::vector<double>> z;                       // z[ix][iy]
  std::optional<std::pair<double, double>> yrange, zrange;  // rows outside yrange are not drawn
  std::vector<Series> overlays;                             // drawn over the map
};

// Draws one heat map into a PNG (analysis/gnuplot_heatmap.cc). Returns false
// when gnuplot is not installed; throws on a gnuplot failure.
bool plot_heatmap_png(const HeatMap& map, const std::filesystem::path& png, int width = 1100, int height = 520);

}  // namespace elevsim
