#include "cases/compare_figures.h"

#include <algorithm>

#include "analysis/gnuplot.h"
#include "analysis/welch_psd.h"

namespace elevsim {

bool plot_indicators(const std::string& load, const std::vector<ComparedCase>& cases, const MetricsOptions& mo,
                     const std::string& conditions, OutputFolder& out) {
  for (const auto& src : metric_sources()) {
    if (std::string(src.key) == "floor_acceleration") continue;
    Panel time{std::string(src.key) + ", " + load + " car; " + conditions,
               "t (s)",
               std::string(src.column) + " (" + src.unit + ")",
               false,
               false,
               std::nullopt,
               {}};
    time.key = "outside right top";
    Panel freq{std::string(src.key) + " PSD (Welch, steady window)",
               "f (Hz)",
               "PSD ((" + std::string(src.unit) + ")^2/Hz)",
               false,
               true,
               std::make_pair(0.0, 40.0),
               {}};
    freq.key = "outside right top";
    double peak = 0;  // the PSDs' largest value up to 40 Hz: the axis spans 6 decades below it
    for (const auto& c : cases) {
      const auto& t = c.ts.column("t");
      const auto& y = c.ts.column(src.column);
      time.series.push_back({c.controller, t, y, "lines", row_colour(c.controller)});
      size_t first = 0;
      while (first < t.size() && t[first] < mo.warmup_s) ++first;
      const Spectrum s = welch_psd(std::vector<double>(y.begin() + first, y.end()), 1.0 / (t[1] - t[0]), mo.welch);
      for (size_t i = 0; i < s.f_hz.size() && s.f_hz[i] <= 40.0; ++i) peak = std::max(peak, s.psd[i]);
      freq.series.push_back({c.controller, s.f_hz, s.psd, "lines", row_colour(c.controller)});
    }
    if (peak > 0) freq.yrange = std::make_pair(peak * 1e-6, peak * 2);
    // the whole steady window, from the warm-up to the end
    time.xrange = std::make_pair(mo.warmup_s, cases.empty() ? mo.warmup_s + 1 : cases.front().ts.column("t").back());
    if (!plot_png({time, freq}, out.staged(load + "_" + src.key + ".png"), 1100, 380)) return false;
  }
  return true;
}

}  // namespace elevsim
