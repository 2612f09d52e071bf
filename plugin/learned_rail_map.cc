#include "plugin/learned_rail_map.h"

#include <cmath>
#include <cstdio>

#include "analysis/band_rms.h"
#include "common/input_error.h"
#include "plugin/rail_sources.h"

namespace elevsim {

namespace {
const std::vector<std::pair<double, double>> kBands = {{0.2, 1}, {1, 5}, {5, 20}, {0.2, 20}};

// the longest run of grid cells where both rails have a value
std::pair<size_t, size_t> seen(const RailMapEstimate& e) {
  size_t best0 = 0, best1 = 0, start = 0;
  for (size_t c = 0; c <= e.rail[0].size(); ++c) {
    const bool ok = c < e.rail[0].size() && std::isfinite(e.rail[0][c]) && std::isfinite(e.rail[1][c]);
    if (ok) continue;
    if (c - start > best1 - best0) best0 = start, best1 = c;
    start = c + 1;
  }
  return {best0, best1};
}
}  // namespace

RailMapEstimate learn_rail_map(const Table& ts, const CarParameters& p) {
  TripMeasurements m;
  const auto& t = ts.column("t");
  m.dt = t[1] - t[0];
  m.z = ts.column("z");
  m.v_z = ts.column("v_z");
  m.accel = ts.column("a_com_sensor");
  m.theta = ts.column("theta");
  for (int i = 0; i < 4; ++i) {
    m.gap[i] = ts.column("gap" + std::to_string(i + 1));
    m.force[i] = ts.column("u" + std::to_string(i + 1));
  }
  return estimate_rail_map(m, p);
}

nlohmann::json rail_map_error(const RailMapEstimate& e, const ShaftRails& truth) {
  const auto [c0, c1] = seen(e);
  nlohmann::json j = {{"grid_m", e.ds}, {"heights_m", {e.s0 + c0 * e.ds, e.s0 + (c1 > c0 ? c1 - 1 : c0) * e.ds}}};
  const char* names[2] = {"left", "right"};
  for (int r = 0; r < 2; ++r) {
    std::vector<double> est, err, real;
    for (size_t c = c0; c < c1; ++c) {
      double x, slope;
      truth.at(r, e.s0 + c * e.ds, x, slope);
      real.push_back(x);
      est.push_back(e.rail[r][c]);
      err.push_back(e.rail[r][c] - x);
    }
    nlohmann::json bands = nlohmann::json::array();
    if (real.size() >= 4) {
      const auto rr = band_rms(real, e.ds, kBands), er = band_rms(err, e.ds, kBands);
      for (size_t b = 0; b < kBands.size(); ++b)
        bands.push_back({{"wavelength_m", {kBands[b].first, kBands[b].second}},
                         {"rail_rms_m", rr[b]},
                         {"error_rms_m", er[b]},
                         {"relative_error", rr[b] > 0 ? er[b] / rr[b] : 0.0}});
    }
    j[names[r]] = bands;
  }
  return j;
}

Table rail_map_table(const RailMapEstimate& e) {
  const auto [c0, c1] = seen(e);
  std::vector<double> s, l, r;
  for (size_t c = c0; c < c1; ++c) s.push_back(e.s0 + c * e.ds), l.push_back(e.rail[0][c]), r.push_back(e.rail[1][c]);
  Table t;
  t.add("height_m", s);
  t.add("left_m", l);
  t.add("right_m", r);
  return t;
}

std::shared_ptr<const ShaftRails> learned_shaft_rails(const RailMapEstimate& e, const ShaftRails& shaft) {
  const auto [c0, c1] = seen(e);
  if (c1 < c0 + 2) throw InputError("the learned rail map holds fewer than two heights");
  std::vector<double> s;
  std::array<std::vector<double>, 2> x;
  for (size_t c = c0; c < c1; ++c) {
    s.push_back(e.s0 + c * e.ds);  // shaft heights: the term's profile height is the shaft's (s0 = 0)
    for (int r = 0; r < 2; ++r) x[r].push_back(e.rail[r][c]);
  }
  ShaftContext ctx;
  ctx.height_m = shaft.height_m();
  ctx.h = shaft.roller_heights();
  ctx.seed = 0;
  RailContext rc;
  rc.speed_mps = 1;
  rc.h = ctx.h;
  char what[160];
  std::snprintf(what, sizeof what, "rail map learned on a trip (%.6g to %.6g m, %.3g m grid)", s.front(), s.back(),
                e.ds);
  std::vector<std::unique_ptr<SpatialRail>> terms;
  terms.push_back(std::make_unique<SpatialRail>(HermiteSpline(s, x[0]), HermiteSpline(s, x[1]), 0.0, rc, what));
  return std::make_shared<ShaftRails>(std::move(terms), ctx, what);
}

}  // namespace elevsim
