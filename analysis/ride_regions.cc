#include "analysis/ride_regions.h"

#include <algorithm>
#include <cmath>

namespace elevsim {

std::vector<RegionRide> ride_over_regions(const std::vector<double>& a, double fs_hz, Weighting w, double lowpass_hz,
                                          const std::vector<RideRegion>& regions) {
  std::vector<double> aw = WeightingFilter(w, fs_hz).apply(a);
  if (lowpass_hz > 0) aw = butterworth_lowpass(aw, fs_hz, lowpass_hz);
  std::vector<RegionRide> out;
  for (const RideRegion& r : regions) {
    RegionRide rr;
    rr.region = r;
    const size_t i0 = static_cast<size_t>(std::lround(std::max(0.0, r.from_s) * fs_hz));
    const size_t i1 = std::min(aw.size(), static_cast<size_t>(std::lround(std::max(0.0, r.to_s) * fs_hz)));
    if (i1 > i0 + static_cast<size_t>(std::lround(fs_hz))) {  // MTVV's 1 s window
      rr.ride = measure_weighted(std::vector<double>(aw.begin() + i0, aw.begin() + i1), fs_hz);
      rr.measured = true;
    }
    out.push_back(rr);
  }
  return out;
}

nlohmann::json to_json(const RegionRide& r, Weighting w, const RideLimits& limits) {
  nlohmann::json j = {{"from_s", r.region.from_s}, {"to_s", r.region.to_s}, {"measured", r.measured}};
  if (!r.measured) return j;
  j.update(to_json(r.ride, w));
  j["pk_pk_count"] = r.ride.pk.count;
  j["assessment"] = assess(r.ride, limits);
  return j;
}

}  // namespace elevsim
