#include "analysis/gnuplot.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace elevsim {

const char* series_colour(size_t i) {
  // Okabe and Ito's palette, told apart with every common colour-vision deficiency
  static const char* const palette[] = {"#000000", "#E69F00", "#0072B2", "#D55E00",
                                        "#009E73", "#CC79A7", "#56B4E9", "#F0E442"};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

namespace fs = std::filesystem;

bool gnuplot_available() {
  static const bool found = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  return found;
}

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '\n') {  // a line break: gnuplot's own escape in a double-quoted string
      q += "\\n";
      continue;
    }
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

bool run_gnuplot_script(const fs::path& script, const fs::path& dir, const fs::path& png) {
  const std::string cmd =
      "gnuplot " + gnuplot_quoted(script.string()) + " 2>" + gnuplot_quoted((dir / "err.txt").string());
  const int rc = std::system(cmd.c_str());
  std::string err;
  if (rc != 0) {
    std::ifstream e(dir / "err.txt");
    err.assign(std::istreambuf_iterator<char>(e), {});
  }
  std::error_code ec;
  // ELEVSIM_PLOT_SCRIPTS set: the script beside the figure (FIGURE.png.gp), for
  // a test to read what the figure's titles and axes say (its data files go)
  if (const char* keep = std::getenv("ELEVSIM_PLOT_SCRIPTS"); keep && *keep && rc == 0) {
    std::string kept = png.string();
    kept += ".gp";
    fs::copy_file(script, kept, fs::copy_options::overwrite_existing, ec);
  }
  fs::remove_all(dir, ec);
  if (rc != 0) throw std::runtime_error("gnuplot failed drawing " + png.string() + ": " + err);
  return true;
}

namespace {
std::string quoted(const std::string& s) { return gnuplot_quoted(s); }
// a tic label is a format string to gnuplot: a literal % is %%
std::string percent_escaped(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out;
}
}  // namespace

bool plot_png(const std::vector<Panel>& panels, const fs::path& png, int width, int height_per_panel) {
  if (!gnuplot_available()) return false;
  const fs::path dir = fs::temp_directory_path() / ("elevsim-plot-" + std::to_string(::getpid()) + "-" +
                                                    std::to_string(reinterpret_cast<uintptr_t>(&panels)));
  fs::create_directories(dir);
  const fs::path script = dir / "plot.gp";
  std::ofstream gp(script);
  gp << "set terminal pngcairo size " << width << "," << height_per_panel * panels.size()
     << " font 'DejaVu Sans,10' noenhanced\n";
  gp << "set output " << quoted(png.string()) << "\n";
  gp << "set datafile separator ' '\nset grid\n";
  if (panels.size() > 1) gp << "set multiplot layout " << panels.size() << ",1\n";
  int file_no = 0;
  for (const auto& p : panels) {
    gp << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.xlabel) << "\nset ylabel " << quoted(p.ylabel)
       << "\n";
    bool any_positive = false;
    for (const auto& se : p.series)
      for (double v : se.y) any_positive = any_positive || v > 0;
    const bool logy = p.logy && any_positive;  // an all-zero signal (straight rails) on a linear axis
    gp << (p.logx ? "set logscale x\nset format x '%.0e'\n" : "unset logscale x\nset format x '% g'\n");
    gp << (logy ? "set logscale y\nset format y '%.0e'\n" : "unset logscale y\nset format y '% g'\n");
    if (p.xrange)
      gp << "set xrange [" << p.xrange->first << ":" << p.xrange->second << "]\n";
    else
      gp << "set autoscale x\n";
    gp << "set key " << p.key << "\n";
    if (p.xtics.empty()) {
      gp << "set xtics autofreq norotate\n";
    } else {
      gp << "set xtics (";
      for (size_t i = 0; i < p.xtics.size(); ++i)
        gp << (i ? ", " : "") << quoted(percent_escaped(p.xtics[i].second)) << " " << p.xtics[i].first;
      gp << ") rotate by 20 right\n";
    }
    if (p.yrange)
      gp << "set yrange [" << p.yrange->first << ":" << p.yrange->second << "]\n";
    else
      gp << "set autoscale y\n";
    gp << "plot ";
    for (size_t s = 0; s < p.series.size(); ++s) {
      std::string file = "d";  // d0.dat, d1.dat, ... (appended: GCC 12 warns falsely on "d" + ... + ".dat")
      file += std::to_string(file_no++);
      file += ".dat";
      const fs::path data = dir / file;
      std::ofstream d(data);
      d.precision(10);
      const auto& se = p.series[s];
      for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) {
        if (logy && !(se.y[i] > 0)) continue;
        d << se.x[i] << ' ' << se.y[i] << '\n';
      }
      // the palette's colour, unless the series' style names its own
      const bool own_colour =
          se.style.find(" lc ") != std::string::npos || se.style.find("linecolor") != std::string::npos;
      gp << (s ? ", " : "") << quoted(data.string()) << " using 1:2 with " << se.style << " lw 1.5";
      if (!own_colour) gp << " lc rgb '" << (se.colour.empty() ? series_colour(s) : se.colour.c_str()) << "'";
      gp << " title " << quoted(se.title);
    }
    gp << "\n";
  }
  if (panels.size() > 1) gp << "unset multiplot\n";
  gp.close();
  return run_gnuplot_script(script, dir, png);
}

}  // namespace elevsim
