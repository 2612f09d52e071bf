#include "render/trip_view.h"

#include <algorithm>

namespace elevsim {

void show_shaft(const ShaftRails& shaft, double z, const ShaftWindow& w, CarView& v) {
  const auto& h = shaft.roller_heights();
  v.trace_step_m = w.step_m;
  for (int i = 0; i < 4; ++i) {
    v.rail[i].clear();
    for (int j = 0; j < w.samples; ++j) {
      double x, slope;
      shaft.at(i < 2 ? 0 : 1, z + h[i] - j * w.step_m, x, slope);
      v.rail[i].push_back(x);
    }
  }
  const double lo = z + *std::min_element(h.begin(), h.end()) - w.samples * w.step_m;
  const double hi = z + *std::max_element(h.begin(), h.end());
  for (int r = 0; r < 2; ++r) {
    v.joints_m[r].clear();
    for (double s : shaft.joints(r))
      if (s >= lo && s <= hi) v.joints_m[r].push_back(s - z);
  }
}

}  // namespace elevsim
