// Heat maps (spectrograms) through gnuplot's `with image`.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "analysis/gnuplot.h"

namespace elevsim {

namespace fs = std::filesystem;

namespace {
std::string quoted(const std::string& s) { return gnuplot_quoted(s); }
}  // namespace

bool plot_heatmap_png(const HeatMap& map, const fs::path& png, int width, int height) {
  if (!gnuplot_available()) return false;
  if (map.z.size() != map.x.size()) throw std::invalid_argument("plot_heatmap_png: z needs one column per x");
  const fs::path dir = fs::temp_directory_path() / ("elevsim-heatmap-" + std::to_string(::getpid()) + "-" +
                                                    std::to_string(reinterpret_cast<uintptr_t>(&map)));
  fs::create_directories(dir);
  {
    std::ofstream d(dir / "grid.dat");
    d.precision(8);
    for (size_t i = 0; i < map.x.size(); ++i) {
      if (map.z[i].size() != map.y.size()) throw std::invalid_argument("plot_heatmap_png: z needs one row per y");
      for (size_t k = 0; k < map.y.size(); ++k) {
        if (map.yrange && (map.y[k] < map.yrange->first || map.y[k] > map.yrange->second)) continue;
        d << map.x[i] << ' ' << map.y[k] << ' ' << map.z[i][k] << '\n';
      }
      d << '\n';
    }
  }
  std::ofstream gp(dir / "plot.gp");
  gp << "set terminal pngcairo size " << width << "," << height << " font 'DejaVu Sans,10' noenhanced\n";
  gp << "set output " << quoted(png.string()) << "\n";
  gp << "set title " << quoted(map.title) << "\nset xlabel " << quoted(map.xlabel) << "\nset ylabel "
     << quoted(map.ylabel) << "\nset cblabel " << quoted(map.cblabel) << "\n";
  gp << "set palette defined (0 '#000004', 1 '#3b0f70', 2 '#8c2981', 3 '#de4968', 4 '#fe9f6d', 5 '#fcfdbf')\n";
  gp << "set key top left textcolor rgb 'white'\nset autoscale xfix\n";
  if (map.yrange)
    gp << "set yrange [" << map.yrange->first << ":" << map.yrange->second << "]\n";
  else
    gp << "set autoscale yfix\n";
  if (map.zrange) gp << "set cbrange [" << map.zrange->first << ":" << map.zrange->second << "]\n";
  gp << "plot " << quoted((dir / "grid.dat").string()) << " using 1:2:3 with image notitle";
  for (size_t s = 0; s < map.overlays.size(); ++s) {
    const fs::path data = dir / ("o" + std::to_string(s) + ".dat");
    std::ofstream d(data);
    d.precision(10);
    const Series& se = map.overlays[s];
    for (size_t i = 0; i < se.x.size() && i < se.y.size(); ++i) d << se.x[i] << ' ' << se.y[i] << '\n';
    gp << ", " << quoted(data.string()) << " using 1:2 with " << se.style << " title " << quoted(se.title);
  }
  gp << "\n";
  gp.close();
  return run_gnuplot_script(dir / "plot.gp", dir, png);
}

}  // namespace elevsim
