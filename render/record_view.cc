#include "render/record_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/trip_view.h"

namespace elevsim {

namespace {

// the largest of 1, 2, 5 x 10^n not above x
double nice_floor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

}  // namespace

// auto: the largest motion the video shows (from `first` on) as 0.1 m, or the largest tilt as 0.04 rad
double auto_exaggeration(const std::vector<Record>& recs, size_t first) {
  double xm = 1e-12, tm = 1e-12;
  for (const auto& r : recs) {
    const std::vector<double>&x = r.ts.column("x_c"), &th = r.ts.column("theta");
    for (size_t i = std::min(first, x.size() - 1); i < x.size(); ++i) xm = std::max(xm, std::abs(x[i]));
    for (size_t i = std::min(first, th.size() - 1); i < th.size(); ++i) tm = std::max(tm, std::abs(th[i]));
  }
  return std::max(1.0, nice_floor(std::min(0.1 / xm, 0.04 / tm)));
}

// what a frame shows of one record at the run's time t: the car, its rollers
// and forces, the rail's recent trace, the acceleration's strip chart (on the
// video's axis strip_range), the shaft's joints on a trip, and the overlays
CarView frame_view(const Record& r, double t, double rate, const RecordScene& scene, const HeightDrivenRail* shaft,
                   double k, double strip_range) {
  const double trace_dt = 0.01;
  const int trace_n = 60;
  const double strip_dt = 0.01;  // the strip chart's samples: every 10 ms
  const long row = std::min<long>(static_cast<long>(r.ts.rows()) - 1, std::lround(t * rate));
  CarView v;
  v.x_c = r.ts.column("x_c")[row];
  v.theta = r.ts.column("theta")[row];
  for (int i = 0; i < 4; ++i) {
    const std::string n = std::to_string(i + 1);
    v.x_shoe[i] = r.ts.column("x" + n)[row];
    v.force[i] = r.ts.column("u" + n)[row];
    for (int j = 0; j < trace_n; ++j) {
      const long rj = row - std::lround(j * trace_dt * rate);
      if (rj < 0) break;
      v.rail[i].push_back(r.ts.column("xr" + n)[rj]);
    }
  }
  v.trace_step_m = scene.speed_mps * trace_dt;
  for (long j = std::lround(kStripSeconds / strip_dt); j >= 0; --j) {
    const long rj = row - std::lround(j * strip_dt * rate);
    if (rj < 0) continue;
    v.strip_t_s.push_back(-j * strip_dt);
    v.strip_y.push_back(r.ts.column("a_com")[rj]);
  }
  v.strip_title = "a_com (m/s^2)";
  v.strip_range = strip_range;
  if (shaft) show_shaft(shaft->rails(), r.ts.column("z")[row], ShaftWindow{}, v);
  v.title = r.controller + ", " + scene.load + " car";
  char values[200];
  std::snprintf(values, sizeof values, "%.2f s\n%+.2f mg\n%+.4f mrad\nx%g (picture only)", t,
                1e3 * r.ts.column("a_com")[row] / 9.81, 1e3 * v.theta, k);
  v.lines_left = "time\ncar acceleration\ntilt\nexaggeration";
  v.lines_right = values;
  if (shaft) {
    char trip[96];
    std::snprintf(trip, sizeof trip, "\n%.2f m\n%+.2f m/s", r.ts.column("z")[row], r.ts.column("v_z")[row]);
    v.lines_left += "\nheight in the shaft\nspeed";
    v.lines_right += trip;
  }
  return v;
}

// the strip chart's axis for the whole video: the largest acceleration it
// shows (from kStripSeconds before the first frame), with a margin
double strip_range_of(const std::vector<Record>& recs, double start_s, double rate) {
  double strip_range = 1e-6;
  for (const auto& r : recs) {
    const std::vector<double>& acc = r.ts.column("a_com");
    for (size_t i = static_cast<size_t>(std::max(0.0, (start_s - kStripSeconds) * rate)); i < acc.size(); ++i)
      strip_range = std::max(strip_range, 1.1 * std::abs(acc[i]));
  }
  return strip_range;
}

}  // namespace elevsim
