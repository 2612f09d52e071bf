// A measured rail profile: CSV columns height, left rail, right rail (m).
#include <algorithm>

#include "analysis/csv_table.h"
#include "common/input_error.h"
#include "plugin/rail_sources.h"

namespace elevsim {

std::unique_ptr<RailExcitation> make_csv_rail(const std::string& file, const RailContext& ctx) {
  bool header = false;
  Table t = read_csv(file, &header);
  if (t.columns.size() != 3)
    throw InputError(file + ": a rail profile has 3 columns (height, left rail, right rail in m), found " +
                     std::to_string(t.columns.size()));
  const auto& s = t.columns[0];
  for (size_t i = 1; i < s.size(); ++i)
    if (!(s[i] > s[i - 1]))
      throw InputError(file + ":" + std::to_string(t.lines[i]) + ": height must increase from row to row (" +
                       std::to_string(s[i]) + " m after " + std::to_string(s[i - 1]) + " m)");
  if (s.size() < 2) throw InputError(file + ": a rail profile needs at least 2 rows");
  // the car starts with its bottom roller at the first height
  const double hmin = *std::min_element(ctx.h.begin(), ctx.h.end());
  const double hmax = *std::max_element(ctx.h.begin(), ctx.h.end());
  const double s0 = s.front() - hmin;
  const double need = s0 + ctx.speed_mps * ctx.duration_s + hmax;
  if (need > s.back())
    throw InputError(file + ": the profile covers heights " + std::to_string(s.front()) + " to " +
                     std::to_string(s.back()) + " m, but a " + std::to_string(ctx.duration_s) + " s run at " +
                     std::to_string(ctx.speed_mps) + " m/s needs up to " + std::to_string(need) + " m");
  return std::make_unique<SpatialRail>(HermiteSpline(s, t.columns[1]), HermiteSpline(s, t.columns[2]), s0, ctx,
                                       "measured profile " + file);
}

}  // namespace elevsim
